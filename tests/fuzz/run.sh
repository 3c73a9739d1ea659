#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS (default 60) on a corpus seeded from assets/ and tests/data/,
# after ./setup.sh fuzz has built them in build-fuzz/. Findings (inputs that crash, leak, time out,
# use over 2 GB or break a target's checks) go to build-fuzz/findings/; the exit status is 1 if any.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=build-fuzz
corpus=$build/corpus
findings=$build/findings
mkdir -p "$findings"

seed() {  # seed TARGET FILES...: copies the files into the target's corpus (kept between runs)
  local target=$1
  shift
  mkdir -p "$corpus/$target"
  cp -f "$@" "$corpus/$target/" 2>/dev/null || true
}
seed robot_file assets/robots/*.yaml tests/data/*.yaml tests/data/bad/robot-*.yaml
seed scene_file assets/scenes/*.yaml tests/data/bad/scene-*.yaml
seed urdf_file tests/data/*.urdf
# The mesh reader: the seed meshes and the corpus's broken ones, each behind the byte that picks its extension (odd: STL).
mkdir -p "$corpus/plain_mesh"
for mesh in assets/meshes/seed-scara/* tests/data/bad/mesh-*.stl; do
  case "$mesh" in *.stl) pick='\001' ;; *) pick='\000' ;; esac
  { printf "$pick"; cat "$mesh"; } > "$corpus/plain_mesh/$(basename "$mesh")"
done
mkdir -p "$corpus/ets_text"
for entry in 'Rz(q1)' 'tx(0.5)' 'Rx(180)' 'Rz(a + 15)' 'ty(c - 20)' 'Tz(d3 + 1e+2)' 'ry(theta_2 - 90)'; do
  printf '%s' "$entry" > "$corpus/ets_text/$(printf '%s' "$entry" | md5sum | cut -c1-12)"
done
# The command line: every `build/kinelab ...` example in the README, one argument per line.
mkdir -p "$corpus/command_line"
grep -o 'build/kinelab [^#]*' README.md | sed 's/^build\/kinelab //; s/ *$//' | while read -r example; do
  printf '%s\n' $example > "$corpus/command_line/$(printf '%s' "$example" | md5sum | cut -c1-12)"
done

status=0
for target in robot_file scene_file urdf_file ets_text command_line plain_mesh; do
  # Long inputs too: the ETS regex this replaced overflowed the stack only past ~30 kB.
  max_len=200000
  [ "$target" = command_line ] && max_len=4096
  echo "== fuzz_$target for ${seconds} s"
  if ! "$build/fuzz/fuzz_$target" "$corpus/$target" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 \
      -rss_limit_mb=2048 -print_funcs=0 -print_final_stats=1 -artifact_prefix="$findings/$target-" 2>"$build/fuzz_$target.log"; then
    status=1
    echo "   finding: see $build/fuzz_$target.log and $findings/"
  fi
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$build/fuzz_$target.log" | sed 's/^/   /'
done
exit $status
