#!/usr/bin/env bash
# Installs ilamesh into a scratch prefix and builds a tiny consumer with find_package(ilamesh).
set -euo pipefail
: "${ILA_SRC:?}" "${ILA_TMP:?}"
rm -rf "$ILA_TMP" && mkdir -p "$ILA_TMP"
build_dir=$(dirname "$ILA")   # the build tree holding the ila binary
if grep -q "^ILA_SANITIZE:BOOL=ON" "$build_dir/CMakeCache.txt"; then
  echo "install_consumer: sanitizer build, the release build runs this test"; exit 0
fi
cmake --install "$build_dir" --prefix "$ILA_TMP/prefix" > "$ILA_TMP/install.log"
cmake -S "$ILA_SRC/tests/consumer" -B "$ILA_TMP/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$ILA_TMP/prefix" > "$ILA_TMP/configure.log"
cmake --build "$ILA_TMP/build" > "$ILA_TMP/build.log"
"$ILA_TMP/build/consumer"
"$ILA_TMP/prefix/bin/ila" --version
echo "install_consumer: ok"
