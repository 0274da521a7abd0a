#!/usr/bin/env bash
# Installs, builds and runs every test with CTest (unit, reference, conformance on lavapipe
# with the Vulkan validation layer), after cross-compiling the Windows build (bricklayer.exe
# with the D3D12 and Vulkan backends, MinGW-w64; compiled and linked only, about 1.5 minutes
# on 2 cores from scratch). Prints CTest's summary; exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
./ci/install.sh
./ci/build.sh
./ci/build-windows.sh
cd build
ctest --output-on-failure --timeout 1800 -j"$(nproc)" "$@"
