#!/usr/bin/env bash
# Installs the Debian 12 packages the build needs (and, with --test, what the
# tests use), skipping what is already there. Runs apt-get as root, or
# through sudo.
set -euo pipefail
packages=(build-essential cmake pkg-config
          libglfw3-dev libglew-dev libglm-dev libbullet-dev libopenal-dev libstb-dev libosmesa6-dev libgtest-dev
          libvorbis-dev)  # libvorbisenc: the music generator and benchmark (tools/)
if [ "${1:-}" = "--test" ]; then
  packages+=(xvfb xdotool imagemagick clang libclang-rt-14-dev
             butteraugli)  # the benchmark's perceptual score (bench.smoke)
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
