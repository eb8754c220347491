#!/usr/bin/env python3
"""The arrows between the library's rooms, and a check that none runs back up.

    tools/room_arrows.py

Reads every include of lib/src/<room>/ and lib/include/cagecheck/<room>/ and prints, for each
room, the rooms it includes. The rooms are ordered from the bottom up (docs/architecture.md);
a room may include only rooms below it. Exit 1 when one includes a room above it, or when a
folder is not one of the rooms.
"""
import collections
import os
import re
import sys

ROOMS = [
    "geometry", "scene", "witness", "slice", "closure", "decentral", "quality", "sim", "render", "io"
]
INCLUDE = re.compile(r'#include [<"](?:cagecheck/)?([a-z_]+)/')


def arrows(root):
    found = collections.defaultdict(set)
    unknown = set()
    for base in ("lib/src", "lib/include/cagecheck"):
        for folder, _, files in os.walk(os.path.join(root, base)):
            room = os.path.relpath(folder, os.path.join(root, base)).split(os.sep)[0]
            if room == ".":
                continue
            if room not in ROOMS:
                unknown.add(os.path.join(base, room))
                continue
            for name in files:
                with open(os.path.join(folder, name), encoding="utf-8") as f:
                    for target in INCLUDE.findall(f.read()):
                        if target in ROOMS and target != room:
                            found[room].add(target)
    return found, unknown


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    found, unknown = arrows(root)
    bad = []
    for room in ROOMS:
        below = sorted(found[room], key=ROOMS.index)
        print(f"{room:10s} -> {', '.join(below) if below else '(nothing)'}")
        bad += [(room, t) for t in below if ROOMS.index(t) > ROOMS.index(room)]
    for room, target in bad:
        print(f"room_arrows: {room} includes {target}, a room above it", file=sys.stderr)
    for folder in sorted(unknown):
        print(f"room_arrows: {folder} is not one of the rooms {', '.join(ROOMS)}", file=sys.stderr)
    return 1 if bad or unknown else 0


if __name__ == "__main__":
    sys.exit(main())
