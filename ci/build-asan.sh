#!/usr/bin/env bash
# Configures and builds the unit tests (and the bricklayer CLI they run) and the lavapipe
# conformance tests with GCC, ASan and UBSan into the folder given (default ./build-asan): -O1
# -g1, every sanitizer report fatal, no viewer. Quiet unless something fails. Used by ci/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build-asan}
jobs=${BL_JOBS:-$(nproc)}
mkdir -p "$build_dir"
log="$build_dir/build.log"
if ! cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1" -DCMAKE_C_FLAGS_RELEASE="-O1 -g1" \
      -DBL_SANITIZE=address,undefined -DBL_WITH_VIEWER=OFF -DBL_UNITY_BUILD=ON >"$log" 2>&1; then
  cat "$log"; echo "build-asan.sh: cmake configure failed" >&2; exit 1
fi
if ! cmake --build "$build_dir" --target bl_unit_tests bl_conformance_tests -- -j"$jobs" >>"$log" 2>&1; then
  grep -E "error|FAILED" "$log" | head -50; echo "build-asan.sh: build failed (full log: $log)" >&2; exit 1
fi
