#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Fingerprints of translation units for scripts/tidy.sh's record of clean results.

    scripts/tidy_fingerprints.py ROOT BUILD_DIR FILE...

Prints "FINGERPRINT FILE" for each FILE (a path relative to ROOT, in BUILD_DIR's
compile_commands.json). A fingerprint is the SHA-256 of everything clang-tidy's result on the
file depends on: clang-tidy's version, ROOT/.clang-tidy, the file's compile command (the
source, build and output paths made relative; -Werror left out, since .clang-tidy makes every
warning an error anyway), and the name and contents of every file the compiler reads for it
(`c++ -M`: the file itself, the project's headers, generated headers and the system's headers,
so that a changed Debian package changes it too). Two checkouts at different paths, with a
ci or release build of the same sources, give the same fingerprints.
"""

import hashlib
import json
import os
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def main():
    root = os.path.realpath(sys.argv[1])
    build = os.path.realpath(sys.argv[2])
    files = sys.argv[3:]
    with open(os.path.join(build, "compile_commands.json"), encoding="utf-8") as f:
        db = {os.path.realpath(e["file"]): e for e in json.load(f)}
    version = subprocess.run(["clang-tidy", "--version"], capture_output=True, text=True,
                             check=True).stdout
    with open(os.path.join(root, ".clang-tidy"), "rb") as f:
        config = f.read()

    def normal(text):
        return text.replace(build, "@BUILD@").replace(root, "@ROOT@")

    contents = {}

    def content_hash(path):
        if path not in contents:
            try:
                with open(path, "rb") as f:
                    contents[path] = hashlib.sha256(f.read()).hexdigest()
            except OSError:
                contents[path] = "missing"
        return contents[path]

    def fingerprint(rel):
        entry = db.get(os.path.realpath(os.path.join(root, rel)))
        if entry is None:
            return None
        args = entry.get("arguments") or shlex.split(entry["command"])
        kept, skip = [], False
        for a in args:
            if skip:
                skip = False
                continue
            if a == "-o":
                skip = True
                continue
            if a in ("-c", "-Werror") or os.path.realpath(os.path.join(entry["directory"], a)) == \
                    os.path.realpath(entry["file"]):
                continue
            kept.append(a)
        deps = subprocess.run(kept + ["-M", entry["file"]], cwd=entry["directory"],
                              capture_output=True, text=True)
        if deps.returncode != 0:
            return None
        names = deps.stdout.replace("\\\n", " ").split()[1:]  # after "target.o:"
        h = hashlib.sha256()
        h.update(version.encode())
        h.update(config)
        h.update(normal(" ".join(kept[1:])).encode())  # the compiler's own path left out
        paths = {os.path.realpath(os.path.join(entry["directory"], n)) for n in names}
        for shown, path in sorted((normal(p), p) for p in paths):
            h.update(f"\n{shown} {content_hash(path)}".encode())
        return h.hexdigest()

    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        for rel, fp in zip(files, pool.map(fingerprint, files)):
            if fp:
                print(fp, rel)


if __name__ == "__main__":
    main()
