# The `bricklayer` CLI: one file per command (cmd_<name>.cpp), all thin over core/.
file(GLOB BL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bricklayer ${BL_APP_SOURCES})
target_link_libraries(bricklayer PRIVATE bl_core)
bl_target_defaults(bricklayer)
if(BL_WITH_VULKAN)
  target_link_libraries(bricklayer PRIVATE bl_vulkan)
  target_compile_definitions(bricklayer PRIVATE BL_HAVE_VULKAN=1)
endif()
