#!/usr/bin/env python3
"""Are the obstacles family's cages made by the robots alone, or by the walls too?

    cagecheck generate --family obstacles --seed 1 --count 10000 --out SCENES
    python3 tools/study/without_walls.py OUT_DIR SCENES [--jobs N]

OUT_DIR holds the chunks of tools/study/crosscheck_study.sh; SCENES the same scenes written by
`generate` (file names obstacles-1-NNNNN.yaml). The decentralized test leaves obstacles out
(docs/cli.md), so it can only ever see the robots' cage. For every scene the study found caged,
this runs `cagecheck verify` (CAGECHECK, else build/tools/cagecheck) on the scene with its
obstacles removed, with the study's limits, and prints how the decentralized verdict splits by
the robots-alone verdict (docs/crosscheck.md, "Obstacles"):

- open and the robots alone let the object escape: the walls make the cage, which the test
  cannot see -- the expected missed closure;
- open and the robots alone cage it: a missed closure the walls do not explain;
- closed and the robots alone let it escape: a false closure of the robots' cage that the walls
  happen to hide.

First it prints, without running anything, the caged scenes and the missed closures by team size
(robots and walls).

The obstacles are removed by dropping the scene file's `obstacles:` block (the generator writes
it last, one `- vertices:` line per wall), so that the script needs nothing beyond Python.
"""
import json
import os
import subprocess
import sys
import tempfile
from collections import Counter
from concurrent.futures import ThreadPoolExecutor

from summarize import cagecheck_binary, finished_chunks

VERDICTS = {0: "caged", 1: "escapes", 3: "undecided", 4: "immobilized"}  # exit codes, docs/cli.md


def robots_alone(path, lines, directory):
    """The scene (its lines) without its obstacles block (and without the now wrong expectation),
    written to a file of the same name in directory."""
    kept, section = [], None
    for line in lines:
        if not line.startswith(" "):
            section = line.split(":", 1)[0]
        if section not in ("obstacles", "expected_verdict"):
            kept.append(line)
    out = os.path.join(directory, os.path.basename(path))
    with open(out, "w") as f:
        f.writelines(kept)
    return out


def team(lines):
    """(robots, walls) of a generated scene (its lines): one line per robot and per wall."""
    robots, walls, section = 0, 0, None
    for line in lines:
        if not line.startswith(" "):
            section = line.split(":", 1)[0]
        robots += section == "robots" and line.startswith("  - {center")
        walls += section == "obstacles" and line.startswith("  - vertices")
    return robots, walls


def verify(cagecheck, path):
    run = subprocess.run([cagecheck, "verify", path, "--max-arcs", "1024", "--time-limit", "300"],
                         capture_output=True, text=True)
    if run.returncode not in VERDICTS:
        sys.exit(f"{path}: cagecheck verify failed (exit {run.returncode}): {run.stderr}")
    return VERDICTS[run.returncode]


def main(out, scenes, jobs):
    cagecheck = cagecheck_binary()
    caged = []  # (index, decentralized verdict) of every scene the study found caged
    for lines in finished_chunks(out).get("obstacles", []):
        for line in lines[:-1]:
            record = json.loads(line)
            if record.get("exact") == "caged":
                caged.append((record["index"], record["decentral"]))
    caged.sort()
    path = {index: os.path.join(scenes, f"obstacles-1-{index:05d}.yaml") for index, _ in caged}
    lines = {index: open(path[index]).readlines() for index, _ in caged}
    teams = Counter((team(lines[index]), decentral) for index, decentral in caged)
    print("caged scenes (missed closures) by robots and walls:")
    for size in sorted({size for size, _ in teams}):
        both = teams[(size, "closed")] + teams[(size, "open")]
        walls = f"{size[1]} wall" + ("s" if size[1] != 1 else "")
        print(f"  {size[0]} robots, {walls}: {both} ({teams[(size, 'open')]})")
    with tempfile.TemporaryDirectory() as directory:
        paths = [robots_alone(path[index], lines[index], directory) for index, _ in caged]
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            alone = list(pool.map(lambda p: verify(cagecheck, p), paths))
    table = Counter((decentral, verdict) for (_, decentral), verdict in zip(caged, alone))
    print(f"{len(caged)} scenes caged with their walls; verified again with the robots alone:")
    for decentral in ("closed", "open"):
        row = ", ".join(f"{verdict} {table[(decentral, verdict)]}" for verdict in
                        ("caged", "escapes", "undecided", "immobilized"))
        print(f"  decentralized {decentral}: {row}")
    for label, wanted in (("open, robots alone caged", ("open", "caged")),
                          ("closed, robots alone escape", ("closed", "escapes"))):
        hits = [index for (index, decentral), verdict in zip(caged, alone)
                if (decentral, verdict) == wanted]
        if hits:
            print(f"  {label}: #" + ", #".join(map(str, hits)))


if __name__ == "__main__":
    args = sys.argv[1:]
    jobs = 1
    if "--jobs" in args:
        i = args.index("--jobs")
        jobs = int(args[i + 1])
        del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    main(args[0], args[1], jobs)
