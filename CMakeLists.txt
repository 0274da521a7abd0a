cmake_minimum_required(VERSION 3.25)
project(bricklayer VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(BL_BUILD_TESTS "Build the tests" ON)
# Unity builds (CMake batches of a target's sources in one translation unit) for the libraries
# and the CLI: the CI scripts set it (fewer compiler runs on 2 cores); the tests stay one file a
# translation unit (bl_test_target_defaults).
option(BL_UNITY_BUILD "unity builds for the libraries and the CLI (ci/build*.sh)" OFF)
if(BL_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 12)
endif()
if(WIN32)
  set(bl_vulkan_default OFF)  # the Windows build (ci/build-windows.sh, ci/windows.yml) is D3D12's
else()
  set(bl_vulkan_default ON)
endif()
option(BL_WITH_VULKAN "Build the Vulkan backend (needs libvulkan-dev, libvulkan-volk-dev, glslang-tools)" ${bl_vulkan_default})
option(BL_WITH_D3D12 "Build the D3D12 backend (Windows only: MSVC, or MinGW-w64 with ci/mingw-w64.cmake)" ${WIN32})
if(BL_WITH_D3D12 AND NOT WIN32)
  message(FATAL_ERROR "BL_WITH_D3D12 needs a Windows target (MSVC, or -DCMAKE_TOOLCHAIN_FILE=ci/mingw-w64.cmake)")
endif()
# DirectX-Headers: the root holding directx/ and dxguids/ (Debian: /usr/include, but only those
# two folders go on the include path). Empty: the Windows SDK's own headers (MSVC).
set(BL_DIRECTX_HEADERS_DIR "" CACHE PATH "Root of DirectX-Headers' include tree (directx/, dxguids/)")

# bl_export_dependency(): packages the installed CMake package looks for (cmake/bl_install.cmake).
include(cmake/bl_package.cmake)

# Our own targets: strict warnings, and no floating-point contraction anywhere. The CPU reference
# must not fuse a*b+c into FMA (GPU results are compared with it bit for bit); never -ffast-math.
function(bl_target_defaults target)
  if(MSVC)
    # /fp:precise never contracts a*b+c (VS 2022 only does with /fp:contract).
    target_compile_options(${target} PRIVATE /W3 /WX /fp:precise /utf-8)
  else()
    target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -ffp-contract=off -fno-fast-math)
  endif()
endfunction()

# A test executable: one translation unit per test file (test files keep their own helpers in
# anonymous namespaces, so no unity batches).
function(bl_test_target_defaults target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD OFF)
endfunction()

# A D3D12 target's DirectX-Headers (Debian directx-headers-dev, BL_DIRECTX_HEADERS_DIR): directx/
# and dxguids/, never all of /usr/include (MinGW's own d3d12.h is older and has no DXR types).
# Nothing without the variable (MSVC: the Windows SDK's headers).
function(bl_use_directx_headers target)
  if(BL_DIRECTX_HEADERS_DIR)
    target_include_directories(${target} SYSTEM PRIVATE ${BL_DIRECTX_HEADERS_DIR}/directx
                                                        ${BL_DIRECTX_HEADERS_DIR}/dxguids)
    target_compile_definitions(${target} PRIVATE BL_USE_DXGUIDS=1)
  endif()
endfunction()

