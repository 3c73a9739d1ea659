#!/usr/bin/env bash
# The real window on a virtual X server (run under xvfb-run), used as a user would: it opens on
# the default scene with a corrupt settings file, renders and takes a screenshot; then xdotool
# changes a D-H cell, presses play, drags a joint slider, switches to the top view and drags a
# waypoint there, adds a waypoint in the Path panel, zooms the error plot with the wheel and hides
# its series from the legend, and the app's state dump on exit
# (Ctrl+Q) must show each effect. Then, on a bare Puma 560, "new path at the tool" and a
# Shift+click in the top view make a path of three waypoints that CLIK runs. Last, the UR5-like
# URDF opens with its derived D-H table, which "use this table" makes the robot's, and a click on a
# joint of the Puma shows its transform in the Derivation pane. Then an exercise on the URDF checks a
# table typed into the student's copy, its answer kept hidden, and in presentation mode the keys
# step the D-H construction, and a lesson is stepped by its keys. ImGui 1.86 can miss a press and release in one frame, so every press
# is held for 0.15 s.
set -euo pipefail
# shellcheck source=window_test_start.sh
. "$(dirname "$0")/window_test_start.sh"

# 1. A corrupt settings file: the app starts anyway and says which line it ignored.
printf 'window_width = 1600\nwindow_height = 900\nui_scale = banana\ngarbage line\n' > "$KINELAB_SETTINGS"
"$kinelab" gui --frames 5 --screenshot "$work/window.png" --state "$work/smoke.json" || fail "the app did not start"
[ -s "$work/window.png" ] || fail "no screenshot"
size=$(od -An -tu1 -j16 -N8 "$work/window.png" | tr -s ' ')
[ "$size" = " 0 0 6 64 0 0 3 132" ] || fail "screenshot is not 1600x900: header bytes$size"
grep -q 'ui_scale' "$work/smoke.json" || fail "the corrupt setting was not reported: $(cat "$work/smoke.json")"
grep -q '^ui_scale = 1$' "$KINELAB_SETTINGS" || fail "settings not rewritten cleanly"

