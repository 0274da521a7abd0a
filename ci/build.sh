#!/usr/bin/env bash
# Configures and builds bricklayer (Release) into ./build. Quiet unless something fails.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BL_BUILD_DIR:-build}
mkdir -p "$build_dir"
log="$build_dir/build.log"
if ! cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBL_REQUIRE_OPENVDB=ON -DBL_UNITY_BUILD=ON >"$log" 2>&1; then
  cat "$log"; echo "build.sh: cmake configure failed" >&2; exit 1
fi
if ! cmake --build "$build_dir" -- -j"$(nproc)" >>"$log" 2>&1; then
  grep -E "error|FAILED" "$log" | head -50; echo "build.sh: build failed (full log: $log)" >&2; exit 1
fi
