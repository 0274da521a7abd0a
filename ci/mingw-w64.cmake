# mingw-w64.cmake — CMake toolchain for the Windows build of bricklayer on Linux (Debian
# g++-mingw-w64-x86-64-posix: the posix-threads variant, so std::thread works). Used by
# ci/build-windows.sh; the result is only compiled and linked here, never run (no Windows, no
# D3D12 device on the CI machine).
# DirectX-Headers come from Debian's directx-headers-dev: only /usr/include/directx and
# /usr/include/dxguids go on the include path (BL_DIRECTX_HEADERS_DIR, see CMakeLists.txt),
# never /usr/include itself — MinGW's own d3d12.h stops at ID3D12Device1 and has no DXR types,
# and /usr/include holds the Linux C library's headers.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(BL_MINGW_TRIPLE x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${BL_MINGW_TRIPLE}-gcc-posix)
set(CMAKE_CXX_COMPILER ${BL_MINGW_TRIPLE}-g++-posix)
set(CMAKE_RC_COMPILER ${BL_MINGW_TRIPLE}-windres)
set(CMAKE_FIND_ROOT_PATH /usr/${BL_MINGW_TRIPLE})
# Programs (glslangValidator, spirv-cross, spirv-opt) run on the build machine; libraries and
# headers only ever come from the MinGW sysroot.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(BL_DIRECTX_HEADERS_DIR /usr/include CACHE PATH "Root of DirectX-Headers' include tree (directx/, dxguids/)")
# A self-contained bricklayer.exe: no libstdc++/libgcc/winpthread DLLs to ship beside it.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")
# pkg-config must not find the Linux host's packages (glfw3, imgui): only the MinGW sysroot's.
set(ENV{PKG_CONFIG_LIBDIR} /usr/${BL_MINGW_TRIPLE}/lib/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")
