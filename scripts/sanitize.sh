#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer: builds ./build-sanitize and runs the unit
# and service labels there (./test.sh runs it after the main suite). Any sanitizer report
# fails the test it happens in (halt_on_error; leaks reported at exit).
#
# The solver library is linked from the main build (./build, which must exist), not
# instrumented: it is numerics behind the api's validation, and compiling it again with the
# sanitizers would cost about eight of CI's thirty minutes. `scripts/sanitize.sh --all`
# instruments it too (and builds it), for a run without that limit. Both halves must agree
# on how Eigen allocates: Eigen stops trusting malloc's alignment under AddressSanitizer,
# so EIGEN_MALLOC_ALREADY_ALIGNED=1 keeps the main build's choice (glibc's malloc and
# ASan's both align to 16 bytes, Eigen's alignment here).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
prebuilt="$PWD/build/solver/libaeroel_solver.a"
# A unity build (each target's sources compiled together): 4.6 minutes here instead of 7.5.
# The solver is not built that way (--all), its files not being written for it.
unity=ON
if [[ "${1:-}" == "--all" ]]; then
  prebuilt=""
  unity=OFF
elif [[ ! -f "$prebuilt" ]]; then
  echo "sanitize.sh: $prebuilt is missing; run scripts/build.sh first (or use --all)" >&2
  exit 2
fi
flags="-O1 -g1 -DNDEBUG -DEIGEN_MALLOC_ALREADY_ALIGNED=1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_UNITY_BUILD=$unity \
      -DCMAKE_CXX_FLAGS_SANITIZE="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="-fsanitize=address,undefined" \
      -DAEROEL_PREBUILT_SOLVER="$prebuilt" >/dev/null
cmake --build build-sanitize -j "$jobs" --target fast_tests
cd build-sanitize
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Tests that measure memory skip the bound (ASan's quarantine holds what was freed).
export AEROEL_SANITIZED=1
# The figure tests run Python alone (matplotlib on files), nothing instrumented: left out.
ctest --output-on-failure -j "$jobs" --timeout 1500 -L 'unit|service' -E '^Plots\.'
