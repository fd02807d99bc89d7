#!/usr/bin/env bash
# The windowed demo plays the default track through OpenAL: with OpenAL
# Soft's wave backend the music written must be audible and the stats must
# say the beat followed the device's clock. Then, with ALSA as the only
# backend and no sound card, exactly one line says there is no audio device.
# Usage: window_music_test.sh TRIBBLES WAV_LEVEL OUT_DIR   (exit 77: skipped, no Xvfb/xdotool)
# The music is refilled once a frame, so a frame longer than the buffer ring
# (default 4 x 60 ms) runs the source dry: an underrun. On a loaded 2-core
# machine (or under ASan) single frames take 300-500 ms, so the test uses a
# 4 x 250 ms ring: "no underrun" then tests the streaming, not the machine.
set -euo pipefail
tribbles=$(realpath "$1")
wav_level=$2
out=$3
source "$(dirname "$(realpath "$0")")/xvfb_session.sh"
rm -f "$out/music.json" "$out/music.wav"
export TRIBBLES_CACHE_DIR="$out/cache"

printf '[general]\ndrivers=wave\n[wave]\nfile=%s\n' "$out/music.wav" > "$out/wave.conf"
# --quality high: auto's preset changes rebuild the renderer, a stall the
# 250 ms buffer would not cover on a loaded machine.
ALSOFT_CONF="$out/wave.conf" "$tribbles" --size 320x180 --frames 300 --quality high --set music.buffer_ms=250 --stats "$out/music.json" 2> "$out/music.err"
[ ! -s "$out/music.err" ] || { echo "stderr not empty:"; cat "$out/music.err"; exit 1; }
"$wav_level" "$out/music.wav" 0.02
cmake -DOUT="$out/music.json" \
  "-DEXPECT=platform=^window$;audio.clock=^device$;audio.device=.;audio.beats>100;audio.beat_max>0.1;audio.underruns=^0$" \
  -P "$check_stats"

# No sound card: one line, then silence on the demo clock (exit 0).
if grep -q '^ *[0-9]' /proc/asound/cards 2>/dev/null; then
  echo "a sound card is present: the no-device check is skipped"
  exit 0
fi
printf '[general]\ndrivers=alsa\n' > "$out/alsa.conf"
ALSOFT_CONF="$out/alsa.conf" "$tribbles" --size 320x180 --frames 10 --stats "$out/nodevice.json" 2> "$out/nodevice.err"
cat "$out/nodevice.err"
[ "$(wc -l < "$out/nodevice.err")" -eq 1 ] || { echo "expected exactly one line on stderr"; exit 1; }
grep -q "no audio device" "$out/nodevice.err"
cmake -DOUT="$out/nodevice.json" "-DEXPECT=audio.clock=^demo$;audio.beats>100" \
  -P "$check_stats"
