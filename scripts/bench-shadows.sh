#!/usr/bin/env bash
# Shadow-map sweep for the benchmark (until `tribbles --bench` carries it):
# shadow.size 512..4096 x shadow.pcf 1/3/5, plus shadows off, against the
# 4096 / 5x5 reference. The default camera watches the room while the light
# runs one whole loop (zenith to grazing) in FRAMES frames, one per second of
# demo time. Prints a table of ms per frame and PSNR against the reference (mean and
# minimum over the frames), and writes it to OUT/shadow_bench.tsv. Timing is
# the smallest of REPEATS interleaved runs' median frame times: on a shared
# machine interference only ever adds time.
#   scripts/bench-shadows.sh [OUT_DIR] [WxH] [FRAMES] [REPEATS]
# Needs build/tribbles and build/image_tool (a build with tests).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-bench-shadows}
size=${2:-640x360}
frames=${3:-60}
repeats=${4:-5}
exe=build/tribbles
tool=build/image_tool
[[ -x $exe && -x $tool ]] || { echo "bench-shadows: build first (cmake --build build)" >&2; exit 1; }
mkdir -p "$out"
common=(--headless --no-music --size "$size" --frames "$frames" --fps 1 --set light.speed=$((60 / frames > 0 ? 60 / frames : 1)))
configs=("off 0 512 1")
for s in 512 1024 2048 4096; do for k in 1 3 5; do configs+=("${s}_pcf$k 1 $s $k"); done; done

run() { # name enabled size pcf -> extra args
  "$exe" "${common[@]}" --set shadow.enabled="$2" --set shadow.size="$3" --set shadow.pcf="$4" "${@:5}"
}
# Frames for the error measure (recording costs time, so timing runs are separate).
for c in "${configs[@]}"; do
  read -r name en sz k <<<"$c"
  rm -rf "$out/$name"; mkdir -p "$out/$name"
  run "$name" "$en" "$sz" "$k" --record "$out/$name" 2>/dev/null
done
# Timing: every configuration once per round, rounds interleaved.
for ((r = 0; r < repeats; ++r)); do
  for c in "${configs[@]}"; do
    read -r name en sz k <<<"$c"
    run "$name" "$en" "$sz" "$k" --stats "$out/$name.r$r.json"
  done
done
best_ms() { # the smallest of the per-run median frame times
  for f in "$@"; do sed -n 's/.*"median": \([0-9.e+-]*\).*/\1/p' "$f" | head -1; done | sort -g | head -1
}
psnr() { # mean and minimum PSNR of a configuration's frames against the reference's
  for f in "$out/4096_pcf5"/frame_*.png; do
    "$tool" compare "$f" "$out/$1/$(basename "$f")" /dev/null 0 1 255 | sed -n 's/^PSNR \([0-9.inf]*\) dB.*/\1/p'
  done | awk '{if ($1 == "inf") $1 = 99; s += $1; if (NR == 1 || $1 < m) m = $1} END {printf "%.2f %.2f", s / NR, m}'
}
printf "config\tms_median\tpsnr_mean_db\tpsnr_min_db\n" | tee "$out/shadow_bench.tsv"
for c in "${configs[@]}"; do
  read -r name _ <<<"$c"
  read -r mean min <<<"$(psnr "$name")"
  printf "%s\t%.1f\t%s\t%s\n" "$name" "$(best_ms "$out/$name".r*.json)" "$mean" "$min" | tee -a "$out/shadow_bench.tsv"
done
