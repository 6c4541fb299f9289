#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""A projection of illum-mpi (src/illum/mpi/) to R ranks of T threads each.

A discrete-event simulation of one frame of `illum-mpi render --units tiles`, as the code does
it (tile_unit.cpp's renderFrameRoot and renderFrameWorker, request_loop.cpp's Poller):

- rank 0's T threads take single tiles from the frame's counter. Its communication thread
  loops: MPI_Test on every result in flight, then MPI_Iprobe; a request is answered with a
  chunk of max(1, remaining // (4 R)) tiles from the same counter; a result's 12-byte header
  is received, a datatype is built over the chunk's rows (span by span: a run of floats an
  image row, merged) and an MPI_Irecv is posted straight into the image. MPI copies a
  result's bytes into place inside those MPI_Test and MPI_Iprobe calls, on that one thread,
  as they arrive. When the probe finds nothing, the thread sleeps 20 us if any receive is in
  flight, else 50 us doubling to 1 ms. It ends once every tile is in, no receive is in flight
  and every rank was told the frame is done;
- another rank's threads share one lock. Finishing a tile takes the lock (MPI_Testall on the
  rank's sends in flight, the chunk's count); the thread that finishes a chunk's last tile
  sends the 12-byte header, builds the datatype over the chunk's rows and posts an MPI_Isend,
  all under the lock. Taking a tile takes the lock too; a thread that finds no tile left asks
  rank 0 and holds the lock until the grant comes, so the rank's other threads wait;
- the network: a one-way latency a message and one link into rank 0 that every result's bytes
  share. Open MPI's protocol: a result up to the eager limit (TCP: 64 KiB) goes at once; a
  longer one sends its first 64 KiB, then the rest once rank 0 has matched it to its posted
  receive, its acknowledgement has reached the sender and the sender next enters MPI (a
  thread finishing a tile, a thread waiting for a grant, or the end-of-frame MPI_Waitall);
- frames one after another: a frame ends when rank 0 has every tile, then an MPI_Allreduce
  (ceil(log2 R) latencies) starts the next. Rank 0 writes a frame between frames (below).

Measured on one 2-core machine (AMD EPYC, Open MPI 4.1.4, 2026-12-16; bench/README.md,
docs/distributed.md):

- a tile of S1 on one core: 40 us at 3840x2160 and 16 spp (597-724 ms on 2 threads, median
  about 650 ms, over 32,400 tiles), taken to grow with the samples (2.5 us a sample a pixel);
  3.9 us at 1920x1080 and 1 spp (15-17 ms on 2 threads over 8,160 tiles);
- MPI's copy of a tile into place on rank 0: 2.8-3.8 us, measured with the blocking receives
  while that thread shared its core with rendering; taken as 3 us;
- rank 0's datatype over a result's rows and its MPI_Irecv: illum-mpi prints rank 0's time a
  message (requests and results together: the header received, the datatype built, the
  MPI_Irecv posted), 14-32 us at -np 2 since the datatype is built span by span (commit
  9aedab2, 2026-12-16), for chunks of about 1,000-4,050 tiles. The datatype is now a cost a
  message (a run of floats an image row of the chunk, merged), small enough to count within
  the 2 us a message assumed below; the model keeps --datatype-us a tile and takes 0.01 us,
  negligible beside the copy, and the same for the sending rank, which builds the same
  datatype. Before, built from every tile's rows sorted by address, it was most of rank 0's
  time a message, 1.6-2.5 ms, averaged over requests (microseconds) and results alike, about
  21-25 messages a frame for 14,000-16,000 tiles received: 2-4 us a tile, taken as 3 us
  (--datatype-us 3 reproduces that code);
- a 1080p PNG frame: about 25 ms of one core to compress and write.

Assumed, not measured: 2 us to handle any message besides the datatype, 1 us a tile for MPI's
copy out of a sending rank (under its lock), 0.5 us a tile of bookkeeping under a rank's lock;
per-core tile costs constant from 1 to 32 threads a rank; tile costs the mean times a uniform
factor in [0.5, 1.5] (seeded), with no pattern across the image; rank 0's communication thread
on a core of its own (in illum-mpi it shares rank 0's cores with the T rendering threads; the
check against the measured case charges its time to them); bytes that arrive at rank 0 are
buffered without limit (TCP's flow control left out); a sleep lasts what it asks for (Linux's
timer slack can add 50 us: --busy-poll-us 70 changes little).

