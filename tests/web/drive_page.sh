#!/usr/bin/env bash
# The page in a real (not headless) Chromium on a virtual X server (run under xvfb-run), used as a
# user would: it stops drawing once nothing moves; xdotool drags the q1 jog slider (after which
# it stops again), then opens a robot file through "open a file..."
# and the browser's file chooser, then saves the robot and takes a screenshot (P), which must
# arrive as downloads, checks a student's table picked with the chooser, and last shows the
# Derivation pane, reloads, and finds it shown again. The page runs with ?report, so its console (Chromium's log) says where it
# drew each item and what it shows after every change; each step is checked there. ImGui 1.86
# can miss a press and release in one frame, so every press is held over several frames.
# Usage: drive_page.sh SITE_FOLDER WORK_FOLDER (the sources' web/serve.py serves SITE_FOLDER)
# (--test-type: no "unsupported flag" bar over the page for --no-sandbox, which root needs.)
set -euo pipefail
site=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work/home"
export HOME="$work/home"  # Chromium's profile, settings and downloads stay in the work folder
fail() { echo "FAIL: $*" >&2; exit 1; }
log="$work/chromium.log"

python3 "$here/../../web/serve.py" "$site" --port 0 --port-file "$work/port" 2> "$work/server.log" &
server=$!
trap 'kill $server ${browser:-} 2>/dev/null || true' EXIT
for _ in $(seq 100); do [ -s "$work/port" ] && break; sleep 0.1; done
[ -s "$work/port" ] || fail "web/serve.py did not start: $(cat "$work/server.log")"

chromium --no-sandbox --test-type --no-first-run --user-data-dir="$work/profile" --use-angle=swiftshader --enable-unsafe-swiftshader \
  --window-position=0,0 --window-size=1600,900 --app="http://127.0.0.1:$(cat "$work/port")/?report" \
  --enable-logging=stderr --v=0 > /dev/null 2> "$log" &
browser=$!

# The console's messages, in order (Chromium logs each as ...:CONSOLE:N] "TEXT", source: ...).
console() { sed -nE 's/.*:CONSOLE:[0-9]+\] "(.*)", source: .*/\1/p' "$log"; }
# Waits up to $2 s for a console message matching $1.
wait_for() {
  for _ in $(seq $(( $2 * 10 ))); do console | grep -q -- "$1" && return; sleep 0.1; done
  fail "the page never said '$1' (see $log)"
}
# The latest state dump's field $1, and the latest place of item $1 ("x0 y0 x1 y1").
field() { console | grep '^state: ' | tail -1 | sed -E "s/.*\"$1\":(\"[^\"]*\"|[^,}]*).*/\1/"; }
place() { console | awk -F'\t' -v n="place: $1" '$1 == n { p = $2 } END { if (p == "") exit 1; print p }'; }
# SwiftShader under Xvfb draws a frame in 40 to 200 ms (more on a loaded machine): every press
# and step is held for several frames; KINELAB_PAGE_PACE scales the waits further.
pace=${KINELAB_PAGE_PACE:-1}
nap() { sleep "$(awk -v s="$1" -v p="$pace" 'BEGIN { print s * p }')"; }
press() { xdotool mousemove --window "$window" "$1" "$2"; nap 0.4; xdotool mousedown 1; nap 0.4; xdotool mouseup 1; nap 1; }

wait_for "first frame drawn" 60
window=$(xdotool search --sync --onlyvisible --class chromium | head -1)
nap 3  # the panels settle their layout over the first frames
[ "$(field subject)" = '"seed-inverse-ik-start"' ] || fail "the page did not open the default scene: $(field subject)"
# Its results in and nothing moving, the page stops drawing (?report says after how many frames).
idle_lines() { console | grep -c '^idle after [0-9]* frames drawn$' || true; }
[ "$(idle_lines)" -ge 1 ] || fail "the page never stopped drawing (see $log)"

# 1. Drag the q1 jog slider from its middle (0 deg) to its left end: the arm jogs to q1 < 0.
read -r x0 y0 x1 y1 <<< "$(place "jog q1")" || fail "no 'jog q1' place"
x=$(( (x0 + x1) / 2 )); y=$(( (y0 + y1) / 2 ))
xdotool mousemove --window "$window" $x $y; nap 0.4; xdotool mousedown 1; nap 0.4
for step in 1 2 3 4 5; do xdotool mousemove --window "$window" $(( x - (x - x0 - 4) * step / 5 )) $y; nap 0.3; done
nap 0.4; xdotool mouseup 1; nap 2
[ "$(field jogging)" = "true" ] || fail "the slider drag did not jog the arm: $(console | grep '^state: ' | tail -1)"
q1=$(console | grep '^state: ' | tail -1 | sed -E 's/.*"q":\[([^,]*),.*/\1/')
awk -v q="$q1" 'BEGIN { exit !(q < 0) }' || fail "q1 = $q1 after dragging its slider left, expected negative"
echo "jogged: q1 = $q1 rad"
[ "$(idle_lines)" -ge 2 ] || fail "the page drew the drag, but did not stop drawing after it (see $log)"

