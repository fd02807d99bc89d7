#!/usr/bin/env bash
# The windowed demo survives being stopped: under Xvfb it is frozen with
# SIGSTOP for 4 s, continued, then sent SIGTERM. It must exit 0, and the stats
# it writes must show the stall capped (time dropped, no frame catching up
# more than physics.max_steps) and the physics clean.
# Usage: stall_test.sh TRIBBLES OUT_DIR   (exit 77: skipped, no Xvfb/xdotool)
# The catch-up cap is 100 steps (833 ms) here, not the default 16, and the
# demo runs 4 s before and after the stall: on a loaded 2-core machine (or
# under ASan) frames take 200-500 ms, and with the default cap every such
# frame would drop time, so "the physics ran around the stall" would test
# the machine's speed. The cap must still hold during the 4 s stall.
set -euo pipefail
tribbles=$(realpath "$1")
out=$2
source "$(dirname "$(realpath "$0")")/xvfb_session.sh"
demo_size=320x180

cap=100 run=4
start_demo stall --tribbles 60 --set physics.max_steps=$cap
sleep $run
kill -STOP $demo
sleep 4
kill -CONT $demo
sleep $run
kill -TERM $demo
status=0
wait $demo || status=$?
demo=
[ $status -eq 0 ] || { cat "$out/stall.err"; fail "SIGTERM after the stall gave exit status $status, expected 0"; }

cmake -DOUT="$out/stall.json" \
  "-DEXPECT=platform=^window$;physics.nan_count=^0$;physics.escaped=^0$;physics.max_penetration<0.03;physics.dropped_s>3;physics.max_steps_per_frame=^$cap$;physics.steps>300" \
  -P "$check_stats"