# Sanitizers on every target (ci/test.sh's second build: -DBL_SANITIZE=address,undefined). Any
# report is fatal (-fno-sanitize-recover), so a test that trips one fails.
set(BL_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
if(BL_SANITIZE)
  add_compile_options(-fsanitize=${BL_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${BL_SANITIZE})
endif()
# libFuzzer targets (tests/fuzz): every target gets the coverage instrumentation they need.
option(BL_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; use with BL_SANITIZE)" OFF)
if(BL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BL_FUZZ needs clang (CXX=clang++-14): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(WIN32)
  find_package(PkgConfig)  # only for the viewer's GLFW / Dear ImGui, which Windows builds lack
else()
  find_package(PkgConfig REQUIRED)
endif()
find_package(Threads REQUIRED)
bl_export_dependency(Threads)
if(BL_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
# Header-only dependencies. Cross-compiling (ci/build-windows.sh), BL_CROSS_HEADERS_DIR is a
# folder holding just nlohmann/, CLI/, glm/ and stb/ (and vulkan/, vk_video/, volk.h, volk.c for
# the Vulkan backend: links to the host's copies), so that the host's /usr/include, with its Linux C
# library headers, never reaches the MinGW compiler.
if(CMAKE_CROSSCOMPILING AND BL_CROSS_HEADERS_DIR)
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  set_target_properties(nlohmann_json::nlohmann_json PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES ${BL_CROSS_HEADERS_DIR})
  add_library(glm::glm INTERFACE IMPORTED)  # glm/ (shaders/shared/bl_glm.h configures it)
  set_target_properties(glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${BL_CROSS_HEADERS_DIR})
  set(STB_INCLUDE_DIR ${BL_CROSS_HEADERS_DIR}/stb)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)  # the CLI's parser: BL_CROSS_HEADERS_DIR/CLI
  set_target_properties(CLI11::CLI11 PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${BL_CROSS_HEADERS_DIR})
else()
  find_package(CLI11 CONFIG REQUIRED)  # the CLI's parser (Debian: libcli11-dev; vcpkg: cli11)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(glm CONFIG REQUIRED)  # header-only; included through shaders/shared/bl_glm.h only
  bl_export_dependency(glm CONFIG)  # bl_core links glm::glm PUBLIC
  find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
endif()
bl_export_dependency(nlohmann_json 3)  # bl_core links it PUBLIC

# Vulkan: headers only (volk loads libvulkan at run time); volk is compiled from its source.
if(BL_WITH_VULKAN AND CMAKE_CROSSCOMPILING AND BL_CROSS_HEADERS_DIR)
  # Cross-compiling with Vulkan too (ci/build-windows.sh): the headers and volk come from the
  # cross-headers folder (links to vulkan/, vk_video/, volk.h, volk.c); nothing links libvulkan.
  set(Vulkan_INCLUDE_DIRS ${BL_CROSS_HEADERS_DIR})
  set(BL_VOLK_INCLUDE_DIR ${BL_CROSS_HEADERS_DIR})
  set(BL_VOLK_SOURCE ${BL_CROSS_HEADERS_DIR}/volk.c)
elseif(BL_WITH_VULKAN)
  find_package(Vulkan REQUIRED)
  find_path(BL_VOLK_INCLUDE_DIR volk.h REQUIRED)
  find_file(BL_VOLK_SOURCE volk.c PATHS ${BL_VOLK_INCLUDE_DIR} NO_DEFAULT_PATH REQUIRED)
endif()

# The viewer (`bricklayer view`): a GLFW window with a Vulkan swapchain and a Dear ImGui panel;
# only where GLFW and Dear ImGui (Debian libimgui-dev, whose GLFW and Vulkan backends ship as
# sources under BL_IMGUI_BACKENDS_DIR) are found.
if(PKG_CONFIG_FOUND)
  pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
endif()
find_path(BL_IMGUI_BACKENDS_DIR imgui_impl_vulkan.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH)
# MSVC: GLFW and Dear ImGui (with its glfw and dx12 bindings) from vcpkg, the D3D12 window
# presenter only (ci/windows.yml; untried). BL_VIEWER_VULKAN / BL_VIEWER_D3D12: which window
# presenters the viewer gets.
if(MSVC AND BL_WITH_D3D12)
  find_package(glfw3 CONFIG QUIET)
  find_package(imgui CONFIG QUIET)
endif()
set(BL_VIEWER_VULKAN OFF)
set(BL_VIEWER_D3D12 OFF)
if(GLFW_FOUND AND IMGUI_FOUND AND BL_IMGUI_BACKENDS_DIR AND BL_WITH_VULKAN)
  option(BL_WITH_VIEWER "Build the viewer (bricklayer view; needs libglfw3-dev, libimgui-dev)" ON)
  set(BL_VIEWER_VULKAN ${BL_WITH_VIEWER})
elseif(MSVC AND BL_WITH_D3D12 AND glfw3_FOUND AND imgui_FOUND)
  option(BL_WITH_VIEWER "Build the viewer (bricklayer view; GLFW and imgui from vcpkg)" ON)
  set(BL_VIEWER_D3D12 ${BL_WITH_VIEWER})
else()
  set(BL_WITH_VIEWER OFF CACHE BOOL
      "Build the viewer (bricklayer view; needs libglfw3-dev, libimgui-dev)" FORCE)
endif()

add_subdirectory(core)
if(BL_WITH_VULKAN OR BL_WITH_D3D12)
  add_subdirectory(shaders)
endif()
if(BL_WITH_VULKAN)
  add_subdirectory(backends/vulkan)
endif()
add_subdirectory(backends/d3d12)  # bl_d3d12_layout everywhere; bl_d3d12 with BL_WITH_D3D12
add_subdirectory(app)
if(BL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(BL_WITH_VULKAN)
    add_subdirectory(tests/conformance)
  endif()
  if(BL_VIEWER_VULKAN)  # under Xvfb: Linux only
    add_subdirectory(tests/viewer)
  endif()
endif()
if(BL_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
# D3D12 compute conformance on WARP through `bricklayer compare` (tests/d3d12; Windows, no
# GoogleTest needed, so it also works with BL_BUILD_TESTS=OFF as in ci/windows.yml).
option(BL_D3D12_CONFORMANCE "ctest: bricklayer compare --backends d3d12,cpu on WARP (Windows)" OFF)
if(BL_D3D12_CONFORMANCE)
  if(NOT BL_WITH_D3D12)
    message(FATAL_ERROR "BL_D3D12_CONFORMANCE needs BL_WITH_D3D12 (a Windows build)")
  endif()
  enable_testing()
  add_subdirectory(tests/d3d12)
endif()

# cmake --install: the CLI, the libraries, their headers and the CMake package (docs/LIBRARY.md),
# and the test that builds a program against them (tests/install). Last: every target exists.
include(cmake/bl_install.cmake)
