# Unit + reference tests (no GPU): every tests/test_*.cpp. CLI tests run the built binary.
file(GLOB BL_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(NOT TARGET bl_hlsl)  # no shaders in this build: no embedded HLSL to check
  list(REMOVE_ITEM BL_UNIT_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_d3d12_hlsl.cpp)
endif()
# app/orbit_camera.cpp: the viewers' camera, plain math (no window system).
add_executable(bl_unit_tests ${BL_UNIT_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/app/orbit_camera.cpp)
target_link_libraries(bl_unit_tests PRIVATE bl_core bl_d3d12_layout GTest::gtest_main)
if(TARGET bl_hlsl)
  target_link_libraries(bl_unit_tests PRIVATE bl_hlsl)  # test_d3d12_hlsl.cpp: the embedded HLSL
endif()
target_compile_definitions(bl_unit_tests PRIVATE
  BL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BL_CLI_PATH="$<TARGET_FILE:bricklayer>")
add_dependencies(bl_unit_tests bricklayer)
bl_target_defaults(bl_unit_tests)
include(GoogleTest)
gtest_discover_tests(bl_unit_tests PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
