# Conformance: the Vulkan backend against the CPU reference (byte-identical atlases), with the
# validation layer on; any validation error fails the test. On CI lavapipe is always present:
# a missing Vulkan device is a failure, never a skip.
file(GLOB BL_CONFORMANCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bl_conformance_tests ${BL_CONFORMANCE_SOURCES})
target_link_libraries(bl_conformance_tests PRIVATE bl_vulkan bl_shaders bl_core GTest::gtest)
bl_target_defaults(bl_conformance_tests)
bl_test_target_defaults(bl_conformance_tests)
include(GoogleTest)
gtest_discover_tests(bl_conformance_tests PROPERTIES LABELS "conformance" DISCOVERY_TIMEOUT 60)
# test_render.cpp reads the bundled scenes.
target_compile_definitions(bl_conformance_tests PRIVATE BL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BL_TEST_SQRT_MODE=${BL_SQRT_MODE})  # test_sqrt_check.cpp: what the shaders were built with
