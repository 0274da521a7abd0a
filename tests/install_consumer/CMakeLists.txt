# A program using bricklayer as an installed library, built by tests/install/run_consumer.cmake
# against `cmake --install` of the tree only (CMAKE_PREFIX_PATH = that prefix). docs/LIBRARY.md
# shows main.cpp and this file.
cmake_minimum_required(VERSION 3.25)
project(bricklayer_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(bricklayer 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE bricklayer::core)

# Not in the doc: where the installation has the Vulkan backend, a program linking it (its
# export set complete: volk, the embedded SPIR-V); built, not run (it needs no device).
if(TARGET bricklayer::vulkan)
  add_executable(consumer_vulkan vulkan_link.cpp)
  target_link_libraries(consumer_vulkan PRIVATE bricklayer::vulkan)
endif()
