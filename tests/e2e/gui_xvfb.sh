#!/usr/bin/env bash
# The window as a person uses it, on a real X server (Xvfb, started here as xvfb-run starts it)
# with a scripted user (xdotool keys): tunnellab-gui started from a scratch folder opens the mock,
# takes a point, runs the whole calibration wizard (27 cases) to a stored calibration, runs a
# measurement session script from the menu, shows the database, and quits; then the notebook is
# checked with `tunnellab db`. A screenshot is kept of every step; with TL_GUI_SHOTS=DIR the
# pictures in docs/ (gui_*.png) are written to DIR too (TL_GUI_SHOTS=docs/img regenerates them).
# Usage: gui_xvfb.sh TUNNELLAB_GUI TUNNELLAB SOURCE_DIR
set -euo pipefail
GUI=$1
TL=$2
SRC=$3

if [ -z "${TL_INSIDE_XVFB:-}" ]; then
  for tool in xvfb-run xdotool import; do
    command -v "$tool" >/dev/null || { echo "FAIL: $tool is missing (./run setup installs it)" >&2; exit 1; }
  done
  # Our own server on a free display number, with its own authority file: nothing of the
  # machine's display is needed or touched.
  TL_INSIDE_XVFB=1 exec xvfb-run -a -s "-screen 0 1440x960x24 -nolisten tcp" bash "$0" "$@"
fi

source "$SRC/tests/support/lib.sh"   # now in a scratch folder, not the repository
shots=${TL_GUI_KEEP:-$work/shots}
mkdir -p "$shots" home config runtime
chmod 700 runtime
export HOME=$work/home XDG_CONFIG_HOME=$work/config XDG_RUNTIME_DIR=$work/runtime
unset QT_QPA_PLATFORM WAYLAND_DISPLAY
# Everything the window shows a person is written to the log too; the scripted user reads it.
export QT_LOGGING_RULES="tunnellab.window.info=true"

write_sessions 'deflection_fit = "none"' 'speed = 20' 'gap_over_d = [0.2, 0.5]' 'pitch_deg = [0, 10]'

# Installed as a package installs it: the program in <prefix>/bin, the examples in
# <prefix>/share/tunnellab/examples, and no source tree to be found from the working directory.
mkdir -p usr/bin usr/share/tunnellab
cp "$GUI" usr/bin/tunnellab-gui
cp -r "$SRC/examples" usr/share/tunnellab/examples
step() { echo "[$SECONDS s] $*"; }

log=$work/gui.log
step "start"
usr/bin/tunnellab-gui --db lab.db > "$log" 2>&1 &
gui_pid=$!
trap 'kill "$gui_pid" 2>/dev/null || true; rm -rf "$work"' EXIT

# Waits (polling the log, 60 s at most) until the window has said TEXT.
said() {
  local text=$1 limit=$((${2:-60} * 10)) i
  for ((i = 0; i < limit; ++i)); do
    grep -qF -- "$text" "$log" && return 0
    kill -0 "$gui_pid" 2>/dev/null || { cat "$log"; fail "tunnellab-gui ended while waiting for: $text"; }
    sleep 0.1
  done
  cat "$log"
  fail "the window never said: $text"
}
# The id of the visible window named exactly NAME, waiting for it to appear.
window() { timeout 30 xdotool search --sync --onlyvisible --name "^$1\$" | head -1; }
keys() {  # keys WINDOW KEY...: keyboard only, as a person without a mouse
  local w=$1
  shift
  xdotool windowfocus --sync "$w"
  xdotool key --clearmodifiers --delay 60 "$@"
}
shot() { import -window "$1" "$shots/$2.png"; }
screen() { import -window root "$shots/$1.png"; }

main=$(window TunnelLab)
[ -n "$main" ] || fail "no TunnelLab window"
said "note: lab.db does not exist yet: the first session or calibration will create it there."
screen 01-started

step "mock and point"
# 1. Open the mock (Alt+O) and take a point (Alt+P): 500 scans at 100 Hz, in real time.
keys "$main" alt+o
said "device: Mock tunnel (simulated data) is open"
keys "$main" alt+p
said "point: Acquiring…"
said "point: Point taken: 500 scans at 100 Hz"
screen 02-point-taken

step "wizard"
# 2. Tunnel → Calibrate the balance… (Alt+T, L): the installed Table 5.2 script is offered by
# name; Enter starts it; every prompt is answered with Alt+A (Acquire).
keys "$main" alt+t l
wizard=$(window "Calibrate the balance")
[ -n "$wizard" ] || fail "the calibration wizard did not open"
screen 03-wizard-setup
keys "$wizard" Return
said "wizard: zero reading"
prompts() { grep -F "tunnellab.window: wizard: " "$log" | grep -cvF -e "Starting…" -e "acquiring…" \
            -e "All cases taken" -e "Stored as calibration" || true; }
