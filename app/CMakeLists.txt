# The `bricklayer` CLI: one file per command (cmd_<name>.cpp), all thin over core/.
# Only backend_choice.cpp (the backend registry) tests BL_HAVE_*; what a build lacks is chosen
# here by file: app/without/ holds the one-line errors that stand in for the viewer and the
# D3D12 window.
file(GLOB BL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT BL_WITH_D3D12)
  list(FILTER BL_APP_SOURCES EXCLUDE REGEX "/cmd_view_d3d12\\.cpp$")
  list(APPEND BL_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/without/view_d3d12_none.cpp)
endif()
if(NOT BL_WITH_VIEWER)
  list(APPEND BL_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/without/viewer_none.cpp)
endif()
add_executable(bricklayer ${BL_APP_SOURCES})
target_link_libraries(bricklayer PRIVATE bl_core bl_vdb)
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
  # Dear ImGui's GLFW and Vulkan backends, compiled from libimgui-dev's sources (third-party
  # code: our -Werror defaults are not applied). Vulkan functions come through
  # ImGui_ImplVulkan_LoadFunctions (volk loads Vulkan; there are no prototypes to link).
  add_library(bl_imgui_backends STATIC ${BL_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
                                       ${BL_IMGUI_BACKENDS_DIR}/imgui_impl_vulkan.cpp)
  target_include_directories(bl_imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDEDIR}/backends
                                                             ${Vulkan_INCLUDE_DIRS})
  target_compile_definitions(bl_imgui_backends PUBLIC IMGUI_IMPL_VULKAN_NO_PROTOTYPES)
  target_link_libraries(bl_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW)
  target_link_libraries(bricklayer PRIVATE bl_vulkan_present bl_imgui_backends)
  target_compile_definitions(bricklayer PRIVATE BL_HAVE_VIEWER=1)
endif()
