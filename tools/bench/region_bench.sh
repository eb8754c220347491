#!/usr/bin/env bash
# Caging regions (issue 37, item 5): `cagecheck region` on 2 worker processes (--jobs 2) at its
# defaults — robot 0 of the paper's Fig. 11 at 1% of the object's diameter, every robot of a
# hexagon's ring of eight (--all), the cost against 1/h, the per-cell arc limit's price — then
# region_bench (one process) level by level, to say where the time goes. Prints a Markdown
# section for docs/benchmarks.md (run_benchmarks.sh calls it).
# Usage: tools/bench/region_bench.sh BUILD_DIR [--quick]
set -euo pipefail
build_dir=$1
shift
quick=0
[ "${1:-}" = "--quick" ] && quick=1
cli="$build_dir/tools/cagecheck"
fig11=data/paper/fig11-four-robots-closed.yaml
ring8=data/examples/hexagon-ring-of-eight.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Debian's interpreter, as every script of the project.
py=/usr/bin/python3

# region NAME SCENE ARGS...: one run, its JSON in $work/NAME.json and its wall time in .wall.
region() {
  local name=$1 scene=$2 start end
  shift 2
  start=$(date +%s.%N)
  "$cli" region "$scene" --jobs 2 --json -o "$work/$name.json" "$@"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }' > "$work/$name.wall"
}
# The default resolution of a scene's robot 0 (1% of the object's diameter), as the report has it.
one_percent() {
  "$cli" region "$1" --robot 0 --jobs 1 --budget 0.001 --json | $py -c \
    'import json, sys; print(json.load(sys.stdin)["region"]["resolution"])'
}
at_percent() {  # at_percent ONE_PERCENT P: P% as a decimal text
  $py -c "import sys; print('%.7g' % (float(sys.argv[1]) * float(sys.argv[2])))" "$1" "$2"
}

load=$(cut -d' ' -f1 /proc/loadavg)  # over the minute before the runs
fig11_h=$(one_percent "$fig11")
ring8_h=$(one_percent "$ring8")
# The main runs at `main`% (the default resolution, 1%; 8% with --quick), the cost against 1/h
# at `percents` besides, the arc limit's price at 4% with `effort` arcs besides the default.
if [ "$quick" = 1 ]; then
  main=8
  percents=""
  effort=""
  region fig11-main "$fig11" --robot 0 --resolution "$(at_percent "$fig11_h" 8)"
  region ring8-all "$ring8" --all --resolution "$(at_percent "$ring8_h" 8)"
else
  main=1
  percents="8 4 2"
  effort="128 512"
  region fig11-main "$fig11" --robot 0
  region ring8-all "$ring8" --all
fi
for p in $percents; do
  region "fig11-$p" "$fig11" --robot 0 --resolution "$(at_percent "$fig11_h" "$p")"
  region "ring8-$p" "$ring8" --robot 0 --resolution "$(at_percent "$ring8_h" "$p")"
done
for a in $effort; do
  region "fig11-4-arcs$a" "$fig11" --robot 0 --resolution "$(at_percent "$fig11_h" 4)" \
    --max-arcs "$a"
done

commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
$py - "$work" "$main" "$percents" "$effort" "$commit" "$load" <<'EOF'
import json, math, sys
work, main, percents, effort = sys.argv[1], sys.argv[2], sys.argv[3].split(), sys.argv[4].split()
commit, load_average = sys.argv[5], sys.argv[6]

def load(name):
    d = json.load(open(f"{work}/{name}.json"))
    wall = float(open(f"{work}/{name}.wall").read())
    return d, wall

def finest(r):
    # The side of the finest cells: the box halved until its side is at most the resolution.
    side = r["box"][2] - r["box"][0]
    while side > r["resolution"] * (1 + 1e-12):
        side /= 2
    return side

def row(name, r, seconds):
    a = r["area"]
    note = r.get("note") or "-"
    print(f"| {name} | {r['cells']} | {r['verifies']} | {a['caged']:.4f} | {a['undecided']:.4f} "
          f"| {r['undecided_width']:.4f} | {seconds:.1f} | {note} |")

