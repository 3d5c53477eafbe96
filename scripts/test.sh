#!/usr/bin/env bash
# Quick-start command 2: build and run the whole test suite (the command .ci/run calls).
#   scripts/test.sh            Release build with warnings as errors, all tests
#   ILA_SANITIZE=1 scripts/test.sh   also an ASan + UBSan build of the tests
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-deps.sh
jobs=$(nproc)
cmake -S . -B build-test -G Ninja -DCMAKE_BUILD_TYPE=Release -DILA_WERROR=ON
cmake --build build-test -j"$jobs"
ctest --test-dir build-test --output-on-failure -j"$jobs" --no-tests=error
if [ "${ILA_SANITIZE:-0}" = 1 ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DILA_WERROR=ON \
        -DILA_SANITIZE=ON -DILA_BUILD_BENCH=OFF
  cmake --build build-asan -j"$jobs"
  # (No label filter by default: `-L .*` matches only tests that have a label, i.e. none.)
  labels=()
  [ -n "${ILA_ASAN_LABEL:-}" ] && labels=(-L "$ILA_ASAN_LABEL")
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" --no-tests=error "${labels[@]}"
fi
