cmake_minimum_required(VERSION 3.25)
project(bricklayer VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(BL_BUILD_TESTS "Build the tests" ON)
option(BL_WITH_VULKAN "Build the Vulkan backend (needs libvulkan-dev, libvulkan-volk-dev, glslang-tools)" ON)

# Our own targets: strict warnings, and no floating-point contraction anywhere. The CPU reference
# must not fuse a*b+c into FMA (GPU results are compared with it bit for bit); never -ffast-math.
function(bl_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -ffp-contract=off -fno-fast-math)
endfunction()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

# Vulkan: headers only (volk loads libvulkan at run time); volk is compiled from its source.
if(BL_WITH_VULKAN)
  find_package(Vulkan REQUIRED)
  find_path(BL_VOLK_INCLUDE_DIR volk.h REQUIRED)
  find_file(BL_VOLK_SOURCE volk.c PATHS ${BL_VOLK_INCLUDE_DIR} NO_DEFAULT_PATH REQUIRED)
endif()

# The viewer (`bricklayer view`): a GLFW window with a Vulkan swapchain; only where GLFW is found.
pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
if(GLFW_FOUND AND BL_WITH_VULKAN)
  option(BL_WITH_VIEWER "Build the viewer (bricklayer view; needs libglfw3-dev)" ON)
else()
  set(BL_WITH_VIEWER OFF CACHE BOOL "Build the viewer (bricklayer view; needs libglfw3-dev)" FORCE)
endif()

add_subdirectory(core)
if(BL_WITH_VULKAN)
  add_subdirectory(shaders)
  add_subdirectory(backends/vulkan)
endif()
add_subdirectory(app)
if(BL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(BL_WITH_VULKAN)
    add_subdirectory(tests/conformance)
  endif()
  if(BL_WITH_VIEWER)
    add_subdirectory(tests/viewer)
  endif()
endif()
