#!/usr/bin/env bash
# Every C++ file git tracks, checked against .clang-format with Debian 12's clang-format 14 (CI runs
# this through ctest as FormatCheck). `tests/check_format.sh --fix` formats them in place.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  echo "skipped: not a git checkout (the files to check are the ones git tracks)"
  exit 0
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [ "${1:-}" = --fix ]; then exec clang-format -i "${files[@]}"; fi
clang-format --dry-run -Werror "${files[@]}"
echo "clang-format: ${#files[@]} files as .clang-format has them"
