# The app driven from outside on a private X server, for the scripts that click through it (tools/clickthrough.sh,
# tools/flight-screenshots.sh, tools/drone-results-screenshot.sh, tools/osbs-walkthrough.sh). Source after
# tools/lib/xsession.sh, with $work (xsession's folder), $probe_py (tools/clickthrough_probe.py), $app (the app's
# binary) and a fail() that names the script's step.
#
# probe_session_begin: the X server, a private home (no settings, recent files or autosave of another run change
# what the app shows) and the window manager; the app started after it answers the probe (ui/window/AutomationProbe.h).
probe_session_begin() {
  xsession_begin
  export HOME="$work/home" XDG_CONFIG_HOME="$work/config" XDG_DATA_HOME="$work/data" XDG_CACHE_HOME="$work/cache"
  mkdir -p "$HOME" "$XDG_CONFIG_HOME" "$XDG_DATA_HOME" "$XDG_CACHE_HOME"
  xsession_wm -use_cursor yes
  probe="$work/probe.json"
  export FP_AUTOMATION_PROBE="$probe"
}
P() { python3 "$probe_py" "$probe" "$@"; }
# Asks the app where things are: the file is rewritten for each request.
refresh() {
  rm -f "$probe"
  xdotool key --clearmodifiers ctrl+alt+shift+F12
  for _ in $(seq 400); do [ -s "$probe" ] && return 0; sleep 0.025; done
  fail "the app did not answer the probe"
}
# Polls the probe until the shell test "$@" holds (bounded: $polls requests, 600 unless set).
until_probe() {
  for _ in $(seq "${polls:-600}"); do
    refresh
    if eval "$@"; then return 0; fi
    sleep 0.1
  done
  fail "waited in vain for: $*"
}
click_at() { xdotool mousemove --sync "$1" "$2" click 1; }
# Clicks the widget the probe names: an object name, "button:Text", "tab:Title" or "menu:Title".
widget() {
  refresh
  local x y
  read -r x y < <(P widget "$1") || fail "no '$1' is shown"
  click_at "$x" "$y"
}
wait_gone() {  # a window titled $1 has closed
  for _ in $(seq 600); do xdotool search --onlyvisible --name "$1" >/dev/null 2>&1 || return 0; sleep 0.05; done
  fail "the window '$1' did not close"
}
# Starts the app with these arguments and activates its main window ($app_pid, $win).
start_app() {
  "$app" "$@" >>"$work/app.log" 2>&1 &
  app_pid=$!
  pids+=($app_pid)
  timeout 60 xdotool search --sync --onlyvisible --name "Formation Planner" >/dev/null || fail "no main window"
  win=$(xdotool search --onlyvisible --name "Formation Planner" | head -1)
  xdotool windowactivate --sync "$win" 2>/dev/null || xdotool windowfocus --sync "$win"
}
# A file dialog titled $1 (Qt's own under Xvfb: the file name field has the focus): the whole path $2 typed.
file_dialog() {
  timeout 60 xdotool search --sync --onlyvisible --name "$1" >/dev/null || fail "no '$1' dialog"
  xdotool key --clearmodifiers ctrl+a
  xdotool type --delay 5 "$2"
  xdotool key Return
  wait_gone "$1"
}
