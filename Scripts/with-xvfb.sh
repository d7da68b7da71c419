#!/usr/bin/env bash
# Runs a command with DISPLAY set to a private virtual X server (ParaView on Debian 12 renders
# only through X; it has no EGL/OSMesa path). The server picks a free display itself
# (-displayfd), so concurrent runs never share, or tear down, each other's display -- which
# `xvfb-run -a` can do when two runs start at the same moment. -noreset: by default the server
# resets when its last client disconnects, and a client connecting during the reset is refused
# (about 1 connection in 100 when tests run one after the other: "bad X server connection").
set -euo pipefail
fifo=$(mktemp -u)
mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$fifo" >/dev/null 2>&1 &
xvfb_pid=$!
trap 'kill "$xvfb_pid" 2>/dev/null || true; rm -f "$fifo"' EXIT
read -r -t 30 display <"$fifo" || { echo "with-xvfb: Xvfb did not start" >&2; exit 1; }
export DISPLAY=":$display"
"$@"
