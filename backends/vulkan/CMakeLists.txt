# bl_vulkan: the Vulkan construction backend (one file per object kind). volk loads Vulkan at
# run time, so nothing links libvulkan; the headers come from libvulkan-dev.
add_library(bl_volk STATIC ${BL_VOLK_SOURCE})
target_include_directories(bl_volk SYSTEM PUBLIC ${BL_VOLK_INCLUDE_DIR} ${Vulkan_INCLUDE_DIRS})
target_link_libraries(bl_volk PUBLIC ${CMAKE_DL_LIBS})

file(GLOB BL_VULKAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BL_VULKAN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/swapchain.cpp)
add_library(bl_vulkan STATIC ${BL_VULKAN_SOURCES})
target_include_directories(bl_vulkan PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bl_vulkan PUBLIC bl_core bl_volk PRIVATE bl_shaders)
bl_target_defaults(bl_vulkan)

# bl_vulkan_present: window surface + swapchain (GLFW), for the viewer only.
if(BL_WITH_VIEWER)
  add_library(bl_vulkan_present STATIC ${CMAKE_CURRENT_SOURCE_DIR}/swapchain.cpp)
  target_link_libraries(bl_vulkan_present PUBLIC bl_vulkan PkgConfig::GLFW)
  bl_target_defaults(bl_vulkan_present)
endif()
