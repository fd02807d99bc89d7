#!/usr/bin/env bash
# The windowed demo survives being stopped: under Xvfb it is frozen with
# SIGSTOP for 4 s, continued, then sent SIGTERM. It must exit 0, and the stats
# it writes must show the stall capped (time dropped, no frame catching up
# more than physics.max_steps) and the physics clean.
# Usage: stall_test.sh TRIBBLES OUT_DIR CHECK_STATS_CMAKE
# The catch-up cap is 100 steps (833 ms) here, not the default 16, and the
# demo runs 4 s before and after the stall: on a loaded 2-core machine (or
# under ASan) frames take 200-500 ms, and with the default cap every such
# frame would drop time, so "the physics ran around the stall" would test
# the machine's speed. The cap must still hold during the 4 s stall.
set -euo pipefail
tribbles=$1
out=$2
check=$3
mkdir -p "$out"
rm -f "$out/stall.json" "$out/display"

# -displayfd picks a free display number and writes it once the server is up.
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$out/display" 2>/dev/null &
xvfb_pid=$!
trap 'kill $xvfb_pid 2>/dev/null || true' EXIT
for _ in $(seq 200); do [ -s "$out/display" ] && break; sleep 0.1; done
[ -s "$out/display" ] || { echo "Xvfb did not start"; exit 1; }
export DISPLAY=:$(head -n1 "$out/display")

cap=100 run=4
"$tribbles" --no-music --size 320x180 --tribbles 60 --set physics.max_steps=$cap --stats "$out/stall.json" &
demo=$!
if ! timeout 30 xdotool search --sync --name '^Tribbles$' >/dev/null; then
  kill $demo 2>/dev/null || true
  echo "no Tribbles window appeared"
  exit 1
fi
sleep $run
kill -STOP $demo
sleep 4
kill -CONT $demo
sleep $run
kill -TERM $demo
status=0
wait $demo || status=$?
[ $status -eq 0 ] || { echo "SIGTERM after the stall gave exit status $status, expected 0"; exit 1; }

cmake -DOUT="$out/stall.json" \
  "-DEXPECT=platform=^window$;physics.nan_count=^0$;physics.escaped=^0$;physics.max_penetration<0.03;physics.dropped_s>3;physics.max_steps_per_frame=^$cap$;physics.steps>300" \
  -P "$check"
