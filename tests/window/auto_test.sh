#!/usr/bin/env bash
# --quality auto in a window under Xvfb (llvmpipe): at 1280x720 high is far
# slower than auto.fps (30), so within 24 frames auto steps the render scale
# and the preset down from where it starts (high, full scale), and the frame
# time it measures at the end is below the one it measured at the start.
# Asserts relations between the run's own numbers, never a time threshold.
# Usage: auto_test.sh TRIBBLES OUT_DIR   (exit 77: skipped, no Xvfb/xdotool)
set -euo pipefail
tribbles=$(realpath "$1")
out=$2
source "$(dirname "$(realpath "$0")")/xvfb_session.sh"
demo_size=1280x720

start_demo auto --quality auto --camera flight --frames 24
status=0
wait "$demo" || status=$?
demo=
[ $status -eq 0 ] || { cat "$out/auto.err"; fail "the demo exited with status $status"; }
cmake -DOUT="$out/auto.json" \
  "-DEXPECT=platform=^window$;quality=^auto$;auto.enabled=^ON$|^true$;auto.cost=^wall_clock$;auto.start_preset=^high$;auto.start_scale=^1$;auto.downs>0;auto.level>0;gl_errors=^0$" \
  -P "$check_stats" || fail "auto did not step down under llvmpipe's slow frames"
# check_stats prints each key it checked as "-- key = value".
value() { cmake -DOUT="$out/auto.json" "-DEXPECT=$1=." -P "$check_stats" | sed -n "s/^-- $1 = //p"; }
start=$(value auto.start_ms) final=$(value auto.final_ms) scale=$(value auto.scale) preset=$(value auto.preset)
awk -v a="$final" -v b="$start" 'BEGIN{exit !(a < b)}' || fail "frame time did not come down: $start ms at the start, $final ms at the end"
awk -v s="$scale" -v p="$preset" 'BEGIN{exit !(s < 1 || p != "high")}' || fail "neither the scale ($scale) nor the preset ($preset) went down"
echo "auto test passed: $start ms -> $final ms, now $preset at scale $scale"
