#!/usr/bin/env bash
# Configures and builds cinefleet into build/ (executables in build/bin/). Extra arguments are build targets.
set -euo pipefail
cd "$(dirname "$0")/.."
"$PWD/deploy/install-deps.sh"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo > build.configure.log 2>&1 || { cat build.configure.log; exit 1; }
rm -f build.configure.log
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build -j2 "${targets[@]}"