# 2. Driven with xdotool, at the places the app says it drew each item (gui --places): the
# test follows the layout wherever the fonts and the UI scale put things.
places="$work/places.txt"
# place NAME: "x0 y0 x1 y1" of the item as last drawn.
place() {
  awk -F'\t' -v n="$1" '$1 == n { print $2; found = 1 } END { exit !found }' "$places" || fail "the app drew no '$1' (see $places)"
}
centre() { place "$1" | awk '{ printf "%d %d\n", ($1 + $3) / 2, ($2 + $4) / 2 }'; }
press() { xdotool mousemove --window "$window" "$1" "$2"; nap 0.15; xdotool mousedown 1; nap 0.15; xdotool mouseup 1; nap 0.3; }
key() { xdotool keydown "$1"; nap 0.15; xdotool keyup "$1"; nap 0.3; }
# open_app SUBJECT STATE [OPTION...]: the app on SUBJECT with the options, dumping its state to
# $work/STATE on exit; sets app and window.
open_app() {
  "$kinelab" gui "$1" --state "$work/$2" --places "$places" "${@:3}" &
  app=$!
  trap 'kill $app 2>/dev/null || true' EXIT
  window=$(xdotool search --sync --onlyvisible --name "Kinelab" | head -1)
  nap 2
}
# quit_app STATE: Ctrl+Q, the app must exit cleanly; prints its state dump.
quit_app() {
  key ctrl+q
  wait $app || fail "the app exited with an error"
  trap - EXIT
  cat "$work/$1"
}
open_app seed-inverse state.json
# D-H table, row q1, column a: 0.5 -> 0.6 m.
press $(centre "dh q1 a")
key ctrl+a
xdotool type --delay "$(awk -v p="$pace" 'BEGIN { print int(150 * p) }')" "0.6"
key Return
nap 0.5
# Play, let it run a second.
press $(centre "play")
nap 1.5
# Drag the q1 jog slider from its middle (0 deg) to its left end.
read -r x0 y0 x1 y1 <<< "$(place "jog q1")"
y=$(( (y0 + y1) / 2 )); x=$(( (x0 + x1) / 2 ))
xdotool mousemove --window "$window" $x $y; nap 0.15; xdotool mousedown 1; nap 0.15
for step in 1 2 3 4 5; do xdotool mousemove --window "$window" $(( x - (x - x0 - 4) * step / 5 )) $y; nap 0.1; done
nap 0.15; xdotool mouseup 1; nap 0.5
# Top view (a click in the view gives it the keyboard, then key 2), then drag waypoint P1 up the
# screen (+y).
press $(centre "view")
key 2
nap 0.5
read -r x y <<< "$(centre "waypoint P1")"
xdotool mousemove --window "$window" $x $y; nap 0.15; xdotool mousedown 1; nap 0.15
for step in 1 2 3 4 5; do xdotool mousemove --window "$window" $x $(( y - 10 * step )); nap 0.1; done
nap 0.15; xdotool mouseup 1; nap 0.5
# Path panel (collapse CLIK above it first): "+" on P4 adds a waypoint past the end.
press $(centre "header CLIK")
nap 0.3
press $(centre "header Path")
nap 0.3
press $(centre "path + P4")
# The error plot: two wheel steps over it zoom its time axis; a click on its legend entry hides err_norm.
read -r x y <<< "$(centre "plot error")"
xdotool mousemove --window "$window" $x $y; nap 0.3
xdotool click 4; nap 0.3; xdotool click 4; nap 0.5
press $(centre "legend err_norm")
quit_app state.json
a1=$(sed -E 's/.*"dh":\[\[([^,]*),.*/\1/' "$work/state.json")
[ "$a1" = "0.6" ] || fail "D-H cell: a1 is $a1, not 0.6"
[ "$(field jogging state.json)" = "true" ] || fail "the slider drag did not jog the arm"
q1=$(sed -E 's/.*"q":\[([^,]*),.*/\1/' "$work/state.json")
awk -v q="$q1" 'BEGIN { exit !(q < 0) }' || fail "q1 = $q1 after dragging its slider left, expected negative"
awk -v t="$(field time state.json)" 'BEGIN { exit !(t > 20.5) }' || fail "play did not advance the time: $(field time state.json)"
[ "$(field camera state.json)" = '"top"' ] || fail "key 2 did not switch to the top view"
p1y=$(sed -E 's/.*"waypoints":\[\[[^]]*\],\[[^,]*,([^,]*),.*/\1/' "$work/state.json")
awk -v y="$p1y" 'BEGIN { exit !(y > 0.55) }' || fail "dragging P1 up the top view left its y at $p1y (was 0.5)"
waypoints=$(sed -E 's/.*"waypoints":\[(.*)\],"gain".*/\1/' "$work/state.json" | grep -o '\[' | wc -l)
[ "$waypoints" = 6 ] || fail "the Path panel's + on P4 left $waypoints waypoints, expected 6"
grep -q '"error":{"zoomed":true,"hidden":\["err_norm"\],"time":\[' "$work/state.json" ||
  fail "the wheel did not zoom the error plot, or its legend click did not hide err_norm: $(grep -o '"plots":{[^}]*}' "$work/state.json")"

# 3. A path for a bare robot: "new path at the tool" in the CLIK panel puts P0 at the tool and P1
# beside it; a Shift+click in the top view adds P2 on the plane through P1; CLIK runs the path.
open_app puma560 bare.json
press $(centre "new path (CLIK)")
nap 1
press $(centre "view")
key 2
nap 0.8
read -r x y <<< "$(centre "view origin")"
xdotool mousemove --window "$window" $(( x + 60 )) $(( y - 80 )); nap 0.15
xdotool keydown shift; nap 0.15; xdotool mousedown 1; nap 0.15; xdotool mouseup 1; nap 0.15; xdotool keyup shift
nap 1.5
quit_app bare.json
waypoints=$(sed -E 's/.*"waypoints":\[(.*)\],"gain".*/\1/' "$work/bare.json" | grep -o '\[' | wc -l)
[ "$waypoints" = 3 ] || fail "new path and a Shift+click left $waypoints waypoints, expected 3"
grep -q '"rms_error":' "$work/bare.json" || fail "no CLIK run on the new path"
p2y=$(sed -E 's/.*"waypoints":\[\[[^]]*\],\[[^]]*\],\[[^,]*,([^,]*),.*/\1/' "$work/bare.json")
awk -v y="$p2y" 'BEGIN { exit !(y > 0.05) }' || fail "the Shift+click above the origin put P2 at y = $p2y"

# 4. A URDF: the Robot panel shows its derived D-H table; "use this table" makes it the robot's.
urdf="$(dirname "$0")/../data/ur5-like.urdf"
open_app "$urdf" urdf.json
place "derived table" > /dev/null
press $(centre "use derived table")
nap 1
quit_app urdf.json
d1=$(sed -E 's/.*"dh":\[\[([^,]*),([^,]*),([^,]*),.*/\3/' "$work/urdf.json")
[ "$d1" = "0.089159" ] || fail "use this table: d1 is '$d1', not UR5's 0.089159"

