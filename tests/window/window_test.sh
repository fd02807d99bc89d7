#!/usr/bin/env bash
# The windowed demo under a real X server (Xvfb), driven by xdotool:
# W moves the camera, the mouse turns it, Esc exits with status 0, and the
# stats written at exit say so. Usage: window_test.sh TRIBBLES OUT_DIR
set -euo pipefail
tribbles=$1
out=$2
mkdir -p "$out"
rm -f "$out/window.json"

# -displayfd picks a free display number and tells us which.
exec 3< <(Xvfb -displayfd 1 -screen 0 1280x720x24 -nolisten tcp 2>/dev/null)
read -r -t 20 display <&3 || { echo "Xvfb did not start"; exit 1; }
xvfb_pid=$(pgrep -n Xvfb)
trap 'kill $xvfb_pid 2>/dev/null || true' EXIT
export DISPLAY=:$display

"$tribbles" --no-music --size 640x360 --stats "$out/window.json" &
demo=$!
window=$(timeout 30 xdotool search --sync --name '^Tribbles$' | head -1)
[ -n "$window" ] || { echo "no Tribbles window appeared"; exit 1; }
xdotool windowfocus --sync "$window" 2>/dev/null || true
sleep 1
xdotool keydown w; sleep 1; xdotool keyup w        # fly forward (towards -z)
xdotool mousemove_relative --sync -- 200 0 2>/dev/null || xdotool mousemove_relative -- 200 0
sleep 0.5
import -window root "$out/window.png"
xdotool key Escape
status=0
wait $demo || status=$?
[ $status -eq 0 ] || { echo "Esc exited with status $status, expected 0"; exit 1; }

# The camera starts at z = 5.6 looking along -z with yaw 0.
cmake -DOUT="$out/window.json" \
  "-DEXPECT=platform=^window$;frames>5;camera.position.2<5.0;camera.yaw>0.05" \
  -P "$(dirname "$0")/../golden/check_stats.cmake"
