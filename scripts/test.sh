#!/usr/bin/env bash
# Installs what is missing (test tools included), builds and runs the tests.
# This is what CI runs (.ci/run). Parts, each timed (README, Reliability):
#   everyday  release build in build/, the whole ctest suite but the labels
#             fuzz and soak
#   fuzz      a bounded libFuzzer run of every target (60 s each; skipped
#             without clang)
#   asan_cli  the demo and its tools built with ASan + UBSan (preset asan,
#             build-asan/), every bad-input and music test (labels cli, music)
#             run under it
# scripts/test.sh --quick: everyday only.
# scripts/test.sh --all: also the whole suite under ASan + UBSan (asan_all)
# and the one-hour soak (soak); over CI's 30 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-ci}
case $mode in ci | --quick | --all) ;; *) echo "usage: scripts/test.sh [--quick | --all]" >&2; exit 2 ;; esac
jobs=$(nproc)
scripts/install-deps.sh --test

part() { # name, function: runs it and says how long it took
  local start=$SECONDS
  echo "== $1"
  "$1"
  echo "== $1: $((SECONDS - start)) s"
}

everyday() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTRIBBLES_BUILD_TESTS=ON -DTRIBBLES_SOAK=ON >/dev/null
  cmake --build build -j"$jobs"
  ctest --test-dir build --output-on-failure -j"$jobs" -LE 'fuzz|soak'
}
fuzz() { ctest --test-dir build --output-on-failure -L fuzz; }
asan_cli() {
  cmake --preset asan >/dev/null
  cmake --build build-asan -j"$jobs" --target tribbles make_bad_music beat_score wav_level image_tool
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -L 'cli|music'
}
asan_all() {
  cmake --build build-asan -j"$jobs"
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE 'fuzz|soak'
}
soak() { ctest --test-dir build --output-on-failure -L soak; }

part everyday
[ "$mode" = --quick ] && exit 0
part fuzz
part asan_cli
[ "$mode" = --all ] || exit 0
part asan_all
part soak
