#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main program. Until the aeroeld daemon
# exists (service issue), that is the command line on the preset `free-chain`.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh
scripts/build.sh
./build/server/aeroel run --preset free-chain --out out/free-chain "$@"
