#!/usr/bin/env bash
# Recording in a window (Xvfb, keys by xdotool): `--record first.mkv` runs
# from the first frame; F9 stops it (the file is finished and playable), F9
# again starts a new video under a timestamped name in the current folder,
# and Esc ends the demo with that one finished too. Both carry the music.
# Usage: with_xvfb.sh window_record.sh TRIBBLES OUT_DIR   (exit 77: skipped,
# no xdotool or ffprobe; with_xvfb.sh gives the X server)
set -euo pipefail
tribbles=$(realpath "$1")
out=$2
for tool in xdotool ffprobe; do
  command -v $tool >/dev/null || { echo "SKIP: $tool is not installed"; exit 77; }
done
rm -rf "$out"
mkdir -p "$out"
out=$(realpath "$out")

[ -n "${DISPLAY:-}" ] || { echo "no DISPLAY: run under tests/reliability/with_xvfb.sh"; exit 1; }
demo=
trap '[ -n "$demo" ] && kill "$demo" 2>/dev/null || true' EXIT
fail() { echo "FAIL: $*"; cat "$out/demo.err" 2>/dev/null; exit 1; }

# No sound card here: the music's clock is the demo's, its track still goes
# into the video.
(cd "$out" && exec "$tribbles" --size 160x90 --record first.mkv 2>"$out/demo.err") &
demo=$!
window=$(timeout 30 xdotool search --sync --name '^Tribbles$' | head -1)
[ -n "$window" ] || fail "no Tribbles window appeared"
xdotool windowfocus --sync "$window" 2>/dev/null || true
# Each step waits for the demo to show it has acted (keys pressed while it
# is still starting would arrive in one frame, and F9 twice in one frame is
# one press). A video file appears with its first frame.
wait_for() { # what, test...
  local what=$1 i=0; shift
  while ! "$@" && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
  "$@" || fail "waited 30 s for $what"
}
wait_for "first.mkv" test -s "$out/first.mkv"
sleep 1
xdotool key F9             # stops first.mkv
wait_for "F9 to stop first.mkv" grep -q "video saved to first.mkv" "$out/demo.err"
xdotool key F9             # a new video
wait_for "F9 to start a video" grep -q "recording to " "$out/demo.err"
keyed=$out/$(sed -n 's|.*recording to \./\(tribbles-.*\.mp4\) (F9 stops).*|\1|p' "$out/demo.err")
wait_for "$keyed" test -s "$keyed"
sleep 1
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
plays "$out/first.mkv"
plays "$keyed"
