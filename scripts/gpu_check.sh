#!/usr/bin/env bash
# The GPU check: the demo on a real GPU through --headless=egl. In two halves,
# because the lent NVIDIA machines have none of the Debian packages the build
# needs and reach no package registry, so the build is made here and carried:
#
#   scripts/gpu_check.sh pack [--build DIR] [--no-build] [--dest DIR] [--no-debs]
#     here: builds tribbles and image_tool in DIR (default build-gpu/, a lean
#     build configured with -DTRIBBLES_VIDEO=OFF: FFmpeg and its codecs would
#     not fit the device tool's 64 MiB), copies
#     them and every library they load but glibc and the GL loaders into DEST
#     (default .gpu/, ignored by git), and downloads Debian's GL loader
#     packages (glvnd's libEGL/libGL/libOpenGL) into DEST/debs.
#   scripts/gpu_check.sh run [--quick] [--bundle DIR] [--out DIR] [--min-psnr DB]
#     there (or here, on llvmpipe): unpacks the loaders where none are, then
#     1. one --stats run through EGL (renderer, context, gpu_ms),
#     2. every golden frame of tests/golden/CMakeLists.txt through EGL,
#        compared with the committed OSMesa golden (reported, not failed,
#        unless --min-psnr is given),
#     3. --bench --headless=egl at 1920x1080, 16 frames (--quick: 64x36, 2),
#        cut off after 330 s so the whole run stays under 10 minutes.
#     Writes report.md, stats.json, bench.json, bench.png, bench.txt and
#     egl_frames.tar (the EGL frames, diffs where outside the tolerance) into OUT (default $OUT,
#     else build/gpu_check): within the 8 files the device tool brings back.
#
# With the device tool, from the root of the checkout the session sends:
#   scripts/gpu_check.sh pack      # here, once
#   run(command="bash scripts/gpu_check.sh run", carry=[".gpu"], timeout_s=560)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

die() { echo "gpu_check: $*" >&2; exit 1; }

# --- pack --------------------------------------------------------------------
# Libraries the target machine brings itself: glibc's, and the GL loaders
# (glvnd, from DEST/debs) that must match its driver's vendor library.
system_lib() {
  case $1 in
  libc.so* | libm.so* | libdl.so* | libpthread.so* | librt.so* | ld-linux* | linux-vdso*) return 0 ;;
  libGL.so* | libGLX.so* | libGLdispatch.so* | libEGL.so* | libOpenGL.so* | libGLESv2.so*) return 0 ;;
  esac
  return 1
}

pack() {
  local build=build-gpu dest=.gpu debs=1 make=1
  while [ $# -gt 0 ]; do
    case $1 in
    --build) build=$2; shift 2 ;;
    --dest) dest=$2; shift 2 ;;
    --no-debs) debs=0; shift ;;
    --no-build) make=0; shift ;;
    *) die "pack: unknown argument $1" ;;
    esac
  done
  if [ $make = 1 ]; then
    [ -f "$build/CMakeCache.txt" ] ||
      cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DTRIBBLES_VIDEO=OFF >/dev/null
    cmake --build "$build" -j"$(nproc)" --target tribbles image_tool >/dev/null
  fi
  rm -rf "$dest"
  mkdir -p "$dest/bin" "$dest/lib" "$dest/lib-fallback" "$dest/debs"
  cp "$build/tribbles" "$build/image_tool" "$dest/bin/"
  local name path
  ldd "$dest/bin/tribbles" "$dest/bin/image_tool" | awk '$2 == "=>" && $3 ~ /^\// {print $1, $3}' | sort -u |
    while read -r name path; do
      system_lib "$name" && continue
      # The C++ runtime is only used where the target's own is missing or too old.
      case $name in libstdc++.so* | libgcc_s.so*) cp -L "$path" "$dest/lib-fallback/" ;; *) cp -L "$path" "$dest/lib/" ;; esac
    done
  if [ $debs = 1 ]; then # the device tool's recipe for the GL loader packages
    local o='-oAPT::Architecture=amd64 -oAPT::Architectures=amd64 -oDir::State::Lists=/tmp/amd64'
    mkdir -p /tmp/amd64/partial
    # shellcheck disable=SC2086
    apt-get $o update -qq && (cd "$dest/debs" && apt-get $o download libegl1 libglvnd0 libopengl0 libgl1 libglx0 >/dev/null) ||
      die "pack: apt-get could not download the GL loader packages"
  fi
  local kib
  kib=$(du -sk "$dest" | cut -f1)
  echo "gpu_check: packed $dest: $(ls "$dest/lib" | wc -l) libraries, $((kib / 1024)) MiB" \
    "(the device tool carries at most 64 MiB with the working tree)"
  [ "$kib" -lt $((56 * 1024)) ] || die "pack: $dest is over 56 MiB"
}