import datetime
print("### Caging regions\n")
print(f"Measured by `tools/bench/region_bench.sh` on {datetime.date.today()} at commit `{commit}` "
      f"(load average over the minute before the runs: {load_average}).\n")
print("`cagecheck region` at its defaults (resolution 1% of the object's diameter, the default "
      "box, each cell's verifies limited to 20 s and 4096 arcs, 600 s for a region) on **2 "
      "worker processes** (`--jobs 2`); wall-clock seconds of single runs. Scenes: "
      "`data/paper/fig11-four-robots-closed.yaml` (robot 0) and "
      "`data/examples/hexagon-ring-of-eight.yaml` (a regular hexagon, width sqrt 3, in eight "
      "robots of radius 1/2, gaps 0.9 of its width). The band width is the undecided cells' "
      "(those that straddle the object's outline apart) mean width.\n")
print("| region | cells | verifies | caged area | undecided area | band width | s | limit |")
print("|---|---|---|---|---|---|---|---|")
f, wall = load("fig11-main")
row(f"Fig. 11, robot 0, {main}% (target at 1%: 30 s)", f["region"], wall)
ring, ring_wall = load("ring8-all")
for r in ring["regions"]:
    row(f"hexagon in 8, robot {r['robot']}, {main}% (target at 1%: 60 s)", r, r["seconds"])
print(f"\nThe ring's eight regions (`--all`) took {ring_wall:.1f} s in all.\n")

print("Cost against 1/h (robot 0; h the finest cells' side):\n")
print("| scene | resolution asked | finest side h | cells | verifies | s |")
print("|---|---|---|---|---|---|")
# Robot 0's runs of each scene, coarse to fine: (percent, report, seconds); 1% is the runs above.
runs = {"fig11": [], "ring8": []}
for p in percents:
    for scene in runs:
        d, s = load(f"{scene}-{p}")
        runs[scene].append((p, d["region"], s))
runs["fig11"].append((main, f["region"], wall))
runs["ring8"].append((main, ring["regions"][0], ring["regions"][0]["seconds"]))
series = {}
for scene, label in (("fig11", "Fig. 11"), ("ring8", "hexagon in 8")):
    pts = []
    for p, r, s in runs[scene]:
        h = finest(r)
        print(f"| {label} | {p}% | {h:.4f} | {r['cells']} | {r['verifies']} | {s:.1f} |")
        if not r.get("note"):
            pts.append((1 / h, s, r["verifies"]))
    series[scene] = pts

def exponent(pts, k):
    if len(set(p[0] for p in pts)) < 2:
        return float("nan")
    xs = [math.log(p[0]) for p in pts]
    ys = [math.log(p[k]) for p in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)

print()
for scene, label in (("fig11", "Fig. 11"), ("ring8", "hexagon in 8")):
    pts = series[scene]
    print(f"- {label}: fitted exponent of seconds against 1/h {exponent(pts, 1):.2f}, of "
          f"verifies {exponent(pts, 2):.2f} (over the runs the budget did not end; 1 is linear)")

if effort:
    print("\nThe per-cell arc limit's price (Fig. 11, robot 0, resolution 4%):\n")
    print("| --max-arcs | verifies | undecided area | band width | s |")
    print("|---|---|---|---|---|")
    for a in effort + ["4096"]:
        d, s = load(f"fig11-4-arcs{a}") if a != "4096" else load("fig11-4")
        r = d["region"]
        print(f"| {a} | {r['verifies']} | {r['area']['undecided']:.4f} | "
              f"{r['undecided_width']:.4f} | {s:.1f} |")
EOF
echo
if [ "$quick" = 1 ]; then
  "$build_dir/tools/bench/region_bench" --percent 8 | sed -n '/level by level/,$p'
else
  "$build_dir/tools/bench/region_bench" --percent 4 | sed -n '/level by level/,$p'
fi
