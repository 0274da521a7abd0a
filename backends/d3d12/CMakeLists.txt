# bl_d3d12_layout: the backend's translations with no D3D12 header (layout.h: root and command
# signatures, resource states, the atlas readback layout, the adapter choice), built everywhere
# so the Linux unit tests check it.
set(BL_D3D12_LAYOUT_SOURCES adapter_choice.cpp readback_layout.cpp root_layout.cpp state_plan.cpp
    trace_choice.cpp)
list(TRANSFORM BL_D3D12_LAYOUT_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(bl_d3d12_layout STATIC ${BL_D3D12_LAYOUT_SOURCES})
target_include_directories(bl_d3d12_layout PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bl_d3d12_layout PUBLIC bl_core)
bl_target_defaults(bl_d3d12_layout)

# bl_d3d12: the D3D12 construction backend, Windows only (MSVC, or MinGW-w64 with
# ci/mingw-w64.cmake). HLSL from shaders/ is embedded (bl_hlsl) and compiled to DXIL at run
# time by dxcompiler.dll (dxc.cpp).
if(BL_WITH_D3D12)
  set(BL_D3D12_SOURCES accel.cpp adapter.cpp buffer.cpp commands.cpp construction.cpp d3d12_backend.cpp
      debug.cpp device.cpp dxc.cpp image.cpp pipeline.cpp render.cpp swapchain.cpp)
  list(TRANSFORM BL_D3D12_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  add_library(bl_d3d12 STATIC ${BL_D3D12_SOURCES})
  target_link_libraries(bl_d3d12 PUBLIC bl_d3d12_layout bl_core PRIVATE bl_hlsl d3d12 dxgi ole32)
  bl_use_directx_headers(bl_d3d12)
  bl_target_defaults(bl_d3d12)
endif()

# bl_d3d12_present: the viewer's D3D12 window presenter (window_presenter.h: DXGI swapchain on
# the GLFW window, Dear ImGui's DX12 renderer in ui_pass.h). MSVC with GLFW and imgui from
# vcpkg only (ci/windows.yml; untried); the MinGW build compiles these files without linking
# (app/CMakeLists.txt: bl_viewer_check).
if(BL_VIEWER_D3D12)
  add_library(bl_d3d12_present STATIC ${CMAKE_CURRENT_SOURCE_DIR}/ui_pass.cpp
                                      ${CMAKE_CURRENT_SOURCE_DIR}/window_presenter.cpp)
  target_link_libraries(bl_d3d12_present PUBLIC bl_d3d12 glfw imgui::imgui)
  bl_use_directx_headers(bl_d3d12_present)
  bl_target_defaults(bl_d3d12_present)
endif()
