# Sourced by the window tests: starts Xvfb, and gives the helpers that start
# the demo in it, quit it with Esc and measure screenshots. Expects
# $tribbles (the executable) and $out (a folder for logs, stats, screenshots);
# $needs may name the tools a test uses besides Xvfb and xdotool (ImageMagick's
# for the screenshot helpers). Exit 77 (skipped) when a tool is missing.
for tool in Xvfb xdotool ${needs:-}; do
  command -v $tool >/dev/null || { echo "SKIP: $tool is not installed"; exit 77; }
done
mkdir -p "$out"
out=$(realpath "$out")
check_stats="$(dirname "$(realpath "$0")")/../golden/check_stats.cmake"

# -displayfd picks a free display number and tells us which; -br: a black
# root window, so "not black" means "the demo drew there".
exec 3< <(Xvfb -displayfd 1 -br -screen 0 1280x720x24 -nolisten tcp 2>/dev/null)
xvfb_pid=$!
read -r -t 20 display <&3 || { echo "Xvfb did not start"; exit 1; }
demo=
cleanup() {
  [ -n "$demo" ] && kill "$demo" 2>/dev/null || true
  kill "$xvfb_pid" 2>/dev/null || true
}
trap cleanup EXIT
export DISPLAY=:$display

fail() { echo "FAIL: $*"; exit 1; }

# The demo runs as a user starts it (--quality auto, the window's default);
# a test that compares pixels or shell counts across frames pins a preset.
start_demo() { # name, extra args... (window size: $demo_size, default 640x360)
  local name=$1; shift
  rm -f "$out/$name.json"
  (cd "$out" && exec "$tribbles" --no-music --size "${demo_size:-640x360}" --stats "$out/$name.json" "$@" 2>"$out/$name.err") &
  demo=$!
  window=$(timeout 30 xdotool search --sync --name '^Tribbles$' | head -1)
  [ -n "$window" ] || fail "no Tribbles window appeared"
  xdotool windowfocus --sync "$window" 2>/dev/null || true
  sleep 1
}

quit_demo() { # expects exit status 0 on Esc
  xdotool key Escape
  local status=0
  wait "$demo" || status=$?
  demo=
  [ $status -eq 0 ] || { cat "$out"/*.err; fail "Esc exited with status $status, expected 0"; }
}

geometry() { # "X,Y WxH" of the window
  xdotool getwindowgeometry "$window" | awk '/Position/{p=$2} /Geometry/{g=$2} END{print p, g}'
}

# Mean brightness (0..1) of a w x h block at x,y of a screenshot.
brightness() { convert "$1" -crop "$4x$5+$2+$3" +repage -colorspace Gray -format "%[fx:mean]" info:; }

# Number of pixels of exactly this colour.
count_colour() {
  convert "$1" -fill black +opaque "$2" -fill white -opaque "$2" -colorspace Gray -format "%[fx:round(mean*w*h)]" info:
}
