# check_spirv_fp32.cmake — fails when a SPIR-V module declares a 64-bit float (cmake -P):
#   cmake -DSPIRV_DIS=<spirv-dis> "-DSPV_FILES=a.spv|b.spv" -P check_spirv_fp32.cmake
# The shaders are FP32 only: consumer GPUs run FP64 at 1/64 rate and the Vulkan backend no longer
# asks for shaderFloat64 (the correctly rounded sqrt is float and integer work,
# shaders/lib/sqrt_rn.h). A module fails on `OpTypeFloat 64` or `OpCapability Float64`; one that
# cannot be disassembled fails too. Run as a ctest (tests/CMakeLists.txt) over every module the
# shaders build, and once over a module that does use double, to show the check catches it.
cmake_minimum_required(VERSION 3.25)
if(NOT SPV_FILES)
  message(FATAL_ERROR "check_spirv_fp32.cmake: no SPV_FILES given")
endif()
string(REPLACE "|" ";" files "${SPV_FILES}")
set(bad)
set(count 0)
foreach(spv IN LISTS files)
  execute_process(COMMAND "${SPIRV_DIS}" --raw-id "${spv}" -o -
                  OUTPUT_VARIABLE text ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${spv}: spirv-dis failed (${rc}): ${err}")
  endif()
  if(NOT text MATCHES "OpMemoryModel")  # one in every module
    message(FATAL_ERROR "${spv}: spirv-dis gave no module text")
  endif()
  if(text MATCHES "OpTypeFloat 64" OR text MATCHES "OpCapability Float64")
    list(APPEND bad "${spv}")
  endif()
  math(EXPR count "${count} + 1")
endforeach()
if(bad)
  list(JOIN bad "\n  " lines)
  message(FATAL_ERROR "SPIR-V modules that declare a 64-bit float:\n  ${lines}")
endif()
message(STATUS "${count} SPIR-V modules, none declares a 64-bit float")
