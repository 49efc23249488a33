#!/usr/bin/env python3
"""Fails when a source file includes against the direction of the layout.

The libraries point one way, core <- sim <- search <- experiments, and inside experiments/ the
rooms do too: spec and viewer (beside each other) <- report <- studies <- cli, and python (the
module) beside cli. A file may
include its own folder and the folders below it, nothing else. Run with the repository root;
--self-test checks that a back-edge in a made-up tree is found.
"""
import os, re, sys, tempfile

# folder -> the folders its files may include (besides its own)
ALLOWED = {
    "core": [],
    "sim": ["core"],
    "search": ["core", "sim"],
    "experiments/spec": ["core", "sim", "search"],
    "experiments/viewer": ["core", "sim", "search"],
    "experiments/report": ["core", "sim", "search", "experiments/spec", "experiments/viewer"],
    "experiments/studies": ["core", "sim", "search", "experiments/spec", "experiments/viewer", "experiments/report"],
    "experiments/cli": ["core", "sim", "search", "experiments/spec", "experiments/viewer", "experiments/report",
                        "experiments/studies"],
    # The Python module: beside the command, over the same rooms, never the command's own code.
    "experiments/python": ["core", "sim", "search", "experiments/spec", "experiments/viewer", "experiments/report",
                           "experiments/studies"],
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def room_of(rel):
    best = None
    for room in ALLOWED:
        if rel == room or rel.startswith(room + "/"):
            if best is None or len(room) > len(best):
                best = room
    return best


def violations(root):
    found = []
    for room in ALLOWED:
        top = os.path.join(root, room)
        for dirpath, _, files in os.walk(top):
            for name in files:
                if not name.endswith((".cpp", ".hpp")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root).replace(os.sep, "/")
                if room_of(rel) != room:
                    continue  # a deeper room's file: checked under that room
                text = open(path, encoding="utf-8").read()
                for target in INCLUDE.findall(text):
                    to = room_of(target)
                    if to is None:
                        if "/" in target and target.split("/")[0] in ("core", "sim", "search", "experiments"):
                            found.append(f"{rel}: includes '{target}', which is in no known folder")
                        continue
                    if to != room and to not in ALLOWED[room]:
                        found.append(f"{rel}: includes '{target}' ({to} may not be included from {room})")
    return found


def self_test():
    with tempfile.TemporaryDirectory() as root:
        def put(rel, text):
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            open(os.path.join(root, rel), "w").write(text)
        put("core/a.hpp", '#include "core/b.hpp"\n')
        put("sim/s.cpp", '#include "core/a.hpp"\n#include "sim/s.hpp"\n')
        put("experiments/cli/main.cpp", '#include "experiments/studies/x.hpp"\n')
        if violations(root):
            print("self-test: a clean tree was reported:", violations(root))
            return 1
        put("core/bad.cpp", '#include "sim/s.hpp"\n')
        put("experiments/report/r.cpp", '#include "experiments/cli/commands.hpp"\n')
        put("search/old.cpp", '#include "experiments/gone.hpp"\n')
        put("experiments/python/m.cpp", '#include "experiments/studies/x.hpp"\n#include "experiments/cli/cli_args.hpp"\n')
        v = violations(root)
        if len(v) != 4:
            print("self-test: expected 4 violations, got", v)
            return 1
    print("self-test: ok")
    return 0


if __name__ == "__main__":
    if "--self-test" in sys.argv:
        sys.exit(self_test())
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    v = violations(root)
    for line in v:
        print(line)
    print(f"{len(v)} includes against the layout's direction" if v else "include direction: ok")
    sys.exit(1 if v else 0)
