#!/usr/bin/env bash
# What a new user hit (issue 19), end to end: unwritable output paths, check refusing what verify
# refuses, one size guard for every input file, one --threshold parser, strict JSON, suggestions
# for misspelt commands and options, a scene given for a trajectory, the operating system's
# reason for an unreadable file, exit codes in every --help, the scene's name in the reports,
# and no reference to files outside the repository.
# Usage: new_user_test.sh CAGECHECK_BINARY DATA_DIR
set -uo pipefail
cli=$1
data=$2
root=$(cd "$data/.." && pwd)
source "$(dirname "${BASH_SOURCE[0]}")/../support/tally.sh"
expect() {  # expect CODE PATTERN FILE DESCRIPTION
  if [ "$code" -eq "$1" ] && grep -q -- "$2" "$3"; then ok; else bad "$4: exit $code, $(head -c 400 "$3")"; fi
}
two="$data/examples/square-two-robots.yaml"
four="$data/examples/square-four-robots.yaml"

# 2. An output path that cannot be written is the user's error (exit 2, path and reason), found
# before the work; nothing is left behind.
"$cli" verify "$four" --witness /nonexistent/dir/w.json > "$work/out" 2> "$work/err"; code=$?
expect 2 "/nonexistent/dir/w.json: cannot create the output file: no directory /nonexistent/dir" "$work/err" "verify --witness to a missing directory"
if ! grep -q "internal error" "$work/err"; then ok; else bad "an unwritable path reported as an internal error"; fi
"$cli" render "$two" -o /nonexistent/x.svg > /dev/null 2> "$work/err"; code=$?
expect 2 "/nonexistent/x.svg: cannot create the output file" "$work/err" "render -o to a missing directory"
"$cli" verify "$two" -o "$work" > /dev/null 2> "$work/err"; code=$?
expect 2 "it is a directory" "$work/err" "verify -o DIRECTORY"
"$cli" generate --family ring --count 1 --out /proc/no-such-dir > /dev/null 2> "$work/err"; code=$?
expect 2 "cannot create the output directory" "$work/err" "generate --out an impossible directory"
for sub in slice decentral report simulate verify-trajectory; do
  target=$two
  [ "$sub" = verify-trajectory ] && target=$data/examples/square-two-robots.yaml
  "$cli" "$sub" "$target" -o /nonexistent/out > /dev/null 2> "$work/err"; code=$?
  if [ "$sub" = verify-trajectory ]; then expect 2 "" "$work/err" "$sub -o missing dir"; else
    expect 2 "/nonexistent/out: cannot create the output file" "$work/err" "$sub -o to a missing directory"; fi
done

# A write that fails after the work (here: a file-size limit, so that writing more than 1 KB
# fails with EFBIG) still reports the verdict, exits 2 and leaves no partial file.
(trap '' XFSZ; ulimit -f 1; "$cli" verify "$data/examples/bar-must-rotate-to-escape.yaml" --witness "$work/big-w.json" \
   > "$work/out" 2> "$work/err"); code=$?
expect 2 "^verdict          escapes" "$work/out" "a late witness write failure still prints the verdict"
expect 2 "big-w.json: cannot write the output file: File too large" "$work/err" "a late write failure names the reason"
if [ -z "$(ls -a "$work" | grep big-w)" ]; then ok; else bad "a failed write left a file behind"; fi
(trap '' XFSZ; ulimit -f 1; "$cli" verify "$data/examples/bar-must-rotate-to-escape.yaml" --json -o "$work/big.json" \
   > "$work/out" 2> "$work/err"); code=$?
expect 2 '"verdict": "escapes"' "$work/out" "a late report write failure prints the report on stdout"

# 3. check refuses what verify refuses (a robot overlapping the object).
"$cli" check "$data/regression/robot-overlaps-object.yaml" > /dev/null 2> "$work/err"; code=$?
expect 2 "robots\[0\]: overlaps the object at its pose" "$work/err" "check on an overlapping robot"
"$cli" check "$two" > "$work/out" 2>&1; code=$?
expect 0 "valid scene" "$work/out" "check on a valid scene"