# 2. "open a file...": the browser's chooser, given a path as a user types it (Ctrl+L), opens the
# planar 2R robot file; the page loads it from its upload.
cp "$here/../../assets/robots/planar-2r.yaml" "$work/my-arm.yaml"
read -r x0 y0 x1 y1 <<< "$(place "open a file")" || fail "no 'open a file' place"
press $(( (x0 + x1) / 2 )) $(( (y0 + y1) / 2 ))
dialog=$(xdotool search --sync --onlyvisible --name "^Open Files$" | head -1)
sleep 1
xdotool windowfocus --sync "$dialog"; sleep 0.5  # no window manager gives it the keyboard
xdotool key ctrl+l; sleep 0.5
xdotool type --delay 30 "$work/my-arm.yaml"; sleep 1
# Its Open button, at the dialog's lower right corner (Return only takes the completion).
eval "$(xdotool getwindowgeometry --shell "$dialog")"
xdotool mousemove $(( X + WIDTH - 50 )) $(( Y + HEIGHT - 24 )) click 1
for _ in $(seq 100); do [ "$(field subject)" = '"/uploads/my-arm.yaml"' ] && break; sleep 0.1; done
[ "$(field subject)" = '"/uploads/my-arm.yaml"' ] || fail "the picked file was not opened: $(field subject) $(field status)"
echo "opened: $(field status)"

# 3. "save robot as": the robot file arrives as a download, and reads back as the same arm. (The
# first click after the chooser closes may only give the page back the keyboard: one more then.)
nap 2  # the new robot's panels settle
download="$HOME/Downloads/kinelab-robot.yaml"
for attempt in 1 2; do
  read -r x0 y0 x1 y1 <<< "$(place "save robot")" || fail "no 'save robot' place"
  press $(( (x0 + x1) / 2 )) $(( (y0 + y1) / 2 ))
  for _ in $(seq 50); do [ -s "$download" ] && break 2; sleep 0.1; done
done
[ -s "$download" ] || fail "no download of the saved robot in $HOME/Downloads ($(ls "$HOME/Downloads" 2>&1)); status $(field status)"
grep -q "a: 1" "$download" || fail "the downloaded robot is not the planar 2R: $(head -20 "$download")"
echo "downloaded: $download"

# 4. P (the screenshot key): the whole page's picture, PNG-encoded in the page, arrives as a
# download at the page's size.
shot="$HOME/Downloads/kinelab-screenshot-001.png"
for attempt in 1 2; do  # held over several frames, as every press
  xdotool keydown p; nap 0.4; xdotool keyup p
  for _ in $(seq 50); do [ -s "$shot" ] && break 2; sleep 0.1; done
done
[ -s "$shot" ] || fail "no screenshot download ($(ls "$HOME/Downloads")); status $(field status)"
# Its size (the PNG header's big-endian width and height) is the window's, which the canvas fills.
read -r width height <<< "$(od -An -tu1 -j16 -N8 "$shot" | awk '{ print $3 * 256 + $4, $7 * 256 + $8 }')"
eval "$(xdotool getwindowgeometry --shell "$window")"
[ "$width $height" = "$WIDTH $HEIGHT" ] || fail "the screenshot is ${width}x$height, the page ${WIDTH}x$HEIGHT"
echo "screenshot: $shot, ${width}x$height"

# 5. A student's table for the check, through the browser's chooser ("check a student's file..."
# under "a student's table, checked"): the planar 2R with a1 wrong is named wrong in row 1, a.
sed -e '0,/a: 1,/s//a: 0.8,/' "$here/../../assets/robots/planar-2r.yaml" > "$work/student.yaml"
grep -q "a: 0.8" "$work/student.yaml" || fail "the student's file was not made: $(cat "$work/student.yaml")"
read -r x0 y0 x1 y1 <<< "$(place "your table")" || fail "no 'your table' place"
press $(( (x0 + x1) / 2 )) $(( (y0 + y1) / 2 ))
nap 1
read -r x0 y0 x1 y1 <<< "$(place "student pick")" || fail "no 'student pick' place"
press $(( (x0 + x1) / 2 )) $(( (y0 + y1) / 2 ))
dialog=$(xdotool search --sync --onlyvisible --name "^Open File$" | head -1)
sleep 1
xdotool windowfocus --sync "$dialog"; sleep 0.5
xdotool key ctrl+l; sleep 0.5
xdotool type --delay 30 "$work/student.yaml"; sleep 1
eval "$(xdotool getwindowgeometry --shell "$dialog")"
xdotool mousemove $(( X + WIDTH - 50 )) $(( Y + HEIGHT - 24 )) click 1
for _ in $(seq 100); do field student_verdict | grep -q '^"wrong: row 1, a' && break; sleep 0.1; done
field student_verdict | grep -q '^"wrong: row 1, a' || fail "the picked student's file was not checked: $(field student_verdict)"
echo "checked: $(field student_verdict)"

# 6. The settings are kept across a reload (in the browser's IndexedDB): the Derivation pane,
# shown from its checkbox in the Robot panel, is shown again after Ctrl+R.
derivation_shown() { console | grep '^state: ' | tail -1 | grep -q '"derivation":{"shown":true'; }
derivation_shown && fail "the Derivation pane was shown before its checkbox was pressed"
read -r x0 y0 x1 y1 <<< "$(place "derivation shown")" || fail "no 'derivation shown' place"
press $(( (x0 + x1) / 2 )) $(( (y0 + y1) / 2 ))
derivation_shown || fail "the checkbox did not show the Derivation pane: $(console | grep '^state: ' | tail -1)"
nap 1  # kept a quarter second after the change
xdotool keydown ctrl+r; sleep 0.2; xdotool keyup ctrl+r
for _ in $(seq 300); do [ "$(console | grep -c 'first frame drawn')" -ge 2 ] && break; sleep 0.1; done
[ "$(console | grep -c 'first frame drawn')" -ge 2 ] || fail "Ctrl+R did not reload the page (see $log)"
nap 3
derivation_shown || fail "after a reload the Derivation pane is hidden again: the settings were not kept"
echo "kept across a reload: the Derivation pane shown"
