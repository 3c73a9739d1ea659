# Sourced by the window tests (drive_app.sh, fit_the_screen.sh) with the app and a work folder
# as $1 and $2: a fresh work folder with its own settings file, and the helpers both use.
kinelab=$1
work=$2
rm -rf "$work" && mkdir -p "$work"
export KINELAB_SETTINGS="$work/settings.ini"
fail() { echo "FAIL: $*" >&2; exit 1; }
# Every wait scales with KINELAB_GUI_PACE (a sanitizer build draws frames several times slower).
pace=${KINELAB_GUI_PACE:-1}
nap() { sleep "$(awk -v s="$1" -v p="$pace" 'BEGIN { print s * p }')"; }
# field NAME FILE: a value of the state dump $work/FILE.
field() { sed -E "s/.*\"$1\":([^,}]*).*/\1/" "$work/$2"; }
