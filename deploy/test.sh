#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (unit and multi-process integration) with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/build.sh
# Two tests per core: most multi-process tests wait on mission time; the ones that need more CPU
# say so (PROCESSORS in tests/CMakeLists.txt).
ctest --test-dir build -j "$((2 * $(nproc)))" --output-on-failure --timeout 300
