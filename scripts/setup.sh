#!/usr/bin/env bash
# Quick-start command 1: install what is missing (Debian 12 packages), build (Release), and run the
# main job on a bundled example. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
mkdir -p out
# The main job: mesh the bundled plate with a hole, then check it.
./build/ila quad examples/plate-with-hole.geo -o out/plate-with-hole.msh --svg out/plate-with-hole.svg \
  --report out/plate-with-hole.json
./build/ila check out/plate-with-hole.msh
