#!/usr/bin/env bash
# Runs a GL test on the current X display, or on a private Xvfb (Mesa's software renderer) when
# there is none, as CI and a fresh Debian machine have.
#
# Not `xvfb-run -a`: two of those started at once (ctest runs tests in parallel) can pick the same
# display number, and the first to finish then kills the other's server. Xvfb -displayfd picks a
# free display itself and reports it once it is listening. -noreset: an X server resets when its
# last client leaves, and a test that opens its next window during that reset cannot connect.
set -euo pipefail
if [[ -n "${DISPLAY:-}" ]] && command -v xdpyinfo >/dev/null && xdpyinfo >/dev/null 2>&1; then
  exec "$@"
fi
command -v Xvfb >/dev/null || {
  echo "run_with_display: no X display and no Xvfb (apt-get install xvfb)" >&2
  exit 1
}
number_file=$(mktemp)
server_log=$(mktemp)
exec 3>"$number_file"
Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp -noreset >"$server_log" 2>&1 &
server=$!
exec 3>&-
trap 'kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; rm -f "$number_file" "$server_log"' EXIT
number=""
for _ in $(seq 200); do
  number=$(tr -d '[:space:]' <"$number_file")
  [[ -n "$number" ]] && break
  kill -0 "$server" 2>/dev/null || break
  sleep 0.05
done
if [[ -z "$number" ]]; then
  echo "run_with_display: Xvfb did not start" >&2
  exit 1
fi
export DISPLAY=":$number"
unset WAYLAND_DISPLAY
status=0
"$@" || status=$?
if ((status != 0)); then
  # say whether the X server was still there, and what it said
  if ! kill -0 "$server" 2>/dev/null; then
    echo "run_with_display: Xvfb on :$number exited during the test" >&2
  fi
  echo "run_with_display: Xvfb's output:" >&2
  tail -n 30 "$server_log" >&2 || true
fi
exit "$status"