# --- run ---------------------------------------------------------------------
# Makes the bundle's tribbles runnable: GL loaders, libraries, NVIDIA's EGL vendor file.
prepare_bundle() {
  local bundle=$1
  if ls "$bundle"/debs/*.deb >/dev/null 2>&1; then # the device tool's recipe: into / as root
    [ "$(id -u)" = 0 ] || die "only root can unpack the GL loaders of $bundle/debs into /"
    for f in "$bundle"/debs/*.deb; do dpkg -x "$f" /; done
    ldconfig
  fi
  export LD_LIBRARY_PATH="$bundle/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  if ldd "$bundle/bin/tribbles" 2>&1 | grep -q 'not found'; then
    export LD_LIBRARY_PATH="$LD_LIBRARY_PATH:$bundle/lib-fallback"
  fi
  local d # the driver's own libraries, in case ldconfig does not list them
  for d in /usr/local/nvidia/lib64 /usr/local/nvidia/lib; do
    [ -d $d ] && export LD_LIBRARY_PATH="$LD_LIBRARY_PATH:$d"
  done
  local nvidia=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
  if [ -z "${__EGL_VENDOR_LIBRARY_FILENAMES:-}" ] && [ -f $nvidia ] &&
    ! ls /usr/share/glvnd/egl_vendor.d/*nvidia* >/dev/null 2>&1; then
    export __EGL_VENDOR_LIBRARY_FILENAMES=$nvidia
  fi
  if ldd "$bundle/bin/tribbles" 2>&1 | grep 'not found'; then die "libraries are missing (above)"; fi
}

# A key of a --stats file on one line: a plain value, or a flat object.
json_line() { grep -m1 "\"$1\"" "$2" | sed -e 's/^ *//' -e 's/,$//'; }
json_object() {
  grep -q "\"$1\": {" "$2" || return 1
  sed -n "/\"$1\": {/,/}/p" "$2" | tr -d '\n' | sed -E -e 's/ +/ /g' -e 's/^ //' -e 's/,$//'
  echo
}

# Each golden_test(NAME ARGS...) of tests/golden/CMakeLists.txt through EGL,
# compared with its committed OSMesa golden: one table row each.
golden_frames() {
  local work=$1 min_psnr=$2 name args rc result failed=0
  echo "| golden | EGL against the OSMesa golden |"
  echo "|---|---|"
  while read -r name args; do
    # shellcheck disable=SC2086
    if ! "$tribbles" --headless=egl --no-music $args --screenshot "$work/$name.png" 2>"$work/$name.err"; then
      echo "| $name | failed: $(tail -1 "$work/$name.err") |"
      failed=1
      continue
    fi
    # The golden tests' own tolerance (40 dB, at most 0.1% of pixels off by
    # more than 8/255), or a floor of --min-psnr: outside it a diff is written.
    rc=0
    result=$("$image_tool" compare "tests/golden/$name.png" "$work/$name.png" "$work/$name.diff.png" \
      "${min_psnr:-40}" 0.001 8) || rc=1
    result=$(echo "$result" | head -1 | sed -E 's/ \(need [^)]*\)//g')
    echo "| $name | $result$([ $rc = 0 ] || echo ' **outside the tolerance**') |"
    [ $rc = 0 ] || [ -z "$min_psnr" ] || failed=1
  done < <(sed -nE 's/^golden_test\(([a-z_0-9]+) (.*)\)$/\1 \2/p' tests/golden/CMakeLists.txt)
  return $failed
}

run() {
  local quick=0 bundle="" out=${OUT:-build/gpu_check} min_psnr=""
  while [ $# -gt 0 ]; do
    case $1 in
    --quick) quick=1; shift ;;
    --bundle) bundle=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --min-psnr) min_psnr=$2; shift 2 ;;
    *) die "run: unknown argument $1" ;;
    esac
  done
  [ -n "$bundle" ] || { [ -x .gpu/bin/tribbles ] && bundle=.gpu; } || true
  if [ -n "$bundle" ]; then
    bundle=$(cd "$bundle" && pwd)
    prepare_bundle "$bundle"
    tribbles=$bundle/bin/tribbles image_tool=$bundle/bin/image_tool
  else
    tribbles=$root/build/tribbles image_tool=$root/build/image_tool
  fi
  [ -x "$tribbles" ] || die "no tribbles: run scripts/gpu_check.sh pack first (or build build/)"
  mkdir -p "$out"
  out=$(cd "$out" && pwd)
  local work
  work=$(mktemp -d)
  export TRIBBLES_DATA_DIR=$root TRIBBLES_CACHE_DIR=$work/cache
  local size=1920x1080 frames=16 stats_size=1920x1080 stats_frames=120 bench_limit=330
  [ $quick = 0 ] || { size=64x36 frames=2 stats_size=320x180 stats_frames=10; }
  local start=$SECONDS
  {
    echo "# GPU check, $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo
    echo "- machine: $(nvidia-smi -L 2>/dev/null | head -1 || true)$(command -v nvidia-smi >/dev/null || echo 'no nvidia-smi')"
    echo "- driver: $(nvidia-smi --query-gpu=driver_version --format=csv,noheader 2>/dev/null || echo none)"
    echo "- $("$tribbles" --version | head -1)"
    echo
    echo "## One run: --headless=egl --camera flight --size $stats_size --frames $stats_frames"
    echo
    if "$tribbles" --headless=egl --no-music --camera flight --size $stats_size --frames $stats_frames \
      --stats "$out/stats.json" 2>"$work/stats.err"; then
      for key in renderer platform context gpu_ms_reason; do json_line $key "$out/stats.json" || true; done
      json_object frame_ms "$out/stats.json"
      json_object gpu_ms "$out/stats.json" || json_line gpu_ms "$out/stats.json" # null where not timed
    else
      echo "    failed: $(cat "$work/stats.err")"
    fi
    echo
    echo "## Golden frames through EGL"
    echo
    local golden_rc=0
    golden_frames "$work" "$min_psnr" || golden_rc=1
    echo
    echo "## --bench --headless=egl --size $size --frames $frames (physics and music benches off)"
    echo
    local bench_rc=0
    timeout $bench_limit "$tribbles" --bench --headless=egl --size $size --frames $frames --out "$work/bench" \
      --set bench.physics=0 --set bench.music=0 >"$out/bench.txt" 2>"$work/bench.err" || bench_rc=$?
    if [ $bench_rc = 0 ]; then sed 's/^/    /' "$out/bench.txt"; cp "$work/bench/bench.json" "$work/bench/bench.png" "$out/"
    elif [ $bench_rc = 124 ]; then echo "    cut off after $bench_limit s (fewer --frames next time)"
    else echo "    failed ($bench_rc): $(tail -1 "$work/bench.err")"; fi
    echo
    echo "all of it: $((SECONDS - start)) s"
    [ -z "$min_psnr" ] || [ $golden_rc = 0 ] || echo "GOLDEN FRAMES BELOW ${min_psnr} dB"
    [ $bench_rc = 0 ] || echo "BENCH FAILED"
  } 2>&1 | tee "$out/report.md"
  (cd "$work" && tar -cf "$out/egl_frames.tar" ./*.png 2>/dev/null) || true
  rm -rf "$work"
  ! grep -qE '^(GOLDEN FRAMES BELOW|BENCH FAILED)' "$out/report.md"
}

case ${1:-} in
pack) shift; pack "$@" ;;
run) shift; run "$@" ;;
*) die "usage: scripts/gpu_check.sh pack [--build DIR] [--dest DIR] [--no-debs] | run [--quick] [--bundle DIR] [--out DIR] [--min-psnr DB]" ;;
esac
