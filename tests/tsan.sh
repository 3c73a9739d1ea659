#!/usr/bin/env bash
# The threaded parts under ThreadSanitizer (./setup.sh tsan builds BUILD first): the app state's
# tests (the results worker, superseded and cancelled runs, undo while recomputing) and the app's
# frames headless while a D-H cell or a gain changes every frame, so that every frame's edit races
# the worker's run. Any report fails the run (halt_on_error); tests/tsan.supp says what is
# suppressed and why.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-tsan}
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/tests/tsan.supp"
"$build/tests/kinelab_app_tests" --gtest_brief=1
for edit in dh gain; do
  "$build/kinelab" render seed-inverse --ui --bench 40 --edit "$edit" --size 640x360
done
"$build/kinelab" render seed-inverse -o "$build/tsan-still.png"
echo "ThreadSanitizer: no reports"
