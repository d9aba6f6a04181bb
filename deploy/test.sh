#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (unit and multi-process integration) with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/build.sh
status=0
# Two tests per core: most multi-process tests wait on mission time; the ones that need more CPU
# say so (PROCESSORS in tests/CMakeLists.txt).
ctest --test-dir build -j "$((2 * $(nproc)))" --output-on-failure --timeout 300 -LE firmware || status=1
# Then the real autopilot firmware, two tests at a time (their RESOURCE_LOCK queues), beside nothing
# else: its SITL vehicles and the multi-process tests, run together, each measure the other's load.
ctest --test-dir build -j "$(nproc)" --output-on-failure --timeout 400 -L firmware || status=1
exit "$status"
