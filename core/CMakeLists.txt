# core: backend-neutral scene model, CPU reference of every pass, atlas + file formats, diff,
# CPU renderer. No Vulkan or D3D12 headers here. Every .cpp below core/ is part of bl_core.
file(GLOB_RECURSE BL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bl_core STATIC ${BL_CORE_SOURCES})
target_include_directories(bl_core PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(bl_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
bl_target_defaults(bl_core)