Efficiency is the speedup over one process with T threads (the same tiles, list-scheduled, no
MPI) divided by R. Standard library only; runs in a few seconds:

    python3 bench/mpi_projection.py            # the tables of bench/README.md
    python3 bench/mpi_projection.py --help     # the assumptions as options
"""

import argparse
import heapq
import math
import random
import sys
import time
from collections import deque

TILE = 16
INF = float("inf")

# Event kinds.
R0_FREE, W_DONE, GRANT, ARRIVE, COMM_TEST, COMM_PROBE, ACK = range(7)
# Message kinds (into rank 0).
REQ, HDR = range(2)


def tile_pixels(width, height):
    tiles_x = (width + TILE - 1) // TILE
    tiles_y = (height + TILE - 1) // TILE
    out = []
    for ty in range(tiles_y):
        h = min(TILE, height - ty * TILE)
        for tx in range(tiles_x):
            out.append(min(TILE, width - tx * TILE) * h)
    return out


def tile_costs(n, mean_us, seed):
    rng = random.Random(seed)
    return [mean_us * (0.5 + rng.random()) for _ in range(n)]


def one_process(costs, threads):
    """`illum render` with `threads` threads: single tiles from a counter, in order."""
    free = [0.0] * threads
    for c in costs:
        t = heapq.heappop(free)
        heapq.heappush(free, t + c)
    return max(free)


class Recv:
    """A result on its way into rank 0's image."""
    __slots__ = ("rid", "r", "tiles", "nbytes", "first_bytes", "first_at", "rest_from",
                 "rest_to", "copied", "acked", "unpack")

    def __init__(self, rid, r, tiles, nbytes, first_bytes, first_at, unpack):
        self.rid, self.r, self.tiles, self.nbytes = rid, r, tiles, nbytes
        self.first_bytes, self.first_at = first_bytes, first_at
        self.rest_from = self.rest_to = None
        self.copied = 0.0
        self.acked = first_bytes >= nbytes  # eager: nothing to acknowledge
        self.unpack = unpack  # rank 0's copy of the whole result, us

    def arrived(self, t):
        b = self.first_bytes if self.first_at <= t else 0.0
        if self.rest_to is not None and t > self.rest_from:
            rest = self.nbytes - self.first_bytes
            if t >= self.rest_to:
                b += rest
            else:
                b += rest * (t - self.rest_from) / (self.rest_to - self.rest_from)
        return b


