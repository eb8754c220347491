#!/usr/bin/env bash
# End-to-end checks of the cagecheck CLI: every scene in data/ slices, every malformed scene in
# data/invalid/ gives its documented message and exit code 2 and leaves no output file.
# Usage: cli_test.sh CAGECHECK_BINARY DATA_DIR
set -uo pipefail
cli=$1
data=$2
source "$(dirname "${BASH_SOURCE[0]}")/../support/tally.sh"

# Every valid scene: text and JSON reports, exit 0.
while IFS= read -r scene; do
  if "$cli" slice "$scene" --theta 0 > "$work/out.txt" 2> "$work/err.txt" &&
     grep -q "component        bounded:" "$work/out.txt"; then ok; else bad "slice $scene: $(cat "$work/err.txt")"; fi
  if "$cli" slice "$scene" --theta 17.5 --json -o "$work/out.json" 2> "$work/err.txt" &&
     grep -q '"command": "slice"' "$work/out.json"; then ok; else bad "slice --json $scene: $(cat "$work/err.txt")"; fi
  rm -f "$work/out.json"
  "$cli" decentral "$scene" --json -o "$work/out.json" 2> "$work/err.txt"; code=$?
  if { [ $code -eq 0 ] && grep -q '"verdict": "closed"' "$work/out.json"; } ||
     { [ $code -eq 1 ] && grep -q '"verdict": "open"' "$work/out.json"; }; then ok; else bad "decentral $scene: exit $code $(cat "$work/err.txt")"; fi
  rm -f "$work/out.json"
done < <(find "$data" \( -path "$data/invalid" -o -path "$data/curved" -o -path "$data/benchmark" \) -prune -o \( -name '*.yaml' -o -name '*.json' \) -print | sort)

