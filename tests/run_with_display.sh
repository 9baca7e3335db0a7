#!/usr/bin/env bash
# Runs a GL test on the current X display, or under Xvfb (Mesa's software renderer) when there is
# none, as CI and a fresh Debian machine have.
set -euo pipefail
if [[ -n "${DISPLAY:-}" ]] && command -v xdpyinfo >/dev/null && xdpyinfo >/dev/null 2>&1; then
  exec "$@"
fi
command -v xvfb-run >/dev/null || { echo "run_with_display: no X display and no xvfb-run (apt-get install xvfb xauth)" >&2; exit 1; }
exec xvfb-run -a -s "-screen 0 1920x1080x24" "$@"
