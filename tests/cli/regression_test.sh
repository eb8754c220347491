#!/usr/bin/env bash
# The regression corpus (docs/testing.md): every scene under data/ that names an
# `expected_verdict` (the paper's scenarios, the examples, the cross-check counterexamples and
# data/regression/) must get that verdict from `verify`, with the documented exit code, and every
# escape's witness file must pass `cagecheck validate` on its own.
# Usage: regression_test.sh CAGECHECK_BINARY DATA_DIR
set -uo pipefail
cli=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
codes="caged:0 escapes:1 invalid:2 undecided:3 immobilized:4"
while IFS= read -r scene; do
  expected=$(grep -E '^ *"?expected_verdict"?:' "$scene" | head -n 1 | sed -E 's/.*: *"?([a-z]+)"?,?/\1/')
  [ -n "$expected" ] || continue
  want=$(for c in $codes; do [ "${c%%:*}" = "$expected" ] && echo "${c##*:}"; done)
  # No time limit to speak of: the verdict must not depend on how fast the machine is. The
  # benchmark's scenes are checked for their verdicts alone: tools/bench/shapes_bench measures
  # their bounds, which cost 10-50 times the proof on those outlines.
  tighten=()
  [[ $scene == "$data"/benchmark/* ]] && tighten=(--bounds-tolerance 1)
  "$cli" verify "$scene" --time-limit 3600 "${tighten[@]}" --json -o "$work/verify.json" --witness "$work/witness.json" 2> "$work/err.txt"
  code=$?
  if [ "$code" = "$want" ] && grep -q "\"verdict\": \"$expected\"" "$work/verify.json"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: verify $scene: exit $code, expected $want ($expected) $(cat "$work/err.txt")"
  fi
  if [ "$expected" = escapes ]; then
    if "$cli" validate "$scene" "$work/witness.json" > /dev/null; then
      passed=$((passed + 1))
    else
      failed=$((failed + 1))
      echo "FAIL: validate $scene: witness rejected"
    fi
  fi
  rm -f "$work/verify.json" "$work/witness.json"
done < <(find "$data" -path "$data/invalid" -prune -o \( -name '*.yaml' -o -name '*.json' \) -print | sort)
echo "regression corpus: $passed passed, $failed failed"
[ $failed -eq 0 ] && [ $passed -gt 0 ]
