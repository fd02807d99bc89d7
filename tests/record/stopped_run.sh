#!/usr/bin/env sh
# A recording stopped by a signal (SIGTERM, or SIGINT as Ctrl+C sends) is
# still a playable file: the demo finishes the encoders and writes the
# trailer. An MP4 without it has no index, and ffprobe refuses it.
#   stopped_run.sh TRIBBLES OUT_FILE SIGNAL
set -eu
tribbles=$1 video=$2 signal=$3
rm -f "$video"
"$tribbles" --headless --size 160x90 --frames 1000000 --record "$video" 2>"$video.err" &
demo=$!
# The file appears with the first frame; then a second of frames.
i=0
while [ ! -s "$video" ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i + 1)); done
sleep 1
kill -s "$signal" $demo
status=0
wait $demo || status=$?
[ $status -eq 0 ] || { cat "$video.err"; echo "FAIL: SIG$signal: exit status $status, expected 0"; exit 1; }
probe=$(ffprobe -v error -count_frames -show_entries stream=codec_name,nb_read_frames -of csv=p=0 "$video") ||
  { echo "FAIL: ffprobe refuses the stopped recording $video"; exit 1; }
echo "$probe"
frames=$(echo "$probe" | awk -F, '$1 == "h264" {print $2}')
[ "${frames:-0}" -gt 0 ] || { echo "FAIL: no video frames in $video"; exit 1; }
echo "$probe" | grep -q '^aac,' || { echo "FAIL: no audio stream in $video"; exit 1; }
echo "SIG$signal after $frames frames: a playable file"
