# Sourced by the scripts that drive the real app on a private X server (tools/clickthrough.sh,
# tools/fetch-imagery-screenshot.sh): a temporary folder, Xvfb at 1280x800, the app's environment and the
# matchbox window manager, all stopped on exit.
#
#   xsession_begin           makes $work and starts Xvfb (the display number is chosen by Xvfb itself and
#                            written when it is ready: no fixed :99 to collide with); exports DISPLAY, the Qt
#                            platform and software GL; the caller then sets HOME and XDG_* as it needs
#   xsession_wm [ARGS...]    starts matchbox (every application window full-screen and focused, dialogs centred)
#                            and waits, bounded, until it has claimed the root window
#   pids+=(PID)              anything else started in the background is stopped on exit too
#   xsession_require TOOL... exits 77 (skipped), naming the first tool missing, before anything is started
#   fail MESSAGE             "$me: FAILED at step '$step': MESSAGE" and the app log's last lines, exit 1
# The caller sets me (its name, for messages) before sourcing this, and step as it goes. A failure here calls fail.

work=$(mktemp -d)
pids=()
xsession_cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap xsession_cleanup EXIT
trap "exit 1" INT TERM

step=${step:-start}
fail() { echo "$me: FAILED at step '$step': $*" >&2; [ -f "$work/app.log" ] && tail -20 "$work/app.log" >&2; exit 1; }
xsession_require() {
  local tool
  for tool in "$@"; do
    command -v "$tool" >/dev/null || { echo "$me: $tool is missing (tools/deps.sh installs it); skipped" >&2; exit 77; }
  done
}

xsession_fail() {
  if declare -F fail >/dev/null; then fail "$@"; fi
  echo "xsession: $*" >&2
  exit 1
}

xsession_begin() {
  mkfifo "$work/displayfd"
  Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp -noreset 3>"$work/displayfd" >"$work/xvfb.log" 2>&1 &
  pids+=($!)
  local dnum
  read -r dnum <"$work/displayfd" || xsession_fail "Xvfb did not start"
  export DISPLAY=":$dnum" QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1
  export XDG_RUNTIME_DIR="$work/run"
  mkdir -p "$XDG_RUNTIME_DIR"
  chmod 700 "$XDG_RUNTIME_DIR"
}

xsession_wm() {
  matchbox-window-manager -use_titlebar no "$@" >"$work/wm.log" 2>&1 &
  pids+=($!)
  # Up when it has claimed the root window (EWMH's supporting-WM check).
  for _ in $(seq 600); do
    xprop -root _NET_SUPPORTING_WM_CHECK 2>/dev/null | grep -q "window id" && return 0
    sleep 0.05
  done
  xsession_fail "the window manager did not start"
}
