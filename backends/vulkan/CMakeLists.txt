# bl_vulkan: the Vulkan construction backend (one file per object kind). volk loads Vulkan at
# run time, so nothing links libvulkan; the headers come from libvulkan-dev.
add_library(bl_volk STATIC ${BL_VOLK_SOURCE})
target_include_directories(bl_volk SYSTEM PUBLIC ${BL_VOLK_INCLUDE_DIR} ${Vulkan_INCLUDE_DIRS})
target_link_libraries(bl_volk PUBLIC ${CMAKE_DL_LIBS})

file(GLOB BL_VULKAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BL_VULKAN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/swapchain.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/ui_pass.cpp ${CMAKE_CURRENT_SOURCE_DIR}/window_presenter.cpp)
add_library(bl_vulkan STATIC ${BL_VULKAN_SOURCES})
target_include_directories(bl_vulkan PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bl_vulkan PUBLIC bl_core bl_volk PRIVATE bl_shaders)
bl_target_defaults(bl_vulkan)

# bl_vulkan_present: the viewer's window presenter (window_presenter.h): surface + swapchain
# (GLFW) and the Dear ImGui renderer (ui_pass.h), for the viewer only.
if(BL_VIEWER_VULKAN)
  # Dear ImGui's GLFW and Vulkan backends, compiled from libimgui-dev's sources (third-party
  # code: our -Werror defaults are not applied). Vulkan functions come through
  # ImGui_ImplVulkan_LoadFunctions (volk loads Vulkan; there are no prototypes to link).
  add_library(bl_imgui_backends STATIC ${BL_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
                                       ${BL_IMGUI_BACKENDS_DIR}/imgui_impl_vulkan.cpp)
  target_include_directories(bl_imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDEDIR}/backends
                                                             ${Vulkan_INCLUDE_DIRS})
  target_compile_definitions(bl_imgui_backends PUBLIC IMGUI_IMPL_VULKAN_NO_PROTOTYPES)
  target_link_libraries(bl_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW)
  add_library(bl_vulkan_present STATIC ${CMAKE_CURRENT_SOURCE_DIR}/swapchain.cpp
                                       ${CMAKE_CURRENT_SOURCE_DIR}/ui_pass.cpp
                                       ${CMAKE_CURRENT_SOURCE_DIR}/window_presenter.cpp)
  target_link_libraries(bl_vulkan_present PUBLIC bl_vulkan PkgConfig::GLFW bl_imgui_backends)
  bl_target_defaults(bl_vulkan_present)
endif()
