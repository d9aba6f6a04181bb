#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (unit and multi-process integration) with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/build.sh
ctest --test-dir build -j2 --output-on-failure --timeout 300
