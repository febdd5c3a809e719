#!/usr/bin/env bash
# Configures and builds the project in ./build (Release, -O3). Extra arguments go to cmake,
# e.g. scripts/build.sh -DAEROEL_NATIVE=ON for -march=native.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j "$jobs"