# 5. The Derivation pane: its checkbox in the Robot panel shows it; a click on joint 3 of the arm
# in the 3-D view shows that joint's transform A3 there.
open_app puma560 derivation.json
press $(centre "derivation shown")
nap 1
press $(centre "joint 3")
nap 1
quit_app derivation.json
step=$(sed -E 's/.*"derivation":\{"shown":true,"step":"([^"]*)"\}.*/\1/' "$work/derivation.json")
[ "$step" = "A3: joint 3's transform" ] || fail "a click on joint 3 showed '$step', not A3: $(grep -o '"derivation":{[^}]*}' "$work/derivation.json")"

# 6. An exercise on the URDF: its table hidden, alpha1 = 90 typed into the student's copy and
# checked names row 1's d as wrong next (no number: the answer's); D, which shows the construction,
# does nothing while the answer is hidden.
open_app "$urdf" exercise.json --exercise
press $(centre "your shoulder_pan_joint alpha")
key ctrl+a
xdotool type --delay "$(awk -v p="$pace" 'BEGIN { print int(150 * p) }')" "90"
key Return
press $(centre "your check")
press $(centre "view")
key d
quit_app exercise.json > /dev/null
grep -q '"construction":null,"exercise":{"on":true,"answer_shown":false},"student_verdict":"wrong: row 1, d (' \
  "$work/exercise.json" || fail "the exercise's check or its hidden answer: $(cat "$work/exercise.json")"

# 7. Presentation mode, no panels: D shows the construction, PageDown twice steps it to row 3, M
# turns it to the modified convention.
open_app puma560 presenting.json --fullscreen
press $(centre "view")
for k in d Next Next m; do key $k; done
quit_app presenting.json > /dev/null
grep -q '"construction":{"step":3,"convention":"modified"}' "$work/presenting.json" ||
  fail "the construction's keys in presentation mode: $(grep -o '"construction":[^}]*}*' "$work/presenting.json")"

# 8. A lesson: it opens presented; PageDown twice is its third step (a clicker sends PageDown),
# the left arrow one back, and B blanks the screen.
open_app seed-report lesson.json
press $(centre "view")
for k in Next Next Left b; do key $k; done
quit_app lesson.json > /dev/null
grep -q '"lesson":{"title":"The seed report: a SCARA from its table to CLIK","step":2,"of":20,"blank":true,"task":{"kind":"dh_row","right":false,"verdict":""}},"presentation":true' \
  "$work/lesson.json" || fail "the lesson's keys: $(grep -o '"lesson":[^}]*}' "$work/lesson.json")"
# 9. A lesson made in the app: with Robot and Jog folded, "Make a lesson" opens; a step's title
# and caption typed, "add this view as a step", the file named and "save lesson": the file reads
# back as that one step.
open_app seed-inverse authored.json
for header in "header Robot" "header Jog" "header Make a lesson"; do press $(centre "$header"); done
press $(centre "lesson step title")
xdotool type --delay "$(awk -v p="$pace" 'BEGIN { print int(100 * p) }')" "The run"
press $(centre "lesson caption text")
xdotool type --delay "$(awk -v p="$pace" 'BEGIN { print int(100 * p) }')" 'CLIK with $J^{-1}$'
press $(centre "lesson add step")
press $(centre "lesson file")
key ctrl+a
xdotool type --delay "$(awk -v p="$pace" 'BEGIN { print int(100 * p) }')" "$work/authored.yaml"
press $(centre "lesson save")
quit_app authored.json > /dev/null
"$kinelab" lesson "$work/authored.yaml" > "$work/authored.txt" || fail "the saved lesson does not read: $(cat "$work/authored.txt")"
# (The Derivation pane, shown by section 5 and kept in the settings, puts its step in too.)
grep -q "^  1\. The run  \[scene seed-inverse; derivation 'A1: joint 1's transform'; plot error\]\$" "$work/authored.txt" ||
  fail "the saved lesson is not the step made: $(cat "$work/authored.txt")"
# 10. A step's task: the workspace step asks a number; 0.29 typed into its field and "check"
# says it is right.
open_app seed-report task.json
press $(centre "view")
for _ in 1 2 3 4 5 6 7 8; do key Next; done
press $(centre "task number")
key ctrl+a
xdotool type --delay "$(awk -v p="$pace" 'BEGIN { print int(150 * p) }')" "0.29"
key Return
press $(centre "task check")
quit_app task.json > /dev/null
grep -q '"step":9,"of":20,"blank":false,"task":{"kind":"number","right":true,"verdict":"right"}}' "$work/task.json" ||
  fail "the number task's check: $(grep -o '"lesson":{[^}]*}[^}]*}' "$work/task.json")"
echo "PASS"
