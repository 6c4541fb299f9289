#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""A projection of illum-mpi (src/illum/mpi/mpi_render.cpp) to R ranks of T threads each.

A discrete-event simulation of one frame of `illum-mpi render`, as the code does it:

- rank 0's T threads take single tiles from the shared counter; its communication thread
  answers requests with chunks of max(1, remaining // (4 R)) tiles from the same counter and
  receives results one at a time (a blocking MPI_Recv, then the unpack), polling with a back-off
  of 50 us doubling to 1 ms while idle, and ends once every tile is in and every rank was told
  the frame is done;
- another rank's threads share the chunks granted; a thread that finds none left asks rank 0
  (holding the rank's lock: the others wait for that grant), and the thread that finishes a
  chunk's last tile packs it and sends it (MPI_Isend) while the threads go on rendering;
- the network: a one-way latency per message and one link into rank 0, shared by every
  result; Open MPI's TCP protocol: a message up to the eager limit (64 KiB) goes at once, a
  longer one sends its first 64 KiB and the rest only after rank 0 has posted the receive and
  the sender next enters MPI (rendezvous), so rank 0's thread waits a round trip and the
  transfer;
- frames one after another: a frame ends when rank 0 has every tile, then an MPI_Allreduce
  (ceil(log2 R) latencies) starts the next.

Rank 0's receiving thread is taken to have a core of its own (in illum-mpi it shares rank 0's
cores with the T rendering threads: at R >= 8 that is under 1/(8 T) of the job). Assumed, not
measured: 1 us a tile to pack on a rank, 2 us to handle a message on rank 0 besides the unpack,
the sender's next MPI call half a tile's time over T away. Per-core tile costs are taken as
constant from 2 to 32 threads a rank.

Efficiency is the speedup over one process with T threads (the same tiles, no MPI) divided by
R. Tile costs are the measured mean times a uniform factor in [0.5, 1.5] (seeded). Standard
library only; runs in a few seconds:

    python3 bench/mpi_projection.py            # the table of bench/README.md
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

# Event kinds.
R0_FREE, W_DONE, GRANT, ARRIVE, POLL = range(5)
# Message kinds (into rank 0).
REQ, RES, RTS = range(3)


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


def simulate_frame(ranks, threads, costs, pixels, a, overlap=False):
    """One frame of illum-mpi; times in microseconds. overlap: every result as if eager."""
    n = len(costs)
    lat = a.latency_us
    bw = a.bandwidth_gbs * 1e3  # bytes per microsecond
    images = 1 + a.aovs
    mean_cost = sum(costs) / n
    progress = mean_cost / (2 * threads)  # until a busy sender next enters MPI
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
         "link_free": 0.0, "link_busy": 0.0, "unpack": 0.0, "wait": 0.0, "handle": 0.0,
         "wait_transfer": 0.0,
         "requests": 0, "results": 0, "largest": 0}
    inbox = deque()
    messages = []

    # Workers (ranks 1 .. R-1).
    w = ranks
    queue = [deque() for _ in range(w)]
    requesting = [False] * w
    waiting = [0] * w
    exhausted = [False] * w
    wlink = [0.0] * w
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

    def worker_free(r, t):
        q = queue[r]
        if q:
            tile = q.popleft()
            push(t + costs[tile], W_DONE, r, tile)
        elif requesting[r]:
            waiting[r] += 1
        elif not exhausted[r]:
            requesting[r] = True
            s["requests"] += 1
            arrive(t + lat, (REQ, r, 0, 0, 0))

    def send_result(r, t, first, last):
        nbytes = 12 + 12 * images * (prefix[last] - prefix[first])
        s["largest"] = max(s["largest"], nbytes)
        if overlap or nbytes <= a.eager_limit:
            start = max(t, wlink[r])
            wlink[r] = start + nbytes / bw
            arrive(link(start, nbytes), (RES, r, first, last, nbytes))
        else:
            # Rendezvous: the first fragment now, the rest once rank 0 has posted the receive.
            start = max(t, wlink[r])
            wlink[r] = start + a.eager_limit / bw
            arrive(link(start, a.eager_limit), (RTS, r, first, last, nbytes))

    for r in range(1, ranks):
        for _ in range(threads):
            worker_free(r, 0.0)
    for _ in range(threads):
        push(0.0, R0_FREE, 0)
    idle = [50.0]
    push(0.0, POLL)

    while events:
        t, _, kind, x, y, z = heapq.heappop(events)
        if kind == R0_FREE:
            if x:
                s["completed"] += 1
            if s["next"] < n:
                tile = s["next"]
                s["next"] += 1
                push(t + costs[tile], R0_FREE, 1)
            else:
                s["r0_end"] = max(s["r0_end"], t)
        elif kind == W_DONE:
            r, tile = x, y
            first = chunk_of[tile]
            chunk_left[first] -= 1
            if chunk_left[first] == 0:
                last = chunk_last[first]
                t += a.pack_us * images * (last - first)
                send_result(r, t, first, last)
            worker_free(r, t)
        elif kind == GRANT:
            r, first, last = x, y, z
            requesting[r] = False
            wake = 1 + waiting[r]
            waiting[r] = 0
            if first < 0:
                exhausted[r] = True
                continue
            chunk_last[first] = last
            chunk_left[first] = last - first
            for i in range(first, last):
                chunk_of[i] = first
            queue[r].extend(range(first, last))
            for _ in range(wake):
                worker_free(r, t)
        elif kind == ARRIVE:
            inbox.append(messages[x])
        elif kind == POLL:
            if s["completed"] >= n and s["told"] >= ranks - 1:
                s["comm_end"] = t
                break
            if not inbox:
                push(t + idle[0], POLL)
                idle[0] = min(idle[0] * 2, 1000.0)
                continue
            idle[0] = 50.0
            mk, r, first, last, nbytes = inbox.popleft()
            if mk == REQ:
                remaining = n - min(s["next"], n)
                chunk = max(1, remaining // (4 * ranks))
                g_first = s["next"]
                s["next"] += chunk
                end = t + a.request_us
                s["handle"] += a.request_us
                if g_first < n:
                    push(end + lat, GRANT, r, g_first, min(g_first + chunk, n))
                else:
                    s["told"] += 1
                    push(end + lat, GRANT, r, -1, -1)
            else:
                got = t
                if mk == RTS:
                    # Rank 0's ack reaches the sender, which answers when next in MPI.
                    start = max(t + lat + progress, wlink[r])
                    rest = nbytes - a.eager_limit
                    wlink[r] = start + rest / bw
                    got = link(start, rest)
                    s["wait_transfer"] += rest / bw
                s["wait"] += got - t
                unpack = a.unpack_us * images * (last - first)
                s["unpack"] += unpack
                s["handle"] += a.request_us
                end = got + unpack + a.request_us
                s["completed"] += last - first
                s["results"] += 1
            push(end, POLL)
    frame = max(s["r0_end"], s["comm_end"])
    sync = math.ceil(math.log2(ranks)) * lat if ranks > 1 else 0.0
    s["frame"] = frame
    s["period"] = frame + sync
    s["comm_busy"] = s["wait"] + s["unpack"] + s["handle"]
    return s


def binds(eff, s, link_in_wait):
    """Which limit the simulated frame hit."""
    frame = s["frame"]
    if eff >= 0.9:
        return "none: compute-bound"
    if s["link_busy"] >= 0.8 * frame:
        return "rank 0's receive bandwidth"
    if s["comm_busy"] >= 0.8 * frame:
        parts = {
            "rank 0's receive bandwidth": link_in_wait,
            "rank 0's serial unpack": s["unpack"],
            "rank 0's blocking receives (a round trip each)": s["wait"] - link_in_wait,
        }
        return max(parts, key=parts.get)
    return "per-frame tail (latency, last tiles)"


def project(name, width, height, mean_us, frames, ranks_list, threads, a, out):
    """One case's table, and what it implies, into `out`; returns the frame periods (us)."""
    periods = {}
    pixels = tile_pixels(width, height)
    costs = tile_costs(len(pixels), mean_us, a.seed)
    base = one_process(costs, threads)
    out.append(f"\n**{name}**: {len(pixels)} tiles a frame, {mean_us:g} us a tile on one core, "
               f"one process of {threads} threads: {base / 1e3:.2f} ms a frame"
               + (f", {frames} frames {frames * base / 1e6:.2f} s" if frames > 1 else "") + ".\n")
    head = ("| R | cores | illum-mpi, a frame | speedup | **efficiency** | rank 0's link busy "
            "| rank 0's receiving thread busy (transfer / unpack / round trips) | binds "
            "| efficiency, receives overlapped |")
    if frames > 1:
        head += " frames as units (job array), rendering only |"
    out.append(head)
    out.append("|" + "---|" * (head.count("|") - 1))
    for ranks in ranks_list:
        s = simulate_frame(ranks, threads, costs, pixels, a)
        periods[ranks] = s["period"]
        o = simulate_frame(ranks, threads, costs, pixels, a, overlap=True)
        speedup = base / s["period"]
        eff = speedup / ranks
        eff_o = base / o["period"] / ranks
        frame = s["frame"]
        transfer = s["wait_transfer"]
        row = (f"| {ranks} | {ranks * threads} | {s['period'] / 1e3:.2f} ms | {speedup:.2f} | "
               f"**{eff:.3f}** | {100 * s['link_busy'] / frame:.0f} % | "
               f"{100 * s['comm_busy'] / frame:.0f} % ("
               f"{100 * transfer / frame:.0f} / {100 * s['unpack'] / frame:.0f} / "
               f"{100 * max(0.0, s['wait'] - transfer) / frame:.0f}) | "
               f"{binds(eff, s, transfer)} | {eff_o:.3f} |")
        if frames > 1:
            per = frames / ranks
            row += f" {per / math.ceil(per):.3f} |"
        out.append(row)
        if a.verbose:
            print(f"  R={ranks}: {s['requests']} requests, {s['results']} results, largest "
                  f"{s['largest']} B, frame {frame:.0f} us", file=sys.stderr)
    # Where tiles pay: the serial work per tile on rank 0 against the tiles' rate from R*T cores.
    serial = (1 + a.aovs) * (a.unpack_us + 12 * TILE * TILE / (a.bandwidth_gbs * 1e3))
    gather = 12 * (1 + a.aovs) * width * height / (a.bandwidth_gbs * 1e3)
    out.append("")
    out.append(f"Rank 0 takes in at most one tile per {serial:.1f} us (unpack, then the transfer "
               f"it waits for): R x {threads} cores are kept busy only while a tile costs at "
               f"least " + ", ".join(f"{r * threads * serial / 1e3:.1f} ms (R = {r}; 4K S1 at about "
                                     f"{r * threads * serial / a.us_per_sample:,.0f} spp)"
                                     for r in ranks_list)
               + f" of one core; this one costs {mean_us / 1e3:.4g} ms. Gathering one frame's "
               f"float RGB into rank 0 alone takes {gather / 1e3:.1f} ms at "
               f"{a.bandwidth_gbs:g} GB/s, whatever the scheduler.")
    return periods, base


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--threads", type=int, default=32, help="threads per rank (32)")
    p.add_argument("--ranks", default="8,64,256", help="R values (8,64,256)")
    p.add_argument("--latency-us", type=float, default=50.0, help="one way, a message (50)")
    p.add_argument("--bandwidth-gbs", type=float, default=1.25,
                   help="GB/s into rank 0 and out of each rank (1.25: 10 Gb/s Ethernet)")
    p.add_argument("--eager-limit", type=int, default=65536,
                   help="bytes; Open MPI 4.1's btl_tcp_eager_limit (65536)")
    p.add_argument("--unpack-us", type=float, default=4.0,
                   help="rank 0's unpack, a tile and an image (4, measured)")
    p.add_argument("--pack-us", type=float, default=1.0, help="a rank's pack, a tile (1)")
    p.add_argument("--request-us", type=float, default=2.0,
                   help="rank 0's handling of a message besides the unpack (2)")
    p.add_argument("--aovs", type=int, default=0, help="AOV images besides the colour (0)")
    p.add_argument("--png-ms", type=float, default=25.0,
                   help="a 1080p PNG frame's compression and write, one core (25, measured)")
    p.add_argument("--us-per-sample", type=float, default=272.0 / 64,
                   help="S1's cost of a tile per sample per pixel, one core (4.25)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--no-check", action="store_true",
                   help="leave out the check against the measured 2-rank case")
    p.add_argument("-v", "--verbose", action="store_true")
    a = p.parse_args()
    ranks_list = [int(r) for r in a.ranks.split(",")]
    started = time.monotonic()
    out = [f"Projection of illum-mpi: {a.threads} threads a rank, {a.latency_us:g} us a "
           f"message, {a.bandwidth_gbs:g} GB/s into rank 0, eager limit {a.eager_limit} B, "
           f"unpack {a.unpack_us:g} us a tile, {a.aovs} AOVs; efficiency = speedup over one "
           f"process of {a.threads} threads / R."]
    project("(i) a 4K still, 64 spp (S1 3840x2160)", 3840, 2160, 272.0, 1, ranks_list,
            a.threads, a, out)
    periods, base = project("(ii) a 1080p animation, 1 spp, 500 frames (S1 1920x1080)", 1920,
                            1080, 6.8, 500, ranks_list, a.threads, a, out)
    # PNG frames: one writer thread beside the render in one process, rank 0 between frames in
    # illum-mpi, every node its own in a job array.
    png = a.png_ms * 1e3
    one = 500 * max(base, png)
    out.append(f"\nWith PNG frames ({a.png_ms:g} ms of one core each to compress and write, "
               f"bench/README.md \"Animation\"): one process {one / 1e6:.1f} s (its writer "
               f"thread binds); illum-mpi "
               + ", ".join(f"{500 * (periods[r] + png) / 1e6:.1f} s (R = {r})" for r in ranks_list)
               + "; a job array of R single-node jobs "
               + ", ".join(f"{math.ceil(500 / r) * max(base, png) / 1e6:.2f} s" for r in ranks_list)
               + " plus each job's start.")
    if not a.no_check:
        # The measured case: 2 ranks x 1 thread on one 2-core machine (shared memory) against
        # one process of 2 threads, S1 4K 16 spp.
        shm = argparse.Namespace(**vars(a))
        shm.latency_us, shm.bandwidth_gbs, shm.eager_limit = 1.0, 5.0, 4096
        pixels = tile_pixels(3840, 2160)
        costs = tile_costs(len(pixels), 68.0, a.seed)
        s = simulate_frame(2, 1, costs, pixels, shm)
        out.append(f"\nCheck against the measured case (S1 4K 16 spp, 2 ranks x 1 thread, shared "
                   f"memory: 1 us, 5 GB/s, eager 4 KiB): {s['period'] / 1e3:.0f} ms against "
                   f"{one_process(costs, 2) / 1e3:.0f} ms for one process of 2 threads, "
                   f"{one_process(costs, 2) / s['period']:.3f} of its speed (measured 0.74-0.93,"
                   f" median 0.91; the model leaves out the 2 cores' sharing with rank 0's "
                   f"receiving thread and MPI's progress); {s['requests']} requests a frame "
                   f"(logged: about 10).")
    print("\n".join(out))
    print(f"\n(simulated in {time.monotonic() - started:.1f} s)")


if __name__ == "__main__":
    main()
