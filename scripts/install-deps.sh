#!/usr/bin/env bash
# Installs the Debian 12 packages the build needs (and, with --test, what the
# tests use), skipping what is already there. Runs apt-get as root, or
# through sudo.
set -euo pipefail
packages=(build-essential cmake pkg-config libimgui-dev
          libglfw3-dev libglew-dev libglm-dev libbullet-dev libopenal-dev libstb-dev libosmesa6-dev libgtest-dev
          libegl-dev libegl-mesa0  # --headless=egl: the EGL loader and Mesa's EGL driver
          libvorbis-dev   # libvorbisenc: the music generator and benchmark (tools/)
          libavformat-dev libavcodec-dev libswscale-dev libswresample-dev libavutil-dev)  # --record FILE.mp4; libavcodec decodes the music
if [ "${1:-}" = "--test" ]; then
  packages+=(xvfb xdotool imagemagick clang libclang-rt-14-dev
             ffmpeg  # ffprobe and framemd5: the recording tests read the videos back
             butteraugli  # the benchmark's perceptual score (bench.smoke)
             linux-perf)  # profiling, and scripts/thread_split.py's scheduler trace
  # The real-music beat corpus: libopenmpt renders the tracker modules these
  # game-data packages ship; aubio is the peer in the music benchmark.
  packages+=(libopenmpt-dev aubio-tools ironseed-data pekka-kana-2-data gl-117-data freedroid-data biniax2-data
             bomberclone-data rafkill-data pachi-data madbomber-data circuslinux-data)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "Installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
