# libFuzzer targets (clang only; -DBL_FUZZ=ON, ci/test.sh's fuzz build and ci/fuzz.sh): the scene
# JSON reader and the .brk reader, each with a seed corpus (corpus/<name>/, plus scenes/ for the
# scene reader). Each is a CTest test (label fuzz) that fuzzes for BL_FUZZ_SECONDS and fails on
# any crash, sanitizer report, leak or broken invariant; what it finds is left in
# fuzz-artifacts/ (crash-<sha1>) for `fuzz_<name> fuzz-artifacts/crash-...` to replay.
set(BL_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz test runs (ctest -L fuzz)")
set(bl_fuzz_artifacts ${CMAKE_CURRENT_BINARY_DIR}/fuzz-artifacts/)
file(MAKE_DIRECTORY ${bl_fuzz_artifacts})
foreach(name scene_json atlas_file)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE bl_core)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  bl_target_defaults(fuzz_${name})
  # New inputs go to the first folder (in the build tree); the seeds stay as checked in.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${work})
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(name STREQUAL scene_json)
    list(APPEND seeds ${PROJECT_SOURCE_DIR}/scenes)
  endif()
  add_test(NAME fuzz_${name}
           COMMAND fuzz_${name} -max_total_time=${BL_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${bl_fuzz_artifacts} ${work} ${seeds})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
