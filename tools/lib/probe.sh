# The app driven from outside on a private X server, for the scripts that click through it (tools/clickthrough.sh,
# tools/flight-screenshots.sh). Source after tools/lib/xsession.sh, with $work (xsession's folder), $probe_py
# (tools/clickthrough_probe.py) and a fail() that names the script's step.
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
