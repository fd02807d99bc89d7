#!/usr/bin/env bash
# Installs what is missing, builds a release build into build/ and starts the
# demo. Arguments go to tribbles (try --help, or --headless without a display).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTRIBBLES_BUILD_TESTS=OFF >/dev/null
cmake --build build -j"$(nproc)"
exec ./build/tribbles "$@"
