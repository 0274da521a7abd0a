#!/usr/bin/env bash
# Installs, builds and runs every test with CTest (unit, reference, conformance on lavapipe
# with the Vulkan validation layer), after cross-compiling the Windows build (bricklayer.exe
# with the D3D12 and Vulkan backends, MinGW-w64; compiled and linked only, about 1.5 minutes
# on 2 cores from scratch). Then two more builds (docs/TESTING.md):
#   build-asan  the unit and CPU tests under ASan + UBSan (GCC, -O1), less the lavapipe CLI
#               ones, the exhaustive sweeps (which the Release build runs) and those that set a
#               ulimit -v (ASan reserves terabytes of address space); then every lavapipe
#               conformance test under ASan + UBSan (Mesa's leaks at exit suppressed);
#   build-fuzz  the libFuzzer targets (clang-14, ASan + UBSan), 30 s each (ctest -L fuzz).
# Prints each CTest summary; exits non-zero on any failure. Arguments go to the first ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
./ci/install.sh
./ci/build.sh
./ci/build-windows.sh
(cd build && ctest --output-on-failure --timeout 1800 -j"$(nproc)" "$@")

./ci/build-asan.sh build-asan
asan_skip='^(CliCompare\.(VulkanAndCpu|JsonLists)|CliEvalKernel\.EveryKernel|CliGpuTiming\.(RenderRuns|BenchRenders|TracePaths)|CliJsonSchema\.|CliRenderAtlas\.'
asan_skip+='|CliReadback\.|CliBench\.|CliGpuMemory\.|CliGpuFault\.|CliMemory\.(BuildBeyond|OtherCommands)'
asan_skip+='|SqrtRn\.EveryFloatWithAPerturbedGuess|SceneJson\.(EditCount|TooManyEdits)'
asan_skip+='|Generate\.DropsEditCounts|Culling\.ExactOnThousandRandomScenes|spirv_)'
(cd build-asan && ctest --output-on-failure --timeout 1800 -j"$(nproc)" -L unit -E "$asan_skip")
# The lavapipe conformance tests under ASan + UBSan too; LeakSanitizer ignores only what Mesa,
# the loader and the validation layer keep at exit (ci/lsan_lavapipe.supp).
(cd build-asan && LSAN_OPTIONS="suppressions=$PWD/../ci/lsan_lavapipe.supp:print_suppressions=0" \
  ctest --output-on-failure --timeout 1800 -j"$(nproc)" -L conformance)

./ci/build-fuzz.sh build-fuzz
(cd build-fuzz && ctest --output-on-failure -j"$(nproc)" -L fuzz)
