#!/usr/bin/env bash
# A lesson as one HTML file (kinelab lesson seed-report --html), opened from disk in a real (not
# headless) Chromium on a virtual X server (run under xvfb-run), with no server: file:// forbids
# every fetch, so the page must come out of the file itself. A presenter's clicker sends PageDown:
# xdotool presses it through all the lesson's steps, each checked in the page's state dump
# (?report), the address bar following; the picture must change from step 1 to step 2. Prints the
# file's size and the time to the first step.
# Usage: drive_lesson_file.sh KINELAB SITE_FOLDER WORK_FOLDER
set -euo pipefail
kinelab=$1
site=$2
work=$3
rm -rf "$work" && mkdir -p "$work/home"
export HOME="$work/home"
fail() { echo "FAIL: $*" >&2; exit 1; }
log="$work/chromium.log"

KINELAB_SITE="$site" "$kinelab" lesson seed-report --html "$work/seed-report.html"
steps=$("$kinelab" lesson seed-report | sed -nE '1s/.*: ([0-9]+) steps$/\1/p')
[ -n "$steps" ] || fail "kinelab lesson seed-report did not say its steps"

started=$(date +%s%N)
chromium --no-sandbox --test-type --no-first-run --user-data-dir="$work/profile" --use-angle=swiftshader --enable-unsafe-swiftshader \
  --window-position=0,0 --window-size=1280,720 --app="file://$work/seed-report.html?report" \
  --enable-logging=stderr --v=0 > /dev/null 2> "$log" &
browser=$!
trap 'kill $browser 2>/dev/null || true' EXIT

console() { sed -nE 's/.*:CONSOLE:[0-9]+\] "(.*)", source: .*/\1/p' "$log"; }
# (grep -q reads its own copy: quitting early must not break a pipe under pipefail.)
wait_for() {
  for _ in $(seq $(( $2 * 10 ))); do grep -q -- "$1" <(console) && return; sleep 0.1; done
  fail "the page never said '$1' (see $log)"
}
# The step the latest state dump shows, and the latest address the page reported.
shown_step() { console | grep '^state: ' | tail -1 | sed -nE 's/.*"lesson":\{[^}]*"step":([0-9]+),.*/\1/p'; }
pace=${KINELAB_PAGE_PACE:-1}
nap() { sleep "$(awk -v s="$1" -v p="$pace" 'BEGIN { print s * p }')"; }
shot() { import -window root "$1"; }

wait_for "first frame drawn" 60
first_step_ms=$(( ($(date +%s%N) - started) / 1000000 ))
nap 3
[ "$(shown_step)" = 1 ] || fail "the file did not open the lesson at step 1: $(console | grep '^state: ' | tail -1)"
window=$(xdotool search --sync --onlyvisible --class chromium | head -1)
xdotool mousemove --window "$window" 640 200  # the pointer over the 3-D view, away from the panels
shot "$work/step-1.png"

for k in $(seq 2 "$steps"); do
  # Held over several frames, as every press; pressed again only when the page still shows the
  # step before after a while (a step may take seconds to compute under SwiftShader).
  for attempt in 1 2; do
    [ "$(shown_step)" = $(( k - 1 )) ] || break
    xdotool keydown Next; nap 0.4; xdotool keyup Next
    for _ in $(seq 150); do [ "$(shown_step)" = "$k" ] && break 2; sleep 0.1; done
  done
  [ "$(shown_step)" = "$k" ] || fail "PageDown did not go to step $k: the page shows step $(shown_step)"
  wait_for "^url: .*step=$k\$" 5  # the address follows the step
  if [ "$k" = 2 ]; then
    nap 2
    shot "$work/step-2.png"
  fi
done
changed=$(compare -metric AE -fuzz 5% "$work/step-1.png" "$work/step-2.png" null: 2>&1 || true)
awk -v n="$changed" 'BEGIN { exit !(n > 20000) }' || fail "PageDown changed only $changed pixels from step 1 to 2"
grep -q '"severity":"error"' <(console | grep '^state: ' | tail -1) && fail "the last step ended in an error"
echo "$(stat -c %s "$work/seed-report.html") bytes; first step drawn ${first_step_ms} ms after Chromium started;" \
  "PageDown went through all $steps steps; step 1 to 2 changed $changed pixels"
