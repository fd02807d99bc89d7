#!/usr/bin/env bash
# The windowed demo under a real X server (Xvfb), driven by xdotool.
# Session 1: W moves the camera, the mouse turns it, Tab releases the mouse
# (moving it then turns nothing), a click captures it again, Esc exits 0.
# Session 2: F gives a screen-sized window whose frame fills the screen, F
# again restores the exact size and position; a resize is followed by the
# frame; M cycles the camera modes (stats list them in order); H shows the key
# help, O hides the overlay; F12 writes a screenshot and says where.
# Usage: window_test.sh TRIBBLES OUT_DIR   (exit 77: skipped, no Xvfb/xdotool)
set -euo pipefail
tribbles=$(realpath "$1")
out=$2
needs="import convert identify compare"
source "$(dirname "$(realpath "$0")")/xvfb_session.sh"

# --- session 1: fly, look, release and recapture the mouse ---------------
start_demo fly
xdotool keydown w; sleep 1; xdotool keyup w        # fly forward (towards -z)
xdotool mousemove_relative --sync -- 200 0 2>/dev/null || xdotool mousemove_relative -- 200 0
sleep 0.5
import -window root "$out/window.png"
xdotool key Tab; sleep 0.5                          # release: the mouse turns nothing now
xdotool mousemove_relative -- 400 0; sleep 0.5
xdotool mousemove --window "$window" 320 180 click 1; sleep 0.5   # a click captures it again
xdotool mousemove_relative -- 200 0 2>/dev/null; sleep 0.5
quit_demo
# Started at z = 5.6 looking along -z (yaw 0); 0.0025 rad per pixel: 200 px
# turn 0.5 rad. 200 + 200 captured pixels: ~1.0; the 400 released ones: none.
cmake -DOUT="$out/fly.json" \
  "-DEXPECT=platform=^window$;frames>5;camera.position.2<5.0;camera.yaw>0.8;camera.yaw<1.3;camera.modes_visited.0=^free$" \
  -P "$check_stats" || fail "flying, looking or the mouse release went wrong"

# --- session 2: fullscreen, resize, modes, help, overlay, screenshot ------
start_demo modes
xdotool windowmove --sync "$window" 100 50 2>/dev/null || xdotool windowmove "$window" 100 50
sleep 0.5
before=$(geometry)
[ "$before" = "100,50 640x360" ] || fail "window is at '$before', expected '100,50 640x360'"
import -window root "$out/windowed.png"
[ "$(brightness "$out/windowed.png" 1200 660 60 40)" = 0 ] || fail "the screen outside the window is not black"

xdotool key f; sleep 2
full=$(geometry)
[ "$full" = "0,0 1280x720" ] || fail "fullscreen window is '$full', expected '0,0 1280x720'"
import -window root "$out/fullscreen.png"
for corner in "0 0" "1220 0" "0 680" "1220 680"; do
  b=$(brightness "$out/fullscreen.png" $corner 60 40)
  awk -v b="$b" 'BEGIN{exit !(b > 0.05)}' || fail "fullscreen frame does not reach the corner at $corner (brightness $b)"
done
xdotool key f; sleep 2
after=$(geometry)
[ "$after" = "$before" ] || fail "F again gave '$after', expected the old '$before'"

xdotool windowsize --sync "$window" 800 450 2>/dev/null || xdotool windowsize "$window" 800 450
sleep 1.5
import -window root "$out/resized.png"
b=$(brightness "$out/resized.png" 840 440 50 50)    # inside the grown part of the window
awk -v b="$b" 'BEGIN{exit !(b > 0.05)}' || fail "the frame did not follow the resize (brightness $b)"

# The help's key column is drawn in exactly rgb(255,214,120); the status
# text in rgb(236,236,230).
import -window root "$out/overlay.png"
xdotool key h; sleep 1
import -window root "$out/help.png"
[ "$(count_colour "$out/overlay.png" "rgb(255,214,120)")" -lt 20 ] || fail "key help shown before H"
[ "$(count_colour "$out/help.png" "rgb(255,214,120)")" -gt 200 ] || fail "H did not show the key help"
[ "$(count_colour "$out/overlay.png" "rgb(236,236,230)")" -gt 200 ] || fail "no overlay text in the window"
xdotool key h o; sleep 1
import -window root "$out/no_overlay.png"
[ "$(count_colour "$out/no_overlay.png" "rgb(236,236,230)")" -lt 20 ] || fail "O did not hide the overlay"
xdotool key o

rm -f "$out"/tribbles-*.png
xdotool key F12; sleep 1.5
shot=$(sed -n 's/^tribbles: screenshot saved to \.\/\(tribbles-[0-9-]*\.png\)$/\1/p' "$out/modes.err" | head -1)
[ -n "$shot" ] && [ -f "$out/$shot" ] || { cat "$out/modes.err"; fail "F12 wrote no screenshot"; }
[ "$(identify -format %wx%h "$out/$shot")" = "800x450" ] || fail "screenshot $shot is not the window's size"

for mode in flight follow free; do xdotool key m; sleep 1.5; done
quit_demo
cmake -DOUT="$out/modes.json" \
  "-DEXPECT=camera.modes_visited.0=^free$;camera.modes_visited.1=^flight$;camera.modes_visited.2=^follow$;camera.modes_visited.3=^free$;gl_errors=^0$" \
  -P "$check_stats" || fail "M did not cycle free -> flight -> follow -> free"
echo "window test passed; screenshots in $out"
