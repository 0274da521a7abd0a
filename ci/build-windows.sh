#!/usr/bin/env bash
# Cross-compiles bricklayer.exe for Windows (x86_64: the D3D12 and the Vulkan backend, no viewer) with
# Debian's MinGW-w64 into ./build-win (BL_WIN_BUILD_DIR overrides: relative or absolute). The
# result is compiled and linked only: nothing here can run it (no Windows, no D3D12 device).
# Quiet unless something fails; prints the errors and exits non-zero then.
#
#   1. the SPIR-V post-processing tool (shaders/spirv_no_contraction.cpp) is built with the
#      host compiler, because the cross build runs it on this machine;
#   2. a folder of links to the host's header-only dependencies (nlohmann/, CLI/, glm/, stb/, the
#      Vulkan headers and volk's source: volk loads vulkan-1.dll at run time, nothing links it) stands
#      in for /usr/include, which must never reach the MinGW compiler (Linux C library headers);
#   3. CMake configures with ci/mingw-w64.cmake (DirectX-Headers from directx-headers-dev) and
#      builds bricklayer.exe, linked -static; the D3D12 conformance tests (tests/d3d12) are
#      registered and listed, not run; the viewer with its D3D12 window presenter is compiled
#      against Debian's GLFW and Dear ImGui headers (bl_viewer_check), not linked.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BL_WIN_BUILD_DIR:-build-win}
# Absolute from here on (CMake is given absolute paths); BL_WIN_BUILD_DIR may be relative to the
# checkout or absolute.
[[ "$build_dir" = /* ]] || build_dir=$PWD/$build_dir
jobs=${BL_JOBS:-2}
mkdir -p "$build_dir/host" "$build_dir/cross-headers"
log="$build_dir/build.log"
: >"$log"

fail() { echo "build-windows.sh: $1 (full log: $log)" >&2; exit 1; }

for tool in x86_64-w64-mingw32-g++-posix glslangValidator spirv-cross spirv-opt; do
  command -v "$tool" >/dev/null || fail "$tool not found (ci/install.sh installs it)"
done
[ -f /usr/include/directx/d3d12.h ] || fail "/usr/include/directx/d3d12.h not found (directx-headers-dev)"

host_tool="$build_dir/host/bl_spirv_no_contraction"
if [ ! -x "$host_tool" ] || [ shaders/spirv_no_contraction.cpp -nt "$host_tool" ]; then
  if ! g++ -std=c++20 -O2 -Wall -Wextra -Werror -o "$host_tool" shaders/spirv_no_contraction.cpp >>"$log" 2>&1; then
    cat "$log"; fail "host build of spirv_no_contraction failed"
  fi
fi

for dep in nlohmann CLI glm stb vulkan vk_video volk.h volk.c GLFW imgui; do
  [ -e "/usr/include/$dep" ] || fail "/usr/include/$dep not found (ci/install.sh installs it)"
  ln -sfn "/usr/include/$dep" "$build_dir/cross-headers/$dep"
done

if ! cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_TOOLCHAIN_FILE="$PWD/ci/mingw-w64.cmake" \
      -DBL_WITH_VULKAN=ON -DBL_BUILD_TESTS=OFF -DBL_D3D12_CONFORMANCE=ON \
      -DBL_CROSS_HEADERS_DIR="$build_dir/cross-headers" \
      -DBL_HOST_SPIRV_NO_CONTRACTION="$host_tool" >>"$log" 2>&1; then
  cat "$log"; fail "cmake configure failed"
fi
if ! cmake --build "$build_dir" --target bricklayer bl_viewer_check -- -j"$jobs" >>"$log" 2>&1; then
  grep -E "error|Error|FAILED|undefined reference" "$log" | head -60
  fail "cross build failed"
fi
[ -f "$build_dir/app/bricklayer.exe" ] || fail "no $build_dir/app/bricklayer.exe after the build"
# The D3D12 conformance tests (tests/d3d12, run on WARP by ci/windows.yml) are only registered
# here, never run: check that CTest sees them.
tests=$(cd "$build_dir" && ctest -N -L d3d12 | sed -n 's/^Total Tests: //p')
[ "${tests:-0}" -ge 15 ] || fail "ctest -N -L d3d12 lists ${tests:-no} tests, expected 15 (tests/d3d12)"