# Every malformed scene: the expected message, exit code 2, no output file.
for scene in "$data"/invalid/*.yaml "$data"/invalid/*.json; do
  if [[ $scene == *.json ]]; then expect=$(cat "$scene.expect"); else expect=$(head -n 1 "$scene" | sed 's/^# expect: //'); fi
  for command in check slice; do
    "$cli" $command "$scene" $([ $command = slice ] && echo "-o $work/partial.json") > /dev/null 2> "$work/err.txt"
    code=$?
    if [ $code -ne 2 ]; then bad "$command $scene: exit code $code, expected 2"; continue; fi
    if ! grep -qF -- "$expect" "$work/err.txt"; then bad "$command $scene: message '$(cat "$work/err.txt")' lacks '$expect'"; continue; fi
    if [ -e "$work/partial.json" ]; then bad "$command $scene: left an output file"; rm -f "$work/partial.json"; continue; fi
    ok
  done
done

# Verdicts of the scenes that name one: tests/cli/regression_test.sh (ctest: regression_corpus).

# crosscheck: the kept counterexamples.
# Saved as found (--no-shrink): shrinking is tested in decentralized_test.cpp, and takes long here.
# Each file's name says which way it disagrees; every one must still disagree that way.
false_count=$(ls "$data"/crosscheck/false-closure-*.yaml | wc -l)
missed_count=$(ls "$data"/crosscheck/missed-closure-*.yaml | wc -l)
# A time limit far above what any of them takes: their verdicts must not depend on the machine's
# speed (under the sanitizers star-seed1-9992, 1.7 s in Release, passed the default 20 s).
if "$cli" crosscheck "$data"/crosscheck/*.yaml --jobs 2 --no-shrink --time-limit 600 --save-disagreements "$work/dis" > "$work/cross.txt" 2>&1 &&
   [ "$(grep -c "^  false-closure: " "$work/cross.txt")" -eq "$false_count" ] &&
   [ "$(grep -c "^  missed-closure: " "$work/cross.txt")" -eq "$missed_count" ] &&
   [ "$(ls "$work"/dis/false-closure-*.yaml | wc -l)" -eq "$false_count" ]; then ok; else bad "crosscheck on data/crosscheck: $(cat "$work/cross.txt")"; fi
# The same results whatever --jobs: tests/cli/determinism_test.sh.

# Sampled mode's claims have their own words and exit codes (5, 6), never a proof's (0, 1).
"$cli" verify "$data/examples/sampling-misses-escape.yaml" --mode sampled --slices 72 > "$work/s.txt" 2>&1; code=$?
if [ $code -eq 5 ] && grep -q "verdict          closed-at-samples" "$work/s.txt"; then ok; else bad "sampled closed: exit $code $(cat "$work/s.txt")"; fi
"$cli" verify "$data/examples/square-two-robots.yaml" --mode sampled --slices 36 --json > "$work/s.txt" 2>&1; code=$?
if [ $code -eq 6 ] && grep -q '"verdict": "open-at-samples"' "$work/s.txt"; then ok; else bad "sampled open: exit $code $(cat "$work/s.txt")"; fi

# A cage's bounds: tightened by default (both bounds of each pair, how far apart), the proof's own
# with --bounds-tolerance 1, a tolerance outside [0, 1] a usage error.
"$cli" verify "$data/examples/bar-rotation-bounded.yaml" --json > "$work/b.json" 2>&1; code=$?
if [ $code -eq 0 ] && grep -q '"reached"' "$work/b.json" && grep -q '"bounds_gap"' "$work/b.json"; then ok; else bad "verify bounds: exit $code $(cat "$work/b.json")"; fi
"$cli" verify "$data/examples/bar-rotation-bounded.yaml" --bounds-tolerance 1 --json > "$work/b.json" 2>&1; code=$?
if [ $code -eq 0 ] && ! grep -q '"reached"' "$work/b.json" && ! grep -q '"bounds_gap"' "$work/b.json"; then ok; else bad "verify --bounds-tolerance 1: exit $code $(cat "$work/b.json")"; fi
"$cli" verify "$data/examples/bar-rotation-bounded.yaml" --bounds-tolerance 0.5 > "$work/b.txt" 2>&1; code=$?
if [ $code -eq 0 ] && grep -q "(and reaches at least \[" "$work/b.txt" && grep -q "^  bounds         " "$work/b.txt"; then ok; else bad "verify --bounds-tolerance 0.5: exit $code $(cat "$work/b.txt")"; fi
"$cli" verify "$data/examples/bar-rotation-bounded.yaml" --bounds-tolerance 2 > /dev/null 2>&1; code=$?
if [ $code -eq 64 ]; then ok; else bad "--bounds-tolerance 2: exit code $code, expected 64"; fi

# Usage errors: exit code 64.
"$cli" slice > /dev/null 2>&1; code=$?
if [ $code -eq 64 ]; then ok; else bad "missing scene argument: exit code $code, expected 64"; fi
"$cli" slice "$data/examples/square-four-robots.yaml" --theta abc > /dev/null 2>&1; code=$?
if [ $code -eq 64 ]; then ok; else bad "bad --theta: exit code $code, expected 64"; fi
"$cli" frobnicate > /dev/null 2>&1; code=$?
if [ $code -eq 64 ]; then ok; else bad "unknown command: exit code $code, expected 64"; fi
# A missing file is invalid input (exit 2) with its name in the message.
"$cli" slice "$work/nope.yaml" 2> "$work/err.txt" > /dev/null; code=$?
if [ $code -eq 2 ] && grep -q "nope.yaml: cannot open the file: No such file or directory" "$work/err.txt"; then ok; else bad "missing file: exit $code"; fi

# margin: a scene that escapes has no margin (exit 1); a cage gets its proven lower bound as JSON.
"$cli" margin "$data/examples/square-two-robots.yaml" --steps 2 > "$work/margin.txt" 2>&1; code=$?
if [ $code -eq 1 ] && grep -q 'no cage to measure' "$work/margin.txt" && grep -q 'clearance at least' "$work/margin.txt"; then ok; else bad "margin on an escape: exit $code"; fi
"$cli" margin "$data/examples/box-of-obstacles.json" --obstacles --steps 3 --json > "$work/margin-walls.json" 2>&1; code=$?
if [ $code -eq 0 ] && grep -q '"obstacles": true' "$work/margin-walls.json" && grep -q '"exact": "3/8"' "$work/margin-walls.json"; then ok
else bad "margin --obstacles on the box: exit $code $(cat "$work/margin-walls.json")"; fi
# margin and energy pictures: well-formed SVG with what they promise (the energy's highest pose).
"$cli" margin "$data/examples/square-ring-of-four.yaml" --tolerance 0.5 --max-arcs 256 --svg-lower "$work/lower.svg" --svg-breaking "$work/breaking.svg" > /dev/null 2>&1; code=$?
if [ $code -eq 0 ] && python3 -c "import xml.dom.minidom,sys; [xml.dom.minidom.parse(f) for f in sys.argv[1:]]" "$work/lower.svg" "$work/breaking.svg" && grep -q 'witness-path' "$work/breaking.svg"; then ok
else bad "margin --svg-lower/--svg-breaking: exit $code"; fi
"$cli" energy "$data/examples/square-in-a-well.yaml" --svg "$work/energy.svg" --json > "$work/energy.json" 2>&1; code=$?
if [ $code -eq 0 ] && python3 -c "import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])" "$work/energy.svg" && grep -q 'highest pose: rise 2.0' "$work/energy.svg" && grep -q '"witness_peak"' "$work/energy.json"; then ok
else bad "energy --svg on the well: exit $code $(cat "$work/energy.json")"; fi
"$cli" energy "$data/examples/square-in-a-well.yaml" --gravity 0,0 > /dev/null 2>&1; code=$?
if [ $code -eq 64 ]; then ok; else bad "energy --gravity 0,0: exit $code, expected 64"; fi
"$cli" margin "$data/examples/annulus-robot-in-hole.yaml" --steps 2 --per-robot --max-arcs 256 > "$work/margin-robots.txt" 2>&1; code=$?
if [ $code -eq 0 ] && grep -q 'robots\[0\] *essential' "$work/margin-robots.txt"; then ok
else bad "margin --per-robot on the annulus: exit $code $(cat "$work/margin-robots.txt")"; fi
"$cli" margin "$data/examples/annulus-robot-in-hole.yaml" --steps 2 --json --max-arcs 256 > "$work/margin.json" 2>&1; code=$?
if [ $code -eq 0 ] && grep -q '"exact": "3/8"' "$work/margin.json" && grep -q '"upper": null' "$work/margin.json"; then ok
else bad "margin --json on the annulus: exit $code $(cat "$work/margin.json")"; fi

# Curved outlines (data/curved): verify and check read them, verify says which polygons decided
# and writes the outer polygons' witness, which validate accepts; other commands refuse them with
# the place and the reason (exit 2), and a bad --flatten-tolerance is a usage error.
"$cli" verify "$data/curved/disc-in-six-robots.yaml" --json > "$work/curved.json" 2> "$work/err.txt"; code=$?
if [ $code -eq 0 ] && grep -q '"carried_by": "inner"' "$work/curved.json"; then ok; else bad "verify curved: exit $code $(cat "$work/err.txt")"; fi
"$cli" verify "$data/curved/disc-escapes-wide-ring.yaml" --flatten-tolerance 1/500 --witness "$work/curved-w.json" > "$work/curved.txt" 2> "$work/err.txt"; code=$?
if [ $code -eq 1 ] && grep -q 'the outer polygons (.* object vertices) decided' "$work/curved.txt" &&
   "$cli" validate "$data/curved/disc-escapes-wide-ring.yaml" "$work/curved-w.json" --flatten-tolerance 1/500 > /dev/null; then ok
else bad "verify/validate curved escape: exit $code $(cat "$work/err.txt")"; fi
if "$cli" check "$data/curved/ring-around-robot.yaml" | grep -q 'curved outline of 2 closed curve'; then ok; else bad "check curved"; fi
"$cli" slice "$data/curved/disc-in-six-robots.yaml" > /dev/null 2> "$work/err.txt"; code=$?
if [ $code -eq 2 ] && grep -q "disc-in-six-robots.yaml:[0-9]*:[0-9]*: object.path: this command reads polygons" "$work/err.txt"; then ok; else bad "slice on a curved scene: exit $code $(cat "$work/err.txt")"; fi
"$cli" verify "$data/curved/disc-in-six-robots.yaml" --flatten-tolerance 0 > /dev/null 2> "$work/err.txt"; code=$?
if [ $code -eq 64 ] && grep -q 'must be a positive number' "$work/err.txt"; then ok; else bad "verify --flatten-tolerance 0: exit $code"; fi
printf 'object:\n  path: "M 0 0 L 2 0 Q 3 1 2 2 A 1 1 0 0 1 0 0 Z"\nrobots: []\n' > "$work/arc.yaml"
"$cli" verify "$work/arc.yaml" > "$work/arc.txt" 2> "$work/err.txt"; code=$?
if [ $code -eq 1 ] && grep -q "^verdict *escapes" "$work/arc.txt"; then ok; else bad "verify with an arc: exit $code $(cat "$work/err.txt")"; fi
printf 'object:\n  path: "M 0 0 L 2 0 Q 3 1 2 2 A 1 1 0 2 1 0 0 Z"\nrobots: []\n' > "$work/arc.yaml"
"$cli" verify "$work/arc.yaml" > /dev/null 2> "$work/err.txt"; code=$?
if [ $code -eq 2 ] && grep -q "arc.yaml:2:40: object.path: expected an arc flag (0 or 1), found '2'" "$work/err.txt"; then ok; else bad "verify with a bad arc flag: exit $code $(cat "$work/err.txt")"; fi
# A path whose points lie on one line (found by the fuzzer: an internal error before).
printf 'object:\n  path: "M 0 0 L 0 1 L 0 -1 Z"\nrobots: []\n' > "$work/flat.yaml"
"$cli" verify "$work/flat.yaml" > /dev/null 2> "$work/err.txt"; code=$?
if [ $code -eq 2 ] && grep -q "flat.yaml:2:9: object.path: the path encloses no area: its points lie on one line" "$work/err.txt"; then ok; else bad "verify a path on one line: exit $code $(cat "$work/err.txt")"; fi

"$cli" render "$data/curved/lens-in-six-robots.yaml" -o "$work/lens.svg" 2> "$work/err.txt"; code=$?
if [ $code -eq 0 ] && grep -q 'curves drawn as their inner polygons, within 0.002' "$work/lens.svg"; then ok; else bad "render a curved scene: exit $code $(cat "$work/err.txt")"; fi

# import: drawings and masks into scene files that verify reads (docs/cli.md, "import").
drawings="$data/drawings"
"$cli" import "$drawings/lens-among-robots.svg" --units mm -o "$work/lens.yaml" 2> "$work/err.txt"; code=$?
if [ $code -eq 0 ] && grep -q 'reference: \[40, -40\]' "$work/lens.yaml" && [ "$(grep -c 'center:' "$work/lens.yaml")" -eq 6 ] &&
   "$cli" verify "$work/lens.yaml" | grep -q '^verdict *caged'; then ok; else bad "import lens: exit $code $(cat "$work/err.txt")"; fi
for icon in "$drawings"/bootstrap-*.svg; do
  if "$cli" import "$icon" -o "$work/icon.yaml" 2> /dev/null && "$cli" check "$work/icon.yaml" > /dev/null; then ok; else bad "import $icon"; fi
done
"$cli" import "$drawings/ring-mask.png" --pixel-size 0.1 -o "$work/ring.yaml" 2> "$work/err.txt"; code=$?
sed -i 's/^robots: \[\]/robots:\n  - {center: [3.05, -3.05], radius: 0.5}/' "$work/ring.yaml"
if [ $code -eq 0 ] && grep -q '^flatten_tolerance: 0.2' "$work/ring.yaml" &&
   "$cli" verify "$work/ring.yaml" | grep -q '^verdict *caged'; then ok; else bad "import mask: exit $code $(cat "$work/err.txt")"; fi
"$cli" import "$drawings/ring-mask.png" -o "$work/no.yaml" 2> "$work/err.txt"; code=$?
if [ $code -eq 64 ] && grep -q 'needs --pixel-size' "$work/err.txt" && [ ! -e "$work/no.yaml" ]; then ok; else bad "import mask without --pixel-size: exit $code"; fi
printf '<svg xmlns="http://www.w3.org/2000/svg">\n  <path d="M 0 0 H 4 V 4 Z"/>\n  <text x="1">label</text>\n</svg>\n' > "$work/text.svg"
"$cli" import "$work/text.svg" -o "$work/no.yaml" 2> "$work/err.txt"; code=$?
if [ $code -eq 2 ] && grep -q 'text.svg:3:3: text: text is not read' "$work/err.txt" && [ ! -e "$work/no.yaml" ]; then ok; else bad "import with text: exit $code $(cat "$work/err.txt")"; fi
printf '<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 H 4 V 4 H 0 Z"/><path d="M 6 0 H 7 V 1 H 6 Z M 6.5 0.5 L 6.6 0.5 L 6.5 0.6 Z M 6.5 0.5 L 6.6 0.6 L 6.5 0.7 Z" fill-rule="evenodd"/></svg>\n' > "$work/cross.svg"
"$cli" import "$work/cross.svg" -o "$work/no.yaml" 2> "$work/err.txt"; code=$?
if [ $code -eq 2 ] && grep -q 'cross.svg: path (line 1), the scene.s obstacles\[0\]' "$work/err.txt" && [ ! -e "$work/no.yaml" ]; then ok; else bad "import with an obstacle of three subpaths: exit $code $(cat "$work/err.txt")"; fi

# --version is the project's version in CMakeLists.txt.
version=$(sed -n 's/^project(cagecheck VERSION \([0-9.]*\).*/\1/p' "$data/../CMakeLists.txt")
if [ -n "$version" ] && [ "$("$cli" --version)" = "cagecheck $version" ]; then ok; else bad "--version: $("$cli" --version), CMakeLists.txt says $version"; fi

tally "cli"