def simulate_frame(ranks, threads, costs, pixels, a, blocking=False, shared_core=False):
    """One frame of illum-mpi; times in microseconds.

    blocking: the code before commit a4f3497 (rank 0 handles no other message while a result
    is on its way). shared_core: rank 0's communication thread takes its time from rank 0's
    rendering threads."""
    n = len(costs)
    lat = a.latency_us
    bw = a.bandwidth_gbs * 1e3  # bytes per microsecond
    images = 1 + a.aovs
    prefix = [0]
    for p in pixels:
        prefix.append(prefix[-1] + p)

    events = []
    seq = 0

    def push(t, kind, x=0, y=0, z=0):
        nonlocal seq
        seq += 1
        heapq.heappush(events, (t, seq, kind, x, y, z))

    s = {"next": 0, "completed": 0, "told": 0, "r0_end": 0.0, "comm_end": None,
         "link_free": 0.0, "link_busy": 0.0, "copy": 0.0, "datatype": 0.0, "handle": 0.0,
         "debt": 0.0, "r0_tiles": 0, "requests": 0, "results": 0, "largest": 0,
         "blocked": 0.0, "w_render": 0.0, "w_lock": 0.0, "w_grant": 0.0, "w_end": 0.0,
         "in_flight_max": 0}
    inbox = deque()
    messages = []
    recvs = []  # every result, by id
    flight = []  # rank 0's receives posted, not complete

    # Workers (ranks 1 .. R-1).
    w = ranks
    queue = [deque() for _ in range(w)]
    requesting = [False] * w
    asked_at = [0.0] * w
    blocked = [[] for _ in range(w)]  # (time, tile or -1) waiting for the lock during a request
    exhausted = [False] * w
    lock_until = [0.0] * w
    done_threads = [0] * w
    done_at = [0.0] * w
    pending_rest = [[] for _ in range(w)]  # acknowledged results whose rest waits for MPI
    wlink = [0.0] * w
    busy_until = [0.0] * w  # a rank's last send or thread, for its busy time
    chunk_of = [0] * n
    chunk_last = {}
    chunk_left = {}

    def arrive(t, msg):
        messages.append(msg)
        push(t, ARRIVE, len(messages) - 1)

    def link(start, nbytes):
        """Bytes from a worker into rank 0, after `start`; returns when they are in."""
        done = max(start + lat, s["link_free"]) + nbytes / bw
        s["link_free"] = done
        s["link_busy"] += nbytes / bw
        return done

    def flush(r, t):
        """Rank r is in MPI at t: the rests acknowledged so far start."""
        for rid in pending_rest[r]:
            rec = recvs[rid]
            rest = rec.nbytes - rec.first_bytes
            start = max(t, wlink[r])
            wlink[r] = start + rest / bw
            done = link(start, rest)
            rec.rest_from, rec.rest_to = done - rest / bw, done
            busy_until[r] = max(busy_until[r], done)
        pending_rest[r].clear()

    def op(r, t, tile):
        """A thread of rank r at t: tileDone(tile) if tile >= 0, then nextTile()."""
        if requesting[r]:
            blocked[r].append((t, tile))
            return
        start = max(t, lock_until[r])
        s["w_lock"] += start - t
        u = start
        if tile >= 0:
            if pending_rest[r]:
                flush(r, u)  # MPI_Testall
            u += a.lock_us
            first = chunk_of[tile]
            chunk_left[first] -= 1
            if chunk_left[first] == 0:
                last = chunk_last[first]
                k = last - first
                nbytes = 12 * images * (prefix[last] - prefix[first])
                s["largest"] = max(s["largest"], nbytes)
                rid = len(recvs)
                arrive(u + lat, (HDR, r, rid, 0))  # the header, MPI_Send
                u += (a.datatype_us + a.pack_us) * images * k  # tileType, then MPI_Isend
                first_bytes = min(nbytes, a.eager_limit)
                begin = max(u, wlink[r])
                wlink[r] = begin + first_bytes / bw
                recvs.append(Recv(rid, r, k, nbytes, first_bytes, link(begin, first_bytes),
                                  a.unpack_us * images * k))
                busy_until[r] = max(busy_until[r], recvs[rid].first_at)
                if pending_rest[r]:
                    flush(r, u)
        s["w_lock"] += u - start
        # nextTile
        q = queue[r]
        if q:
            nxt = q.popleft()
            lock_until[r] = u
            s["w_render"] += costs[nxt]
            push(u + costs[nxt], W_DONE, r, nxt)
        elif not exhausted[r]:
            requesting[r] = True
            asked_at[r] = u
            lock_until[r] = INF
            s["requests"] += 1
            flush(r, u)
            arrive(u + lat, (REQ, r, 0, 0))
        else:
            lock_until[r] = u
            done_threads[r] += 1
            done_at[r] = max(done_at[r], u)
            if done_threads[r] == threads:
                flush(r, u)  # MPI_Waitall from here on

    def progress(t):
        """Rank 0 inside MPI at t: acknowledges, copies what has arrived, completes."""
        ended = False
        for rec in flight:
            if t < rec.first_at:  # none of it here yet (queued behind the link)
                continue
            if not rec.acked:
                rec.acked = True
                push(t + lat, ACK, rec.r, rec.rid)
            got = rec.arrived(t) - rec.copied
            if got > 0:
                c = rec.unpack * got / rec.nbytes
                t += c
                s["copy"] += c
                s["debt"] += c
                rec.copied += got
            if rec.copied >= rec.nbytes * (1 - 1e-12):
                s["completed"] += rec.tiles
                ended = True
        if ended:
            flight[:] = [rec for rec in flight if rec.copied < rec.nbytes * (1 - 1e-12)]
        return t

    for r in range(1, ranks):
        for _ in range(threads):
            op(r, 0.0, -1)
    for _ in range(threads):
        push(0.0, R0_FREE, 0)
    idle = [50.0]
    push(0.0, COMM_TEST)

    while events:
        t, _, kind, x, y, z = heapq.heappop(events)
        if kind == R0_FREE:
            if x:
                s["completed"] += 1
                s["r0_tiles"] += 1
            if s["next"] < n:
                tile = s["next"]
                s["next"] += 1
                extra = 0.0
                if shared_core:
                    extra, s["debt"] = s["debt"], 0.0
                push(t + costs[tile] + extra, R0_FREE, 1)
            else:
                s["r0_end"] = max(s["r0_end"], t)
        elif kind == W_DONE:
            op(x, t, y)
        elif kind == GRANT:
            r, first, last = x, y, z
            requesting[r] = False
            s["w_grant"] += t - asked_at[r]
            if first < 0:
                exhausted[r] = True
            else:
                chunk_last[first] = last
                chunk_left[first] = last - first
                for i in range(first, last):
                    chunk_of[i] = first
                queue[r].extend(range(first, last))
            flush(r, t)
            lock_until[r] = t
            # The asking thread goes on (nextTile again, its lock held), then the waiters.
            waiting, blocked[r] = blocked[r], []
            op(r, t, -1)
            for k, (since, tile) in enumerate(waiting):
                if requesting[r]:
                    blocked[r].extend(waiting[k:])
                    break
                s["w_grant"] += t - since
                op(r, t, tile)
        elif kind == ACK:
            r = x
            pending_rest[r].append(y)
            if requesting[r] or done_threads[r] == threads:
                flush(r, t)
        elif kind == ARRIVE:
            inbox.append(messages[x])
        elif kind == COMM_TEST:
            if s["completed"] >= n and s["told"] >= ranks - 1 and not flight:
                s["comm_end"] = t
                break
            push(progress(t), COMM_PROBE)
        elif kind == COMM_PROBE:
            if blocking and flight:
                s["blocked"] += a.busy_poll_us  # inside MPI_Recv until it completes
                push(t + a.busy_poll_us, COMM_TEST)
                continue
            if not inbox:
                if flight:
                    idle[0] = 50.0
                    push(t + a.busy_poll_us, COMM_TEST)
                else:
                    push(t + idle[0], COMM_TEST)
                    idle[0] = min(idle[0] * 2, 1000.0)
                continue
            idle[0] = 50.0
            mk, r, rid, _ = inbox.popleft()
            end = t + a.request_us
            s["handle"] += a.request_us
            if mk == REQ:
                remaining = n - min(s["next"], n)
                chunk = max(1, remaining // (4 * ranks))
                g_first = s["next"]
                s["next"] += chunk
                if g_first < n:
                    push(end + lat, GRANT, r, g_first, min(g_first + chunk, n))
                else:
                    s["told"] += 1
                    push(end + lat, GRANT, r, -1, -1)
            else:
                rec = recvs[rid]
                d = a.datatype_us * images * rec.tiles
                s["datatype"] += d
                end += d
                flight.append(rec)
                s["results"] += 1
                s["in_flight_max"] = max(s["in_flight_max"], len(flight))
            s["debt"] += end - t
            push(end, COMM_TEST)
    frame = max(s["r0_end"], s["comm_end"])
    sync = math.ceil(math.log2(ranks)) * lat if ranks > 1 else 0.0
    s["frame"] = frame
    s["period"] = frame + sync
    s["comm_busy"] = s["copy"] + s["datatype"] + s["handle"]
    # Each rank's busy time as illum-mpi measures it (rank 0: its rendering; another: its
    # rendering and its MPI_Waitall).
    s["rank_busy"] = [s["r0_end"]] + [max(done_at[r], busy_until[r]) for r in range(1, ranks)]
    wt = (ranks - 1) * threads * frame
    s["w_end"] = wt - s["w_render"] - s["w_lock"] - s["w_grant"]
    s["w_time"] = wt
    return s


def binds(eff, s):
    """Which limit the simulated frame hit."""
    frame = s["frame"]
    if eff >= 0.9:
        return "none: compute-bound"
    if s["comm_busy"] >= 0.8 * frame:
        if s["copy"] > 1.5 * s["datatype"]:
            return "rank 0's thread: copying"
        if s["datatype"] > 1.5 * s["copy"]:
            return "rank 0's thread: datatypes"
        return "rank 0's thread"
    if s["comm_busy"] + s["blocked"] >= 0.8 * frame:
        return "rank 0's blocking receives"
    if s["link_busy"] >= 0.8 * frame:
        return "rank 0's link"
    parts = {"the ranks' locks": s["w_lock"], "waiting for grants": s["w_grant"],
             "the frame's tail": s["w_end"]}
    return max(parts, key=parts.get)


def effs(eff):
    return f"{eff:.3f}" if eff >= 0.01 else f"{eff:.4f}"


def pct(x, whole):
    return f"{100 * x / whole:.0f}" if whole > 0 else "-"


def row_of(ranks, threads, base, s, frames):
    speedup = base / s["period"]
    eff = speedup / ranks
    frame = s["frame"]
    wt = s["w_time"]
    row = (f"| {ranks} | {ranks * threads} | {s['period'] / 1e3:.2f} ms | {speedup:.2f} | "
           f"**{effs(eff)}** | {pct(s['r0_tiles'], s['completed'])} % | "
           f"{pct(s['comm_busy'], frame)} % ({pct(s['copy'], frame)} / "
           f"{pct(s['datatype'], frame)} / {pct(s['handle'], frame)}) | "
           f"{pct(s['link_busy'], frame)} % | {pct(s['w_render'], wt)} / {pct(s['w_lock'], wt)} / "
           f"{pct(s['w_grant'], wt)} / {pct(s['w_end'], wt)} | {binds(eff, s)} |")
    if frames > 1:
        per = frames / ranks
        row += f" {per / math.ceil(per):.3f} |"
    return row, eff


def project(name, width, height, mean_us, frames, ranks_list, threads, a, out):
    """One case's table, and what it implies, into `out`; returns the frame periods (us)."""
    periods = {}
    pixels = tile_pixels(width, height)
    costs = tile_costs(len(pixels), mean_us, a.seed)
    base = one_process(costs, threads)
    out.append(f"\n**{name}**: {len(pixels)} tiles a frame, {mean_us:g} us a tile on one core, "
               f"one process of {threads} threads: {base / 1e3:.2f} ms a frame"
               + (f", {frames} frames {frames * base / 1e6:.2f} s" if frames > 1 else "") + ".\n")
    head = ("| R | cores | illum-mpi, a frame | speedup | **efficiency** | tiles rendered on "
            "rank 0 | rank 0's thread busy (copy / datatypes / other) | rank 0's link busy "
            "| other ranks' threads: rendering / lock / grants / done, % | binds |")
    if frames > 1:
        head += " frames as units (job array), rendering only |"
    out.append(head)
    out.append("|" + "---|" * (head.count("|") - 1))
    for ranks in ranks_list:
        s = simulate_frame(ranks, threads, costs, pixels, a, blocking=a.blocking_receives)
        periods[ranks] = s["period"]
        row, _ = row_of(ranks, threads, base, s, frames)
        out.append(row)
        if a.verbose:
            print(f"  R={ranks}: {s['requests']} requests, {s['results']} results, largest "
                  f"{s['largest']} B, at most {s['in_flight_max']} in flight, frame "
                  f"{s['frame']:.0f} us", file=sys.stderr)
    # Where tiles pay: rank 0's serial work a tile against the other ranks' tiles' rate, and a
    # rank's lock against its own threads' rate.
    images = 1 + a.aovs
    serial = images * (a.unpack_us + a.datatype_us)
    wire = 12 * images * TILE * TILE / (a.bandwidth_gbs * 1e3)
    rank0 = max(serial, wire)
    lock = a.lock_us + images * (a.datatype_us + a.pack_us)
    gather = 12 * images * width * height / (a.bandwidth_gbs * 1e3)
    out.append("")
    out.append(f"Rank 0's thread spends {serial:.1f} us on each tile another rank renders "
               f"(copy and datatype; the link {wire:.1f} us a tile, alongside): the other "
               f"(R - 1) x {threads} cores are kept busy only while a tile costs at least "
               + ", ".join(f"{(r - 1) * threads * rank0 / 1e3:.1f} ms (R = {r}; 4K S1 at about "
                           f"{(r - 1) * threads * rank0 / a.us_per_sample:,.0f} spp)"
                           for r in ranks_list)
               + f" of one core. A rank's lock is held {lock:.1f} us a tile (bookkeeping, "
               f"datatype, copy out): its {threads} threads stay busy only while a tile costs "
               f"at least {threads * lock / 1e3:.3f} ms. This tile costs {mean_us / 1e3:.4g} ms. "
               f"Gathering one frame's float RGB into rank 0 alone takes {gather / 1e3:.1f} ms "
               f"at {a.bandwidth_gbs:g} GB/s, whatever the scheduler.")
    return periods, base, pixels, costs


def sensitivity(a, ranks_list, pixels, costs, base, out):
    """Case (i)'s efficiency with single assumptions changed."""
    variants = [
        ("--datatype-us 3 (the datatype as built before 2026-12-16's span-by-span change)",
         {"datatype_us": 3.0}),
        ("--datatype-us 0.1 (ten times the estimate)", {"datatype_us": 0.1}),
        ("--unpack-us 1", {"unpack_us": 1.0}),
        ("--unpack-us 1 --bandwidth-gbs 12.5 --latency-us 2",
         {"unpack_us": 1.0, "bandwidth_gbs": 12.5, "latency_us": 2.0}),
        ("--unpack-us 0.1 --bandwidth-gbs 12.5 --latency-us 2",
         {"unpack_us": 0.1, "bandwidth_gbs": 12.5, "latency_us": 2.0}),
        ("--blocking-receives", {"blocking_receives": True}),
        ("--blocking-receives --datatype-us 3 (the code before a4f3497)",
         {"blocking_receives": True, "datatype_us": 3.0}),
    ]
    out.append(f"\nSensitivity: case (i)'s efficiency (and what binds) with the options named, "
               f"the rest as above:\n")
    out.append("| options | " + " | ".join(f"R = {r}" for r in ranks_list) + " |")
    out.append("|" + "---|" * (len(ranks_list) + 1))
    for label, change in variants:
        v = argparse.Namespace(**vars(a))
        for k, val in change.items():
            setattr(v, k, val)
        cells = []
        for ranks in ranks_list:
            s = simulate_frame(ranks, a.threads, costs, pixels, v, blocking=v.blocking_receives)
            eff = base / s["period"] / ranks
            cells.append(f"{effs(eff)} ({binds(eff, s)})")
        out.append(f"| {label} | " + " | ".join(cells) + " |")


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--threads", type=int, default=32, help="threads per rank (32)")
    p.add_argument("--ranks", default="8,64,256", help="R values (8,64,256)")
    p.add_argument("--latency-us", type=float, default=50.0, help="one way, a message (50)")
    p.add_argument("--bandwidth-gbs", type=float, default=1.25,
                   help="GB/s into rank 0 and out of each rank (1.25: 10 Gb/s Ethernet)")
    p.add_argument("--eager-limit", type=int, default=65536,
                   help="bytes; Open MPI 4.1's btl_tcp_eager_limit (65536)")
    p.add_argument("--unpack-us", type=float, default=3.0,
                   help="rank 0: MPI's copy of a tile and an image into place, inside MPI_Test "
                        "and MPI_Iprobe (3: 2.8-3.8 measured with the blocking receives)")
    p.add_argument("--datatype-us", type=float, default=0.01,
                   help="a tile and an image of the datatype over a chunk's rows, built by "
                        "rank 0 with its MPI_Irecv and by the sending rank (0.01: built span "
                        "by span, a cost a message now, rank 0's time a message 14-32 us at "
                        "-np 2; 3 reproduces the datatype as built before 2026-12-16's "
                        "span-by-span change, derived from its 1.6-2.5 ms a message)")
    p.add_argument("--pack-us", type=float, default=1.0,
                   help="a sending rank: MPI's copy out of a tile and an image, under its "
                        "lock (1, assumed)")
    p.add_argument("--lock-us", type=float, default=0.5,
                   help="a sending rank: a tile's bookkeeping under its lock, MPI_Testall "
                        "included (0.5, assumed)")
    p.add_argument("--request-us", type=float, default=2.0,
                   help="rank 0's handling of any message besides the datatype (2, assumed)")
    p.add_argument("--busy-poll-us", type=float, default=20.0,
                   help="rank 0's sleep between polls while a receive is in flight (20, the "
                        "code's)")
    p.add_argument("--blocking-receives", action="store_true",
                   help="the receives before commit a4f3497 (2026-12-16): rank 0 takes no "
                        "other message while a result is on its way (with --datatype-us 3, the "
                        "code before a4f3497)")
    p.add_argument("--aovs", type=int, default=0, help="AOV images besides the colour (0)")
    p.add_argument("--png-ms", type=float, default=25.0,
                   help="a 1080p PNG frame's compression and write, one core (25, measured)")
    p.add_argument("--us-per-sample", type=float, default=40.0 / 16,
                   help="S1's cost of a 4K tile per sample per pixel, one core (2.5: 40 us at "
                        "16 spp, measured; case (i) is 64 spp, the check 16)")
    p.add_argument("--anim-tile-us", type=float, default=3.9,
                   help="S1's cost of a tile at 1920x1080 and 1 spp, one core (3.9, measured)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--no-check", action="store_true",
                   help="leave out the check against the measured 2-rank case")
    p.add_argument("--no-sensitivity", action="store_true",
                   help="leave out the table of case (i) with assumptions changed")
    p.add_argument("-v", "--verbose", action="store_true")
    a = p.parse_args()
    ranks_list = [int(r) for r in a.ranks.split(",")]
    started = time.monotonic()
    out = [f"Projection of illum-mpi: {a.threads} threads a rank, {a.latency_us:g} us a "
           f"message, {a.bandwidth_gbs:g} GB/s into rank 0, eager limit {a.eager_limit} B, "
           f"copy {a.unpack_us:g} us and datatype {a.datatype_us:g} us a tile on rank 0, "
           f"{a.aovs} AOVs, "
           + ("blocking receives (as before a4f3497)" if a.blocking_receives
              else "non-blocking receives")
           + f"; efficiency = speedup over one process of {a.threads} threads / R."]
    still = 64 * a.us_per_sample
    _, base_i, pixels_i, costs_i = project(
        "(i) a 4K still, 64 spp (S1 3840x2160)", 3840, 2160, still, 1, ranks_list, a.threads,
        a, out)
    periods, base, _, _ = project(
        "(ii) a 1080p animation, 1 spp, 500 frames (S1 1920x1080), --units tiles", 1920, 1080,
        a.anim_tile_us, 500, ranks_list, a.threads, a, out)
    # PNG frames: one writer thread beside the render in one process, rank 0 between frames in
    # illum-mpi, every node its own in a job array.
    png = a.png_ms * 1e3
    one = 500 * max(base, png)
    out.append(f"\nWith PNG frames ({a.png_ms:g} ms of one core each to compress and write, "
               f"measured, --png-ms): one process {one / 1e6:.1f} s (its writer "
               f"thread binds); illum-mpi --units tiles "
               + ", ".join(f"{500 * (periods[r] + png) / 1e6:.1f} s (R = {r})" for r in ranks_list)
               + "; a job array of R single-node jobs "
               + ", ".join(f"{math.ceil(500 / r) * max(base, png) / 1e6:.2f} s" for r in ranks_list)
               + " plus each job's start.")
    # illum-mpi --units frames (FrameUnits): another rank's frame comes to rank 0 whole (its
    # communication thread, blocking receives, one at a time), rank 0's main thread writes
    # every frame and renders one whenever the next to write is missing.
    frame_bytes = 12 * (1 + a.aovs) * 1920 * 1080
    gather = frame_bytes / (a.bandwidth_gbs * 1e3)
    auto = [r for r in ranks_list if 500 >= 2 * r]
    out.append(f"\nillum-mpi --units frames (what --units auto picks for 500 frames at "
               f"R <= 250" + (f": R = {', '.join(map(str, auto))} here" if auto else "")
               + f"; a bound, not simulated): another rank's frame reaches rank 0 whole, "
               f"{frame_bytes / 1e6:.1f} MB of float RGB, {gather / 1e3:.1f} ms at "
               f"{a.bandwidth_gbs:g} GB/s, at most {1e6 / gather:.0f} frames a second; rank 0's "
               f"main thread writes every frame, so PNG frames take at least "
               f"{500 * png / 1e6:.1f} s whatever R, as long as one process. R nodes are kept "
               f"busy only while a frame costs one node at least R x {a.png_ms:g} ms (rank 0's "
               f"writing) and (R - 1) x {gather / 1e3:.1f} ms (the link): "
               + ", ".join(f"{r * max(png, gather * (r - 1) / r) / 1e6:.2f} s (R = {r})"
                           for r in ranks_list) + "; this one costs "
               f"{base / 1e3:.2f} ms.")
    if not a.no_sensitivity:
        sensitivity(a, ranks_list, pixels_i, costs_i, base_i, out)
    if not a.no_check:
        # The measured case: 2 ranks x 1 thread on one 2-core machine (shared memory, rank 0's
        # communication thread on its renderer's core) against one process of 2 threads, S1 4K
        # 16 spp.
        shm = argparse.Namespace(**vars(a))
        shm.latency_us, shm.bandwidth_gbs, shm.eager_limit = 1.0, 5.0, 4096
        pixels = tile_pixels(3840, 2160)
        costs = tile_costs(len(pixels), 16 * a.us_per_sample, a.seed)
        s = simulate_frame(2, 1, costs, pixels, shm, blocking=a.blocking_receives,
                           shared_core=True)
        one2 = one_process(costs, 2)
        busiest = max(s["rank_busy"])
        mean = sum(s["rank_busy"]) / 2
        out.append(f"\nCheck against the measured case (S1 4K 16 spp, {16 * a.us_per_sample:g} us "
                   f"a tile, 2 ranks x 1 thread on 2 cores, shared memory: 1 us, 5 GB/s, eager "
                   f"4 KiB, rank 0's thread on its renderer's core): the busiest rank renders "
                   f"in {busiest / 1e3:.0f} ms against {one2 / 1e3:.0f} ms for one process of "
                   f"2 threads, {one2 / busiest:.3f} of its speed (measured 2026-12-16 since "
                   f"the span-by-span datatype: 0.87-0.96 over nine runs, median 0.93; "
                   f"0.80-0.92 before); busiest rank {100 * (busiest / mean - 1):.1f} % over "
                   f"the mean (measured 0.0-0.4 %); {s['requests']} requests a frame (measured "
                   f"10-17); rank 0's time on messages, what illum-mpi times (header, datatype, "
                   f"receive posted), {(s['handle'] + s['datatype']) / 1e3:.2f} ms a frame over "
                   f"{s['requests'] + s['results']} messages, "
                   f"{(s['handle'] + s['datatype']) / (s['requests'] + s['results']):.1f} us a "
                   f"message (measured 14-32 us; 1.6-2.5 ms before the span-by-span datatype); "
                   f"its copying {s['copy'] / 1e3:.0f} ms more; rank 1's lock held "
                   f"{s['w_lock'] / 1e3:.0f} ms.")
    print("\n".join(out))
    print(f"\n(simulated in {time.monotonic() - started:.1f} s)")


if __name__ == "__main__":
    main()
