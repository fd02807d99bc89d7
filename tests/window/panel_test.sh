#!/usr/bin/env bash
# The tweak panel under Xvfb, driven by xdotool.
# Session 1 (a still scene: no tribbles, the light held): F2 draws the panel
# (its pixels change, the rest of the window does not), the mouse then moves
# the pointer, not the view; F2 again removes it and gives the mouse back to
# the free-fly look.
# Session 2: with the panel open a click at the left end of the fur shell
# slider moves its grab there and sets fur.shells to 1, and --stats shows
# it: shells drawn per tribble drawn falls far below the 32 of the high
# preset (fur.lod off, so every drawn tribble draws exactly fur.shells
# shells; the frames before the click count 32).
# Usage: panel_test.sh TRIBBLES OUT_DIR   (exit 77: skipped, no Xvfb/xdotool)
set -euo pipefail
tribbles=$(realpath "$1")
out=$2
needs="import convert identify compare"
source "$(dirname "$(realpath "$0")")/xvfb_session.sh"
demo_size=800x600

# Pixels that differ by more than 10% between two screenshots, in a w x h
# block at x,y, as a fraction of the block.
changed() { # a.png b.png x y w h
  local n
  n=$(compare -metric AE -fuzz 10% "$1[$5x$6+$3+$4]" "$2[$5x$6+$3+$4]" null: 2>&1 || true)
  awk -v n="${n%% *}" -v a="$(($5 * $6))" 'BEGIN{printf "%.3f", n / a}'
}
above() { awk -v a="$1" -v b="$2" 'BEGIN{exit !(a > b)}'; }
# Waits (up to 30 s) until the demo has drawn its first frames into the window.
wait_drawn() {
  for _ in $(seq 60); do
    import -window root "$out/first.png"
    above "$(brightness "$out/first.png" 440 40 340 520)" 0.05 && { sleep 1; return; }
    sleep 0.5
  done
  fail "the demo drew nothing in 30 s"
}

# The panel's left column (it is 400 pixels wide at the window's left edge)
# and a block of the scene right of it.
panel_block="20 40 360 520" scene_block="440 40 340 520"

# --- session 1: open, look, close -----------------------------------------
start_demo panel --quality high --tribbles 0 --set physics.scripted=0 --set light.pin=1
wait_drawn
import -window root "$out/closed.png"
xdotool key F2; sleep 1.5
import -window root "$out/open.png"
xdotool mousemove_relative -- 300 0; sleep 0.5     # the pointer, not the view
xdotool key F2; sleep 1.5
import -window root "$out/closed_again.png"
xdotool mousemove_relative -- 200 0; sleep 0.5     # captured again: turns the view
quit_demo
c=$(changed "$out/closed.png" "$out/open.png" $panel_block)
above "$c" 0.5 || fail "F2 did not draw the panel: $c of its block changed"
c=$(changed "$out/closed.png" "$out/open.png" $scene_block)
above 0.02 "$c" || fail "F2 changed the scene beside the panel: $c of that block"
c=$(changed "$out/open.png" "$out/closed_again.png" $panel_block)
above "$c" 0.5 || fail "F2 again did not remove the panel: $c of its block changed"
# Started at yaw 0, 0.0025 rad per pixel: only the 200 captured pixels turn it (0.5 rad).
cmake -DOUT="$out/panel.json" "-DEXPECT=platform=^window$;camera.yaw>0.3;camera.yaw<0.7;gl_errors=^0$" \
  -P "$check_stats" || fail "the mouse turned the view while the panel was open, or not after it closed"

# --- session 2: the shell slider --------------------------------------------
# "X Y" of the top-left pixel of the first slider grab in the panel, found by
# its colour (Dear ImGui's dark style: rgb(61,133,224)): fur.shells's, as
# the fur group comes first, open, and its first row is a checkbox.
first_grab() {
  convert "$1" -crop 400x600+0+0 +repage txt:- | awk -F'[,:]' '/#3D85E0/{print $1, $2; exit}'
}
start_demo slider --quality high --set fur.lod=0 --set shadow.enabled=0 --tribbles 12
wait_drawn
xdotool key F2
grab_in() { # screenshot name: waits (up to 30 s) for a frame with a slider grab, sets grab_x, grab_y
  for _ in $(seq 60); do
    sleep 0.5
    import -window root "$out/$1"
    read -r grab_x grab_y < <(first_grab "$out/$1") && return
  done
  return 1
}
grab_in slider_before.png || fail "no slider in the panel"
above "$grab_x" 30 || fail "the shell slider's grab is at x=$grab_x, not in the middle (32 of 1..128)"
# A click at the slider's left end sets its least value; let go, the renderer
# is rebuilt with it.
# ImGui reads the pointer once a frame and a loaded machine may draw 2 a
# second: the pointer rests before the press, the button stays down a while.
# Then the pointer leaves the panel, so no tooltip covers the slider.
xdotool mousemove --window "$window" 18 $((grab_y + 6)); sleep 1
xdotool mousedown 1; sleep 1; xdotool mouseup 1; sleep 1
xdotool mousemove --window "$window" 600 300
y=$grab_y
for _ in $(seq 20); do # until a frame shows the grab moved (or 10 s)
  grab_in slider.png || fail "no slider after the click"
  above 30 "$grab_x" && break
done
[ "$grab_y" = "$y" ] && above 30 "$grab_x" ||
  fail "the click did not move the shell slider to its left end (grab at $grab_x,$grab_y)"
sleep 6
quit_demo
per_tribble=$(awk '/"shells_drawn"/{gsub(/[,]/,""); s=$2} /"tribbles_drawn"/{gsub(/[,]/,""); t=$2} END{print (t > 0 ? s / t : -1)}' \
  "$out/slider.json")
above "$per_tribble" 0 || fail "no tribble was drawn"
above 20 "$per_tribble" || fail "the slider did not reach fur.shells: $per_tribble shells per tribble (about 32 before)"
cmake -DOUT="$out/slider.json" "-DEXPECT=gl_errors=^0$" -P "$check_stats" || fail "GL errors with the panel"
echo "panel test passed ($per_tribble shells per tribble after the slider); screenshots in $out"
