#!/usr/bin/env bash
# Installs what is missing (test tools included), builds and runs every test.
# This is what CI runs (.ci/run). Four parts, each timed (README, Reliability):
#   1. everyday: release build in build/, the whole ctest suite but the
#      labels fuzz and soak
#   2. fuzz: a bounded libFuzzer run of every target (60 s each; skipped
#      without clang)
#   3. asan: the same suite built with ASan + UBSan (preset asan, build-asan/)
#   4. soak: one simulated hour headless (tribbles-soak)
# scripts/test.sh --quick runs part 1 only.
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
[ "${1:-}" = "--quick" ] && quick=1
jobs=$(nproc)
scripts/install-deps.sh --test

part() { # name, command...: runs it and says how long it took
  local name=$1 start=$SECONDS
  shift
  echo "== $name"
  "$@"
  echo "== $name: $((SECONDS - start)) s"
}

everyday() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTRIBBLES_BUILD_TESTS=ON -DTRIBBLES_SOAK=ON >/dev/null
  cmake --build build -j"$jobs"
  ctest --test-dir build --output-on-failure -j"$jobs" -LE 'fuzz|soak'
}
fuzz() { ctest --test-dir build --output-on-failure -L fuzz; }
asan() {
  cmake --preset asan -DTRIBBLES_BUILD_TESTS=ON >/dev/null
  cmake --build build-asan -j"$jobs"
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE 'fuzz|soak'
}
soak() { ctest --test-dir build --output-on-failure -L soak; }

part everyday everyday
[ $quick = 1 ] && exit 0
part fuzz fuzz
part asan asan
part soak soak
