# Unit + reference tests (no GPU): every tests/test_*.cpp. CLI tests run the built binary.
file(GLOB BL_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(NOT TARGET bl_hlsl)  # no shaders in this build: no embedded HLSL to check
  list(REMOVE_ITEM BL_UNIT_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_d3d12_hlsl.cpp)
endif()
# app/orbit_camera.cpp: the viewers' camera, plain math (no window system); app/command_guard.cpp:
# the CLI's last-resort exception handler; app/viewer/edit_{list,history}.cpp, viewer_script.cpp:
# the viewer's edit list, undo and --script, on Scene only (no ImGui).
add_executable(bl_unit_tests ${BL_UNIT_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/app/orbit_camera.cpp
                             ${PROJECT_SOURCE_DIR}/app/command_guard.cpp
                             ${PROJECT_SOURCE_DIR}/app/viewer/edit_list.cpp
                             ${PROJECT_SOURCE_DIR}/app/viewer/edit_history.cpp
                             ${PROJECT_SOURCE_DIR}/app/viewer/viewer_script.cpp)
target_link_libraries(bl_unit_tests PRIVATE bl_core bl_vdb bl_d3d12_layout GTest::gtest_main)
# test_vdb.cpp: the OpenVDB export where this build has it, the one-line refusal where not.
if(BL_HAVE_OPENVDB)
  target_compile_definitions(bl_unit_tests PRIVATE BL_TEST_OPENVDB=1)
  find_program(BL_VDB_PRINT vdb_print)
  if(BL_VDB_PRINT)
    target_compile_definitions(bl_unit_tests PRIVATE BL_VDB_PRINT="${BL_VDB_PRINT}")
  endif()
else()
  target_compile_definitions(bl_unit_tests PRIVATE BL_TEST_OPENVDB=0)
endif()
if(TARGET bl_hlsl)
  target_link_libraries(bl_unit_tests PRIVATE bl_hlsl)  # test_d3d12_hlsl.cpp: the embedded HLSL
  # test_d3d12_hlsl.cpp: which sqrt correction the shaders were built with (shaders/CMakeLists.txt)
  target_compile_definitions(bl_unit_tests PRIVATE BL_TEST_SQRT_MODE=${BL_SQRT_MODE})
endif()
target_compile_definitions(bl_unit_tests PRIVATE
  BL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BL_CLI_PATH="$<TARGET_FILE:bricklayer>")
add_dependencies(bl_unit_tests bricklayer)
bl_target_defaults(bl_unit_tests)
bl_test_target_defaults(bl_unit_tests)
include(GoogleTest)
gtest_discover_tests(bl_unit_tests PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# No SPIR-V module declares a 64-bit float (shaders/check_spirv_fp32.cmake over every module
# bl_shaders embeds), and the check does catch one: fp64_probe.comp.glsl uses a double.
if(TARGET bl_shaders)
  find_program(BL_SPIRV_DIS spirv-dis REQUIRED)
  get_target_property(bl_spv_files bl_shaders BL_SPV_FILES)
  list(JOIN bl_spv_files "|" bl_spv_arg)  # a ; would split the test's command line
  add_test(NAME spirv_no_fp64
           COMMAND ${CMAKE_COMMAND} -DSPIRV_DIS=${BL_SPIRV_DIS} "-DSPV_FILES=${bl_spv_arg}"
                   -P ${PROJECT_SOURCE_DIR}/shaders/check_spirv_fp32.cmake)
  set(bl_probe_spv ${CMAKE_CURRENT_BINARY_DIR}/fp64_probe.spv)
  add_custom_command(OUTPUT ${bl_probe_spv}
    COMMAND ${BL_GLSLANG} -S comp --target-env vulkan1.2 -o ${bl_probe_spv}
            ${CMAKE_CURRENT_SOURCE_DIR}/fp64_probe.comp.glsl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fp64_probe.comp.glsl
    COMMENT "glslang fp64_probe.spv (a module with a double, for the spirv_no_fp64 check)" VERBATIM)
  add_custom_target(bl_fp64_probe ALL DEPENDS ${bl_probe_spv})
  add_test(NAME spirv_no_fp64_catches_a_double
           COMMAND ${CMAKE_COMMAND} -DSPIRV_DIS=${BL_SPIRV_DIS} -DSPV_FILES=${bl_probe_spv}
                   -P ${PROJECT_SOURCE_DIR}/shaders/check_spirv_fp32.cmake)
  # Passes only on the check's own message (the exit code is ignored): a failure for another
  # reason, e.g. spirv-dis missing, does not count.
  set_tests_properties(spirv_no_fp64_catches_a_double PROPERTIES
    PASS_REGULAR_EXPRESSION "modules that declare a 64-bit float:.*fp64_probe\\.spv")
  set_tests_properties(spirv_no_fp64 spirv_no_fp64_catches_a_double PROPERTIES LABELS "unit")
endif()

# The figures README.md and docs/FORMATS.md quote (tests/doc_figures/doc_figures.cpp): the quick
# ones recomputed and compared; `bl_doc_figures --write --root .` rewrites them all.
add_executable(bl_doc_figures doc_figures/doc_figures.cpp)
target_link_libraries(bl_doc_figures PRIVATE bl_core)
bl_target_defaults(bl_doc_figures)
add_test(NAME DocFigures.Quick
         COMMAND bl_doc_figures --check --quick --root ${PROJECT_SOURCE_DIR})
set_tests_properties(DocFigures.Quick PROPERTIES LABELS "docs" TIMEOUT 600)
