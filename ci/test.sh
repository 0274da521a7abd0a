#!/usr/bin/env bash
# Installs, builds and runs every test with CTest (unit, reference, conformance on lavapipe
# with the Vulkan validation layer). Prints CTest's summary; exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
./ci/install.sh
./ci/build.sh
cd build
ctest --output-on-failure --timeout 1800 -j"$(nproc)" "$@"
