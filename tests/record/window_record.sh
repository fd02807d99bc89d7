#!/usr/bin/env bash
# Recording in a window (Xvfb, keys by xdotool): `--record first.mkv` runs
# from the first frame; F9 stops it (the file is finished and playable), F9
# again starts a new video under a timestamped name in the current folder,
# and Esc ends the demo with that one finished too. Both carry the music.
# Usage: window_record.sh TRIBBLES OUT_DIR   (exit 77: skipped, no Xvfb/xdotool)
set -euo pipefail
tribbles=$(realpath "$1")
out=$2
for tool in Xvfb xdotool ffprobe; do
  command -v $tool >/dev/null || { echo "SKIP: $tool is not installed"; exit 77; }
done
rm -rf "$out"
mkdir -p "$out"
out=$(realpath "$out")

exec 3< <(Xvfb -displayfd 1 -screen 0 640x480x24 -nolisten tcp 2>/dev/null)
xvfb_pid=$!
read -r -t 20 display <&3 || { echo "Xvfb did not start"; exit 1; }
demo=
cleanup() {
  [ -n "$demo" ] && kill "$demo" 2>/dev/null || true
  kill "$xvfb_pid" 2>/dev/null || true
}
trap cleanup EXIT
export DISPLAY=:$display
fail() { echo "FAIL: $*"; cat "$out/demo.err" 2>/dev/null; exit 1; }

# No sound card here: the music's clock is the demo's, its track still goes
# into the video.
(cd "$out" && exec "$tribbles" --size 160x90 --record first.mkv 2>"$out/demo.err") &
demo=$!
window=$(timeout 30 xdotool search --sync --name '^Tribbles$' | head -1)
[ -n "$window" ] || fail "no Tribbles window appeared"
xdotool windowfocus --sync "$window" 2>/dev/null || true
sleep 2
xdotool key F9; sleep 1    # stops first.mkv
xdotool key F9; sleep 2    # a new video
xdotool key Escape
status=0
wait "$demo" || status=$?
demo=
[ $status -eq 0 ] || fail "Esc exited with status $status"

plays() { # file, codecs: ffprobe reads it, with video frames, and the audio codec
  local probe frames
  probe=$(ffprobe -v error -count_frames -show_entries stream=codec_name,nb_read_frames -of csv=p=0 "$1") ||
    fail "ffprobe refuses $1"
  frames=$(echo "$probe" | awk -F, '$1 == "h264" {print $2}')
  [ "${frames:-0}" -gt 0 ] || fail "$1 has no video frames: $probe"
  echo "$probe" | grep -q '^aac,' || fail "$1 has no AAC stream: $probe"
  echo "$1: $frames frames, with the music"
}
grep -q "video saved to first.mkv" "$out/demo.err" || fail "F9 did not say it stopped first.mkv"
plays "$out/first.mkv"
keyed=$(ls "$out"/tribbles-*.mp4 2>/dev/null | head -1)
[ -n "$keyed" ] || fail "F9 wrote no tribbles-*.mp4"
grep -q "recording to ./$(basename "$keyed") (F9 stops)" "$out/demo.err" || fail "F9 did not name its file"
plays "$keyed"
