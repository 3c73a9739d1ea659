#!/usr/bin/env bash
# The window on a 1280x720 virtual screen (run under xvfb-run): a settings file from a 1920x1080
# screen must not open it larger than the screen; idle, it draws nothing; F2 and F4 hide the left panel and the plots and
# the 3-D view takes their room; F1 lists the keys, whose "reset layout" brings the panes back; a
# click on a Cartesian target field types into it; a double-click on a zoomed plot fits it. The
# places the app drew its items (gui --places) and its state dump on exit (Ctrl+Q) show each.
set -euo pipefail
# shellcheck source=window_test_start.sh
. "$(dirname "$0")/window_test_start.sh"
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{ print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4, $5 * 16777216 + $6 * 65536 + $7 * 256 + $8 }'; }

# 1. Remembered at 1920x1080 on a monitor that is not there: it opens within the 1280x720 screen.
printf 'window_width = 1920\nwindow_height = 1080\nwindow_x = 0\nwindow_y = 0\nmonitor = DP-9\n' > "$KINELAB_SETTINGS"
"$kinelab" gui --frames 5 --screenshot "$work/window.png" || fail "the app did not start"
read -r width height <<< "$(png_size "$work/window.png")"
[ "$width" -le 1280 ] && [ "$height" -le 720 ] || fail "a 1920x1080 window opened at ${width}x$height on a 1280x720 screen"
grep -q '^window_width = 1280$' "$KINELAB_SETTINGS" || fail "the fitted size was not remembered: $(cat "$KINELAB_SETTINGS")"

places="$work/places.txt"
place() { awk -F'\t' -v n="$1" '$1 == n { print $2; found = 1 } END { exit !found }' "$places"; }
centre() { place "$1" | awk '{ printf "%d %d\n", ($1 + $3) / 2, ($2 + $4) / 2 }'; }
drawn() { place "$1" > /dev/null; }
# eventually drawn|gone NAME: waits up to 10 s (a loaded machine draws slowly) for the item to be drawn or gone.
eventually() {
  for _ in $(seq 100); do
    if [ "$1" = drawn ] && drawn "$2"; then return 0; fi
    if [ "$1" = gone ] && ! drawn "$2"; then return 0; fi
    nap 0.1
  done
  return 1
}
press() { xdotool mousemove --window "$window" "$1" "$2"; nap 0.15; xdotool mousedown 1; nap 0.15; xdotool mouseup 1; nap 0.4; }
key() { xdotool keydown "$1"; nap 0.15; xdotool keyup "$1"; nap 0.6; }
"$kinelab" gui seed-inverse --state "$work/state.json" --places "$places" &
app=$!
trap 'kill $app 2>/dev/null || true' EXIT
window=$(xdotool search --sync --onlyvisible --name "Kinelab" | head -1)
nap 2

# 1b. Idle, it draws nothing: once its results are in (a second using under 5% of a core, within
# 20 s), three seconds use under 5% of a core, the rasteriser's threads included. A window that
# drew every frame would use a core or more.
cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$app/stat"; }  # user and system time, all threads, 1/100 s
tick_rate=$(getconf CLK_TCK)
settled=false
for _ in $(seq 20); do
  t0=$(cpu_ticks); sleep 1; t1=$(cpu_ticks)
  if [ $(( (t1 - t0) * 100 )) -lt $(( 5 * tick_rate )) ]; then settled=true; break; fi
done
$settled || fail "the idle window kept drawing: $(( t1 - t0 )) ticks of $tick_rate in its last second"
t0=$(cpu_ticks); sleep 3; t1=$(cpu_ticks)
[ $(( (t1 - t0) * 100 )) -lt $(( 3 * 5 * tick_rate )) ] || fail "idle for 3 s, the window used $(( t1 - t0 )) ticks of $tick_rate a second"

# 2. F2 and F4 hide the left panel and the plots; the view grows to the window's left edge.
read -r view_x0 _ _ _ <<< "$(place view)"
key F2
key F4
eventually gone "header Robot" || fail "F2 left the Robot panel shown"
eventually gone "plot error" || fail "F4 left the plots shown"
read -r x0 _ _ _ <<< "$(place view)"
[ "$x0" -eq 0 ] && [ "$view_x0" -gt 0 ] || fail "the view did not take the left panel's room: x0 $view_x0 -> $x0"
# F1 lists the keys; its "reset layout" shows every pane again.
key F1
eventually drawn "reset layout" || fail "F1 did not list the keys"
press $(centre "reset layout")
key F1
eventually drawn "header Robot" || fail "reset layout did not bring the Robot panel back"
eventually drawn "plot error" || fail "reset layout did not bring the plots back"

# 3. Two wheel steps zoom the error plot; a double-click fits it again (before the jog: a click
# on a plot moves the time and leaves jogging).
read -r x y <<< "$(centre "plot error")"
xdotool mousemove --window "$window" $x $y; nap 0.3
xdotool click 4; nap 0.3; xdotool click 4; nap 0.5
xdotool click --repeat 2 --delay 120 1; nap 0.8

# 4. A click on a Cartesian target field (the one under its centre) types into it: 0.3 m moves the arm
# (the Robot section folded first, so that the Jog section is on the 720-pixel screen).
press $(centre "header Robot")
press $(centre "jog target")
xdotool type --delay "$(awk -v p="$pace" 'BEGIN { print int(150 * p) }')" "0.3"
xdotool key Return
nap 1

xdotool keydown ctrl+q; nap 0.15; xdotool keyup ctrl+q
wait $app || fail "the app exited with an error"
trap - EXIT
cat "$work/state.json"
[ "$(field jogging state.json)" = "true" ] || fail "typing 0.3 into a target field did not jog the arm"
grep -q '"error":{"zoomed":false' "$work/state.json" || fail "the double-click did not fit the zoomed error plot"
grep -q '^left_panel_shown = true$' "$KINELAB_SETTINGS" || fail "the shown panes were not remembered"
echo "PASS"
