# The installed library (cmake/bl_install.cmake, docs/LIBRARY.md), from the outside.
#
# install_consumer (label install; ci/test.sh's Release build runs it, as every test there):
# installs this build tree into tests/install/work/prefix, runs the installed CLI, builds
# tests/install_consumer against that prefix alone and checks the program's brick count for
# scenes/default.json equals `bricklayer build --backend cpu --json`'s (run_consumer.cmake).
# It installs what the tree built, so the tree must be built whole first (ninja -C build): the
# sanitizer and fuzz builds, which build some targets only, do not register it.
if(NOT BL_SANITIZE AND NOT BL_FUZZ)
  add_test(NAME install_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                   -DSCENE=${PROJECT_SOURCE_DIR}/scenes/default.json
                   -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(install_consumer PROPERTIES LABELS "install" TIMEOUT 300)
endif()

# library_doc_example (label unit): docs/LIBRARY.md's C++ block is tests/install_consumer/main.cpp
# to the byte, so the doc's example is the program install_consumer builds and runs.
add_test(NAME library_doc_example
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/LIBRARY.md
                 -DSOURCE=${PROJECT_SOURCE_DIR}/tests/install_consumer/main.cpp
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/doc_example.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_example.cmake)
set_tests_properties(library_doc_example PROPERTIES LABELS "unit")