# 4. One input reader for scenes, trajectories and witnesses: the 64 MiB guard everywhere.
truncate -s 65M "$work/huge.yaml"
for sub in check verify-trajectory; do
  "$cli" $sub "$work/huge.yaml" > /dev/null 2> "$work/err"; code=$?
  expect 2 "huge.yaml: the file is larger than 64 MiB" "$work/err" "$sub on a 65 MiB file"
done
"$cli" validate "$two" "$work/huge.yaml" > /dev/null 2> "$work/err"; code=$?
expect 2 "huge.yaml: the file is larger than 64 MiB" "$work/err" "validate on a 65 MiB witness"

# 5. One --threshold parser: validate refuses what verify refuses.
"$cli" verify "$two" --witness "$work/w.json" > /dev/null 2>&1
for t in foo -1 nan 0; do
  for sub in verify validate; do
    if [ $sub = verify ]; then "$cli" verify "$two" --threshold "$t" > /dev/null 2> "$work/err"; code=$?
    else "$cli" validate "$two" "$work/w.json" --threshold "$t" > /dev/null 2> "$work/err"; code=$?; fi
    expect 64 "expected a positive number or inf" "$work/err" "$sub --threshold $t"
  done
done
"$cli" validate "$two" "$work/w.json" --threshold inf > "$work/out" 2>&1; code=$?
expect 0 "valid" "$work/out" "validate --threshold inf"

# 6. A .json scene must be JSON: a trailing comma is refused with its place.
printf '{"object": {"vertices": [[0,0],[1,0],[0,1],]}, "robots": []}\n' > "$work/comma.json"
"$cli" check "$work/comma.json" > /dev/null 2> "$work/err"; code=$?
expect 2 "comma.json:1:44: not valid JSON" "$work/err" "trailing comma in JSON"
printf '{"object": {"vertices": [[0,0],[1,0],[0,1]]}, "robots": []}\n' > "$work/fine.json"
"$cli" check "$work/fine.json" > "$work/out" 2>&1; code=$?
expect 0 "valid scene" "$work/out" "strict JSON accepted"

# 8. README's summary of the cross-check says for which families it was measured.
if grep -q "Measured on those six generator families" "$root/README.md" &&
   ! grep -q "false cages only for$" "$root/README.md"; then ok; else bad "README's cross-check summary reads as a general claim"; fi

# 9. Misspelt commands and options get the nearest name.
"$cli" verfy "$two" > /dev/null 2> "$work/err"; code=$?
expect 64 "unknown command 'verfy'; did you mean 'verify'?" "$work/err" "misspelt command"
"$cli" verify "$two" --thresold 1 > /dev/null 2> "$work/err"; code=$?
expect 64 "unknown option '--thresold'; did you mean '--threshold'?" "$work/err" "misspelt option"

# 10. A scene where a trajectory belongs.
"$cli" render "$two" --frame 3 -o "$work/x.svg" > /dev/null 2> "$work/err"; code=$?
expect 2 "this is a scene file, not a trajectory" "$work/err" "render --frame on a scene"
"$cli" verify-trajectory "$two" > /dev/null 2> "$work/err"; code=$?
expect 2 "this is a scene file, not a trajectory" "$work/err" "verify-trajectory on a scene"

# 11. An unreadable file: the operating system's reason, no invented place.
"$cli" check "$work/nope.yaml" > /dev/null 2> "$work/err"; code=$?
expect 2 "nope.yaml: cannot open the file: No such file or directory" "$work/err" "missing file"
if ! grep -q "nope.yaml:1:1" "$work/err"; then ok; else bad "missing file given a place 1:1"; fi

# 12. Every command's --help lists its exit codes.
for sub in slice verify validate decentral generate crosscheck render report simulate verify-trajectory check; do
  "$cli" $sub --help > "$work/out" 2>&1; code=$?
  if [ $code -eq 0 ] && grep -q "^Exit codes:" "$work/out" && grep -q "^  64 usage error" "$work/out"; then ok; else bad "$sub --help lists no exit codes"; fi
