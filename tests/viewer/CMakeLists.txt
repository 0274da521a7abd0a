# Viewer smoke test: `bricklayer view` in an Xvfb window on the Vulkan device (lavapipe on CI),
# validation on; its screenshot is compared with `bricklayer render --backend vulkan`. One
# process (it owns one Xvfb server); a missing Xvfb or device is a failure, never a skip.
add_executable(bl_viewer_tests test_viewer.cpp)
target_link_libraries(bl_viewer_tests PRIVATE GTest::gtest)
target_include_directories(bl_viewer_tests SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_compile_definitions(bl_viewer_tests PRIVATE
  BL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BL_CLI_PATH="$<TARGET_FILE:bricklayer>"
  BL_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(bl_viewer_tests bricklayer)
bl_target_defaults(bl_viewer_tests)
add_test(NAME viewer COMMAND bl_viewer_tests)
set_tests_properties(viewer PROPERTIES LABELS "viewer" TIMEOUT 600)
