# run_consumer.cmake — the install_consumer test (tests/install/CMakeLists.txt), run with
# cmake -P. Installs the build tree BUILD_DIR into a fresh PREFIX, runs the installed CLI
# (--help; `build SCENE --backend cpu --json` for the expected brick count), then configures,
# builds and runs tests/install_consumer against PREFIX alone and checks its brick count.
#   -DBUILD_DIR= -DSOURCE_DIR= -DWORK_DIR= (emptied first) -DSCENE= -DGENERATOR=
#   -DCXX_COMPILER= -DBUILD_TYPE= [-DCXX_LAUNCHER=]
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR SCENE GENERATOR CXX_COMPILER BUILD_TYPE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake: -D${var}= is missing")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# run(<name> <command...>): runs it, fails the test with its output unless it exits 0; the
# output is left in run_stdout.
function(run name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}): ${ARGN}\n--- stdout\n${out}\n--- stderr\n${err}")
  endif()
  set(run_stdout "${out}" PARENT_SCOPE)
endfunction()

# 1. Install. Every file the install rules name must already be built.
if(NOT EXISTS ${BUILD_DIR}/cmake_install.cmake)
  message(FATAL_ERROR "${BUILD_DIR} is not a configured build tree")
endif()
run("cmake --install (build the tree first: ninja -C ${BUILD_DIR})"
    ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f lib/cmake/bricklayer/bricklayerConfig.cmake
          lib/cmake/bricklayer/bricklayerConfigVersion.cmake
          lib/cmake/bricklayer/bricklayerTargets.cmake include/bricklayer/core/scene.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the installation has no ${f}")
  endif()
endforeach()
# names_tree(<text> <out>): <out> is true where <text> names a path of this checkout or its
# build other than WORK_DIR's (the prefix and the consumer's build) and the consumer's sources.
function(names_tree text out)
  string(REPLACE "${WORK_DIR}" "" text "${text}")
  string(REPLACE "${SOURCE_DIR}/tests/install_consumer" "" text "${text}")
  string(FIND "${text}" "${SOURCE_DIR}" at_source)
  string(FIND "${text}" "${BUILD_DIR}" at_build)
  if(at_source EQUAL -1 AND at_build EQUAL -1)
    set(${out} FALSE PARENT_SCOPE)
  else()
    set(${out} TRUE PARENT_SCOPE)
  endif()
endfunction()
# Nothing installed may point back into this checkout or its build (a relocatable package).
file(GLOB cmake_files ${prefix}/lib/cmake/bricklayer/*.cmake)
foreach(f IN LISTS cmake_files)
  file(READ ${f} text)
  names_tree("${text}" bad)
  if(bad)
    message(FATAL_ERROR "${f} names a path of ${SOURCE_DIR} or ${BUILD_DIR}")
  endif()
endforeach()

# 2. The installed CLI: --help, and the brick count the consumer must match.
set(cli ${prefix}/bin/bricklayer${CMAKE_EXECUTABLE_SUFFIX})
run("bricklayer --help" ${cli} --help)
if(NOT run_stdout MATCHES "usage: bricklayer")
  message(FATAL_ERROR "bricklayer --help printed no usage line:\n${run_stdout}")
endif()
run("bricklayer build" ${cli} build ${SCENE} --backend cpu --json --quiet)
string(JSON expected ERROR_VARIABLE json_error GET "${run_stdout}" bricks)
if(json_error OR NOT expected MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "no brick count in bricklayer build --json (${json_error}):\n${run_stdout}")
endif()

# 3. The consumer, against the prefix only, with this build's generator and compiler.
set(launcher)
if(CXX_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
run("consumer configure" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install_consumer
    -B ${consumer_build} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
file(STRINGS ${consumer_build}/CMakeCache.txt found REGEX "^bricklayer_DIR:")
if(NOT found STREQUAL "bricklayer_DIR:PATH=${prefix}/lib/cmake/bricklayer")
  message(FATAL_ERROR "find_package(bricklayer) found another installation: ${found}")
endif()
run("consumer build" ${CMAKE_COMMAND} --build ${consumer_build})
file(READ ${consumer_build}/compile_commands.json commands)
names_tree("${commands}" bad)
if(bad)
  message(FATAL_ERROR "the consumer compiled with a path of the tree:\n${commands}")
endif()
run("consumer" ${consumer_build}/consumer${CMAKE_EXECUTABLE_SUFFIX} ${SCENE} ${expected})
message(STATUS "${run_stdout}" "install_consumer: ${expected} leaf bricks, as bricklayer build")