done
"$cli" verify --help > "$work/out" 2>&1; code=$?
expect 0 "  3  undecided" "$work/out" "verify --help: undecided's code"

# 13. Nothing in the repository sends a user to a file outside it.
outside="DESIGN""\.md|\.\./shared"
if ! grep -rEn "$outside" "$root/lib" "$root/tools" "$root/tests" "$root/docs" "$root/data" "$root/README.md" \
     "$root/CMakeLists.txt" > "$work/out" 2>/dev/null; then ok; else bad "references outside the repository: $(head -3 "$work/out")"; fi
if ! "$cli" --help 2>&1 | grep -Eq "$outside"; then ok; else bad "--help cites a file outside the repository"; fi

# 14. The scene's name in verify's text and JSON, and in the report's title.
"$cli" verify "$two" > "$work/out" 2>&1; code=$?
expect 1 "^name             square between two robots" "$work/out" "verify text shows the name"
"$cli" verify "$two" --json > "$work/out" 2>&1; code=$?
expect 1 '"name": "square between two robots"' "$work/out" "verify JSON has the name"
"$cli" report "$two" -o "$work/r.html" > /dev/null 2>&1; code=$?
expect 1 "square between two robots" "$work/r.html" "report title has the name"

# 7. decentral names the preconditions a scene does not meet; crosscheck counts such scenes apart.
sector="$data/examples/three-robots-in-a-sector.yaml"
"$cli" decentral "$sector" > "$work/out" 2>&1; code=$?
expect 0 "preconditions    NOT MET" "$work/out" "decentral on robots in a sector: says closed, with the failed precondition"
expect 0 "surrounding: the robots do not surround the reference point" "$work/out" "decentral names the precondition"
"$cli" decentral "$sector" --json > "$work/out" 2>&1; code=$?
expect 0 '"preconditions_met": false' "$work/out" "decentral JSON preconditions_met"
printf 'object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}\nrobots:\n  - {center: [3, 0], radius: 0.5}\n' > "$work/one.yaml"
"$cli" decentral "$work/one.yaml" > "$work/out" 2>&1; code=$?
expect 1 "three-robots: only 1 robot(s)" "$work/out" "decentral with one robot gives a reason"
"$cli" decentral "$data/paper/fig10-twenty-robots.yaml" > "$work/out" 2>&1; code=$?
expect 0 "preconditions    met" "$work/out" "decentral on the paper's Fig. 10"
"$cli" crosscheck "$sector" "$data/paper/fig10-twenty-robots.yaml" --jobs 1 --save-disagreements "$work/dis" > "$work/out" 2>&1; code=$?
expect 0 "scenes meeting the decentralized test's preconditions: 1" "$work/out" "crosscheck counts the met scenes"
expect 0 "scenes outside its preconditions.*: 1" "$work/out" "crosscheck counts the others apart"
expect 0 "false-closure: .*(outside the test's preconditions)" "$work/out" "crosscheck marks the disagreement outside"

# 15. decentral's columns line up past robots[9].
"$cli" decentral "$data/paper/fig10-twenty-robots.yaml" > "$work/out" 2>&1
columns=$(grep "^  robots\[" "$work/out" | awk '{ print index($0, "pair with") }' | sort -u | wc -l)
if [ "$columns" -eq 1 ] && [ "$(grep -c "^  robots\[" "$work/out")" -eq 20 ]; then ok; else bad "decentral columns misaligned: $(grep "^  robots\[" "$work/out" | sed -n '9,11p')"; fi

# 20. The quick start installs what the main job needs; the test command adds the rest.
bash "$root/tools/setup.sh" --list main > "$work/main.txt"; bash "$root/tools/setup.sh" --list test > "$work/test.txt"
for p in clang chromium chromium-driver libompl-dev catch2 librapidcheck-dev; do
  if ! grep -qx "$p" "$work/main.txt" && grep -qx "$p" "$work/test.txt"; then ok; else bad "$p: main job installs it, or the tests do not"; fi
done
if grep -q "tools/setup.sh main" "$root/tools/quickstart.sh"; then ok; else bad "quickstart.sh does not set up for the main job only"; fi

tally "new user"
