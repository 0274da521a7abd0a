# The `bricklayer` CLI: one file per command (cmd_<name>.cpp), all thin over core/.
# Only backend_choice.cpp (the backend registry) tests BL_HAVE_*; a build without the viewer
# compiles app/without/viewer_none.cpp (its one-line error) instead of app/viewer/.
file(GLOB BL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT BL_WITH_VIEWER)
  list(APPEND BL_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/without/viewer_none.cpp)
endif()
add_executable(bricklayer ${BL_APP_SOURCES})
target_link_libraries(bricklayer PRIVATE bl_core bl_vdb CLI11::CLI11)

# `bricklayer --version`: the project version and the git revision of the source at configure
# time (`git describe --always --dirty`; "unknown" outside a git checkout or without git).
# Re-run CMake to refresh the revision after a commit.
set(BL_GIT_REVISION unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE BL_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE BL_GIT_RESULT ERROR_QUIET)
  if(BL_GIT_RESULT EQUAL 0 AND BL_GIT_DESCRIBE)
    set(BL_GIT_REVISION ${BL_GIT_DESCRIBE})
  endif()
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h @ONLY)
target_include_directories(bricklayer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
bl_target_defaults(bricklayer)
if(MSVC)
  target_include_directories(bricklayer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/msvc_compat)  # isatty
endif()
if(BL_WITH_VULKAN)
  target_link_libraries(bricklayer PRIVATE bl_vulkan)
  target_compile_definitions(bricklayer PRIVATE BL_HAVE_VULKAN=1)
endif()
if(BL_WITH_D3D12)
  target_link_libraries(bricklayer PRIVATE bl_d3d12)
  target_compile_definitions(bricklayer PRIVATE BL_HAVE_D3D12=1)
endif()
if(BL_WITH_VIEWER)
  file(GLOB BL_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
  target_sources(bricklayer PRIVATE ${BL_VIEWER_SOURCES})
  target_compile_definitions(bricklayer PRIVATE BL_HAVE_VIEWER=1)
  if(BL_VIEWER_VULKAN)
    target_link_libraries(bricklayer PRIVATE bl_vulkan_present)
    target_compile_definitions(bricklayer PRIVATE BL_HAVE_VULKAN_PRESENTER=1)
  endif()
  if(BL_VIEWER_D3D12)
    target_link_libraries(bricklayer PRIVATE bl_d3d12_present)
    target_compile_definitions(bricklayer PRIVATE BL_HAVE_D3D12_PRESENTER=1)
  endif()
endif()

# The MinGW check build (ci/build-windows.sh): the viewer with the D3D12 window presenter,
# compiled against Debian's GLFW and Dear ImGui headers and never linked (Debian has no GLFW or
# Dear ImGui for Windows; the MSVC build, with GLFW from vcpkg, is what would link it).
if(CMAKE_CROSSCOMPILING AND BL_WITH_D3D12 AND BL_CROSS_HEADERS_DIR
   AND EXISTS ${BL_CROSS_HEADERS_DIR}/GLFW AND EXISTS ${BL_CROSS_HEADERS_DIR}/imgui)
  file(GLOB BL_VIEWER_CHECK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
  add_library(bl_viewer_check OBJECT ${BL_VIEWER_CHECK_SOURCES}
              ${CMAKE_CURRENT_SOURCE_DIR}/backend_choice.cpp
              ${PROJECT_SOURCE_DIR}/backends/d3d12/ui_pass.cpp
              ${PROJECT_SOURCE_DIR}/backends/d3d12/window_presenter.cpp)
  target_include_directories(bl_viewer_check SYSTEM PRIVATE ${BL_CROSS_HEADERS_DIR}/imgui
                                                            ${BL_CROSS_HEADERS_DIR}/imgui/backends)
  target_compile_definitions(bl_viewer_check PRIVATE BL_HAVE_VIEWER=1 BL_HAVE_D3D12=1
                                                     BL_HAVE_D3D12_PRESENTER=1 BL_HAVE_VULKAN=1)
  bl_use_directx_headers(bl_viewer_check)
  target_link_libraries(bl_viewer_check PRIVATE bl_d3d12 bl_core)
  bl_target_defaults(bl_viewer_check)
endif()
