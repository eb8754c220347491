#!/usr/bin/env bash
# The repository's C++ formatted by its own .clang-format (Debian's clang-format 14).
#   bash tools/format.sh          # format every tracked .cpp and .hpp in place
#   bash tools/format.sh --check  # change nothing; list the files that are not formatted, fail if any
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
if ! command -v clang-format >/dev/null; then
  echo "tools/format.sh: clang-format is needed (Debian package clang-format)" >&2
  exit 2
fi
# Tracked files and new ones not yet added (a check before `git add` must see them too).
mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' 2>/dev/null ||
  find lib tools tests -name '*.cpp' -o -name '*.hpp')
if [ "${1:-}" = --check ]; then
  bad=()
  for f in "${files[@]}"; do
    if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
  done
  if ((${#bad[@]})); then
    printf 'not formatted (bash tools/format.sh fixes it): %s\n' "${bad[@]}" >&2
    exit 1
  fi
  echo "tools/format.sh: ${#files[@]} files formatted as .clang-format says"
else
  clang-format -i "${files[@]}"
fi
