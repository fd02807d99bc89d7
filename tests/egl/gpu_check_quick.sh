#!/usr/bin/env bash
# scripts/gpu_check.sh as far as this machine allows: packs a lean build
# (-DTRIBBLES_VIDEO=OFF, in BUILD_DIR/gpu_lean, as the real pack makes it, so
# the 56 MiB limit is checked too) into a bundle (no GL loader download), then runs the check from the bundle in its
# quick mode on llvmpipe through EGL, with the golden frames held to 45 dB.
# The GPU needs only the full mode. Exit 77 (skipped) where EGL cannot start.
#   gpu_check_quick.sh BUILD_DIR OUT_DIR
set -euo pipefail
build=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
if ! err=$("$build/tribbles" --headless=egl --frames 1 --size 8x8 2>&1); then
  echo "EGL unavailable here: $err"
  exit 77
fi
script=$(dirname "$0")/../../scripts/gpu_check.sh
"$script" pack --build "$build/gpu_lean" --no-debs --dest "$out/bundle"
"$script" run --quick --bundle "$out/bundle" --out "$out/report" --min-psnr 45
# Every golden frame got a row, the bench wrote its JSON with the GPU keys.
goldens=$(grep -c '^golden_test(' "$(dirname "$0")/../golden/CMakeLists.txt")
rows=$(grep -c '^| [a-z_0-9]* | PSNR ' "$out/report/report.md")
[ "$rows" = "$goldens" ] || { echo "report.md has $rows golden rows, expected $goldens"; exit 1; }
grep -q '"gpu_ms_median"' "$out/report/bench.json" || { echo "bench.json has no gpu_ms_median"; exit 1; }
grep -q '"gpu_ms_p95"' "$out/report/bench.json" || { echo "bench.json has no gpu_ms_p95"; exit 1; }
[ -s "$out/report/egl_frames.tar" ] || { echo "no egl_frames.tar"; exit 1; }
echo "gpu_check quick: $rows golden frames, bench and report written"
