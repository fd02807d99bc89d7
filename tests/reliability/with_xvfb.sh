#!/usr/bin/env sh
# Runs a command with DISPLAY set to a fresh Xvfb server (a free display
# number, chosen by -displayfd), and stops the server afterwards. Prints
# nothing of its own, so the command's stderr is all the caller sees.
# Exit 77 (skipped) without Xvfb.
#   with_xvfb.sh COMMAND [ARGS...]
command -v Xvfb >/dev/null || { echo "Xvfb is not installed" >&2; exit 77; }
dir=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$dir/display" 2>/dev/null &
xvfb=$!
i=0
while [ ! -s "$dir/display" ] && [ $i -lt 200 ]; do sleep 0.1; i=$((i + 1)); done
if [ ! -s "$dir/display" ]; then kill $xvfb 2>/dev/null; rm -rf "$dir"; echo "Xvfb did not start" >&2; exit 1; fi
DISPLAY=:$(head -n1 "$dir/display") "$@"
status=$?
kill $xvfb 2>/dev/null
wait $xvfb 2>/dev/null
rm -rf "$dir"
exit $status
