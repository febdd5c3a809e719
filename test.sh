#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test label (unit, verification,
# validation, service, benchmark, cluster: a local Slurm the tests start and stop); then
# the unit and service labels again in the
# AddressSanitizer + UndefinedBehaviorSanitizer build (scripts/sanitize.sh). Exit status
# is the first failing ctest's.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh
scripts/build.sh
cd build
jobs=$(nproc 2>/dev/null || echo 2)
ctest --output-on-failure -j "$jobs" --timeout 1500
cd ..
scripts/sanitize.sh
