#!/usr/bin/env bash
# Configures and builds the libFuzzer targets (tests/fuzz: fuzz_scene_json, fuzz_atlas_file) with
# clang-14, ASan and UBSan into the folder given (default ./build-fuzz): the CPU parts only, no
# Vulkan, no GoogleTest. Quiet unless something fails. Used by ci/test.sh and ci/fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build-fuzz}
jobs=${BL_JOBS:-2}
mkdir -p "$build_dir"
log="$build_dir/build.log"
if ! CC=clang-14 CXX=clang++-14 cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g" -DBL_WITH_VULKAN=OFF -DBL_BUILD_TESTS=OFF \
      -DBL_FUZZ=ON -DBL_SANITIZE=address,undefined -DBL_UNITY_BUILD=ON >"$log" 2>&1; then
  cat "$log"; echo "build-fuzz.sh: cmake configure failed" >&2; exit 1
fi
if ! cmake --build "$build_dir" --target fuzz_scene_json fuzz_atlas_file -- -j"$jobs" >>"$log" 2>&1; then
  grep -E "error|FAILED" "$log" | head -50; echo "build-fuzz.sh: build failed (full log: $log)" >&2; exit 1
fi