acquired() { grep -cF "— acquiring…" "$log" || true; }
xdotool windowfocus --sync "$wizard"   # the wizard keeps the focus from here to its end
answered=0
while ! grep -qF "wizard: Stored as calibration" "$log"; do
  for ((i = 0; i < 600 && $(prompts) <= answered; ++i)); do
    grep -qF "wizard: Stored as calibration" "$log" && break 2
    kill -0 "$gui_pid" 2>/dev/null || { cat "$log"; fail "the window ended in the wizard"; }
    grep -qF "error: " "$log" && { cat "$log"; fail "the wizard reported an error"; }
    sleep 0.05
  done
  [ "$(prompts)" -gt "$answered" ] || { cat "$log"; fail "no prompt after $answered answers"; }
  # Far enough into the schedule that the log shows cases, not where the schedule was read from.
  [ "$answered" -eq 14 ] && shot "$wizard" 04-wizard-case
  xdotool key --clearmodifiers alt+a
  answered=$((answered + 1))
  for ((i = 0; i < 200 && $(acquired) < answered; ++i)); do sleep 0.05; done
  [ "$(acquired)" -ge "$answered" ] || { cat "$log"; fail "Alt+A did not acquire prompt $answered"; }
  [ "$answered" -le 40 ] || fail "more than 40 prompts for 27 cases"
done
# The zero reading, the 27 cases, and taking the weights off.
[ "$answered" -eq 29 ] || fail "$answered prompts answered, expected 29"
shot "$wizard" 05-wizard-report
# Waits (5 s at most) until no visible window is named NAME; false if one still is.
gone() {
  local i
  for ((i = 0; i < 50; ++i)); do
    xdotool search --onlyvisible --name "^$1\$" >/dev/null || return 0
    sleep 0.1
  done
  return 1
}
keys "$wizard" Return   # Finish is the report page's default button
gone "Calibrate the balance" || fail "Enter on the report page did not finish the wizard"

step "session script"
# 3. Tunnel → Run a session script… (Alt+T, R, or Ctrl+R): the dialog takes a typed path.
keys "$main" ctrl+r
dialog=$(window "Session script")
[ -n "$dialog" ] || fail "no session-script dialog"
screen 06-script-dialog
xdotool windowfocus --sync "$dialog"
xdotool type --delay 20 "$work/run.toml"
# The file-name field's completer may take the first Enter for its own list.
for attempt in 1 2 3; do
  xdotool key Return
  gone "Session script" && break
done
gone "Session script" || fail "the session-script dialog did not take the typed path"
said "device: mock is in use by the session script"
said "complete: 4 of 4 points stored" 120
said "device: The session took 12 readings on mock (zero readings included)"  # 4 points, each position opened and closed by a zero reading
sleep 0.5   # the run view redraws from the stored run on the event loop's next turn
shot "$main" 07-run-shown

step "database tab and quit"
# 4. The Database tab (Ctrl+Tab from the tab bar), then quit with Ctrl+Q.
keys "$main" ctrl+Tab
# The measurement run's row (the second under the header: the wizard's calibration session is
# run 1), clicked as a person would; its plots and the first point's budget follow.
xdotool mousemove --window "$main" 300 245 click 1
sleep 0.5   # the browser reads the run on the event loop's next turn
# Its first point (the first row of the point table), whose uncertainty budget shows below it.
xdotool mousemove --window "$main" 100 362 click 1
sleep 0.3
shot "$main" 08-database
keys "$main" ctrl+q
for ((i = 0; i < 100; ++i)); do kill -0 "$gui_pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$gui_pid" 2>/dev/null && fail "Ctrl+Q did not quit"
wait "$gui_pid" || fail "tunnellab-gui exited $?"
if grep -E "QXcb|Cannot|QObject::|QWidget::" "$log" | grep -vF "tunnellab.window"; then fail "Qt warnings above"; fi

step "notebook checks"
# The notebook, as the command line sees it: whole, with the calibration and the run's 4 points.
"$TL" db check --db lab.db > check.txt || { cat check.txt; fail "db check"; }
"$TL" db runs --db lab.db > runs.txt || { cat runs.txt; fail "db runs"; }
run=$(sqlite3 lab.db "SELECT max(id) FROM runs")
"$TL" db points --db lab.db --run "$run" > points.txt || { cat points.txt; fail "db points"; }
[ "$(sqlite3 lab.db 'SELECT count(*) FROM calibrations')" -eq 1 ] || fail "no stored calibration"
n=$(sqlite3 lab.db "SELECT count(*) FROM points p JOIN reductions r ON r.point_id = p.id
                    WHERE p.run_id = $run AND p.kind = 'measurement' AND r.is_current = 1")
[ "$n" -eq 4 ] || fail "run $run has $n reduced points, expected 4"
# The wizard remembered the script it ran (QSettings), from the examples beside the program.
grep -q "calibration=$work/usr/share/tunnellab/examples/sessions/calibration.toml" config/TunnelLab/tunnellab-gui.conf \
  || { cat config/TunnelLab/tunnellab-gui.conf; fail "the last calibration script was not remembered"; }

for f in "$shots"/*.png; do
  [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$f is not a PNG"
done
if [ -n "${TL_GUI_SHOTS:-}" ]; then
  mkdir -p "$TL_GUI_SHOTS"
  cp "$shots/07-run-shown.png" "$TL_GUI_SHOTS/gui_main_window.png"
  cp "$shots/08-database.png" "$TL_GUI_SHOTS/gui_database_browser.png"
  cp "$shots/04-wizard-case.png" "$TL_GUI_SHOTS/gui_calibration_case.png"
  cp "$shots/05-wizard-report.png" "$TL_GUI_SHOTS/gui_calibration_report.png"
  echo "wrote the screenshots to $TL_GUI_SHOTS"
fi
step "done"
echo ok
