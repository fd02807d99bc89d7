#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) into BUILD_DIR and
# runs each for SECONDS over its seed corpus (tests/fuzz/corpus/<target>),
# writing new corpus entries to BUILD_DIR/corpus. Exits 77 (skipped) when
# clang or its fuzzer runtime is missing.
#   run_fuzzers.sh SOURCE_DIR BUILD_DIR [SECONDS]
set -euo pipefail
src=$1
build=$2
seconds=${3:-60}
command -v clang++ >/dev/null || { echo "clang++ not installed: fuzzing skipped"; exit 77; }
ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1 ||
  { echo "libclang-rt-dev not installed: fuzzing skipped"; exit 77; }
cmake -S "$src" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTRIBBLES_FUZZ=ON -DTRIBBLES_SANITIZE=ON -DTRIBBLES_BUILD_TESTS=OFF >/dev/null
targets=$(sed -n 's/^fuzz_target(\([a-z_]*\).*/\1/p' "$src/tests/fuzz/CMakeLists.txt")
cmake --build "$build" -j"$(nproc)" --target $targets >/dev/null
status=0
for t in $targets; do
  mkdir -p "$build/corpus/$t"
  echo "== $t for ${seconds}s"
  if ! "$build/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$build/$t-" "$build/corpus/$t" "$src/tests/fuzz/corpus/$t" 2>"$build/$t.log"; then
    echo "$t found a problem:"; tail -40 "$build/$t.log"; status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$build/$t.log" | tail -2
  fi
done
exit $status
