# core: backend-neutral scene model, CPU reference of every pass, atlas + file formats, diff.
# No Vulkan or D3D12 headers here.
add_library(bl_core STATIC
  scene.cpp
  shapes.cpp
  grid.cpp
  parallel.cpp
  build_report.cpp
  reference/count_children.cpp
  reference/build_children.cpp
  reference/cull_edits.cpp
  reference/evaluate_bricks.cpp
  reference/construct.cpp
)
target_include_directories(bl_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bl_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
bl_target_defaults(bl_core)
