#!/usr/bin/env bash
# Pictures end to end (issue 6): every valid scene in data/ renders to a well-formed SVG at two
# orientations; malformed scenes give exit code 2 and no picture; `report` writes a
# well-formed, self-contained page whose exit code is the verdict's; `crosscheck --render`
# draws each disagreement of the saved counterexamples.
# Usage: render_test.sh CAGECHECK_BINARY DATA_DIR
set -uo pipefail
cli=$1
data=$2
source "$(dirname "${BASH_SOURCE[0]}")/../support/tally.sh"
# Well-formed XML (the SVG) or, for the page, well-formed enough that an XML parser reads its SVG.
well_formed() { python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' "$1" 2>> "$work/err.txt"; }

while IFS= read -r scene; do
  for theta in 0 33.5; do
    rm -f "$work/p.svg"
    if "$cli" render "$scene" --theta "$theta" -o "$work/p.svg" 2> "$work/err.txt" && well_formed "$work/p.svg" &&
       grep -q 'class="legend"' "$work/p.svg"; then ok; else bad "render $scene --theta $theta: $(cat "$work/err.txt")"; fi
  done
done < <(find "$data" \( -path "$data/invalid" -o -path "$data/curved" -o -path "$data/benchmark" \) -prune -o \( -name '*.yaml' -o -name '*.json' \) ! -name '*.witness.json' -print | sort)

for scene in "$data"/invalid/*.yaml "$data"/invalid/*.json; do
  "$cli" render "$scene" -o "$work/bad.svg" 2> "$work/err.txt"; code=$?
  if [ $code -eq 2 ] && [ ! -e "$work/bad.svg" ] && grep -q "^error: " "$work/err.txt"; then ok; else bad "render $scene: exit $code"; fi
  "$cli" report "$scene" -o "$work/bad.html" 2> "$work/err.txt"; code=$?
  if [ $code -eq 2 ] && [ ! -e "$work/bad.html" ]; then ok; else bad "report $scene: exit $code"; fi
done

# Reports: exit code of the verdict, slider and verdict present, nothing loaded from outside.
check_report() {  # scene expected-exit expected-verdict
  rm -f "$work/r.html"
  "$cli" report "$1" --max-slices 12 -o "$work/r.html" 2> "$work/err.txt"; code=$?
  if [ $code -eq "$2" ] && grep -q "id=\"verdict\" class=\"verdict $3\">$3<" "$work/r.html" &&
     grep -q 'id="theta-slider"' "$work/r.html" && [ "$(grep -c 'class="slice-view"' "$work/r.html")" -eq 12 ] &&
     ! grep -q -e 'src=' -e '<link' "$work/r.html"; then ok; else bad "report $1: exit $code $(cat "$work/err.txt")"; fi
}
check_report "$data/paper/fig11-four-robots-closed.yaml" 0 caged
check_report "$data/examples/bar-must-rotate-to-escape.yaml" 1 escapes
if grep -q 'id="play"' "$work/r.html"; then ok; else bad "escape report without a play button"; fi

# report --margin, --gravity (issue 21): their sections and pictures, inline; the verdict's exit
# code still; a bad gravity is a usage error with no page.
"$cli" report "$data/examples/square-ring-of-four.yaml" --max-slices 4 --margin -o "$work/m.html" 2> "$work/err.txt"; code=$?
if [ $code -eq 0 ] && grep -q '<h2>Robustness margin</h2>' "$work/m.html" && grep -q 'id="margin-lower"' "$work/m.html" &&
   grep -q 'class="outline"' "$work/m.html" && ! grep -q '<?xml' "$work/m.html"; then ok; else bad "report --margin: exit $code $(cat "$work/err.txt")"; fi
"$cli" report "$data/examples/square-in-a-well.yaml" --max-slices 4 --gravity 0,-1 -o "$work/e.html" 2> "$work/err.txt"; code=$?
if [ $code -eq 1 ] && grep -q '<h2>Escape energy</h2>' "$work/e.html" && grep -q 'id="energy-highlight-pose"' "$work/e.html"; then ok; else bad "report --gravity: exit $code $(cat "$work/err.txt")"; fi
"$cli" report "$data/examples/square-in-a-well.yaml" --gravity 0,0 -o "$work/g.html" 2> "$work/err.txt"; code=$?
if [ $code -eq 64 ] && [ ! -e "$work/g.html" ] && grep -q -- "--gravity: expected GX,GY" "$work/err.txt"; then ok; else bad "report --gravity 0,0: exit $code"; fi

# A bad --theta is a usage error with no picture.
"$cli" render "$data/paper/fig11-four-robots-closed.yaml" --theta abc -o "$work/t.svg" 2> /dev/null; code=$?
if [ $code -eq 64 ] && [ ! -e "$work/t.svg" ]; then ok; else bad "render --theta abc: exit $code"; fi

# crosscheck --render: one picture per disagreement (the saved counterexamples are already
# shrunk; shrinking them again would only cost time).
"$cli" crosscheck "$data"/crosscheck/*.yaml --jobs 1 --no-shrink --render "$work/pictures" > "$work/cc.txt" 2> "$work/err.txt"
expected=$(ls "$data"/crosscheck/*.yaml | wc -l)
drawn=$(ls "$work/pictures"/*.svg 2> /dev/null | wc -l)
if [ "$drawn" -eq "$expected" ]; then ok; else bad "crosscheck --render drew $drawn of $expected disagreements: $(cat "$work/cc.txt" "$work/err.txt")"; fi
for p in "$work/pictures"/*.svg; do
  if well_formed "$p" && grep -q -e 'false-closure: ' -e 'missed-closure: ' "$p"; then ok; else bad "picture $p"; fi
done

tally "render checks"
