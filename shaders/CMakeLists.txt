# Compute shaders: every pass variant is compiled by glslangValidator (target vulkan1.2, no
# optimization: spirv-opt / -Os rewrite a*b+c into Fma unless precise, which would break the
# bit-exact match with the CPU reference) into SPIR-V, embedded into the `bl_shaders` library,
# and cross-compiled by spirv-cross into HLSL (build/shaders/hlsl, for the D3D12 backend; the
# binding scheme of shared/bl_slots.h maps Vulkan bindings to HLSL registers 1:1).
find_program(BL_GLSLANG glslangValidator REQUIRED)
find_program(BL_SPIRV_CROSS spirv-cross REQUIRED)
find_program(BL_SPIRV_OPT spirv-opt REQUIRED)
# GLSL blSqrt (shaders/lib/sqrt_rn.h): 2 and 1 are correctly rounded — bit-identical to the CPU
# reference on every device, no double — and give the same bits; 0 is not.
# 2 (default): the driver's sqrt corrected in float arithmetic (an exact Dekker residual, one
#   step), falling back to the integer correction of 1 outside [2^-79, 2^127) or for a driver
#   sqrt more than about 1.5 ulps off.
# 1: the driver's sqrt corrected with 32-bit integer arithmetic only (for timing against 2).
# 0: the driver's sqrt (for measuring what exactness costs; not bit-identical on NVIDIA).
set(BL_SQRT_MODE 2 CACHE STRING "GLSL sqrt: 2 correctly rounded (float fast path, integer \
fallback), 1 correctly rounded (integers only), 0 driver's")
set_property(CACHE BL_SQRT_MODE PROPERTY STRINGS 0 1 2)
if(NOT BL_SQRT_MODE MATCHES "^[012]$")
  message(FATAL_ERROR "BL_SQRT_MODE must be 0, 1 or 2 (got '${BL_SQRT_MODE}')")
endif()

# name | source (without .comp.glsl) | -D defines (; separated). Variants are build-time -D
# permutations (STYLE.md), never specialization constants.
set(BL_SHADER_VARIANTS
  "count_children|count_children|"
  "scan_blocks|scan_blocks|"
  "scan_add|scan_add|"
  "check_budget|check_budget|"
  "write_args|write_args|"
  "build_children|build_children|BL_NO_CULL=0"
  "build_children_no_cull|build_children|BL_NO_CULL=1"
  "cull_edits_count|cull_edits|BL_CULL_WRITE=0,BL_CULL_LEAF=0,BL_CULL_WIDE=0"
  "cull_edits_write|cull_edits|BL_CULL_WRITE=1,BL_CULL_LEAF=0,BL_CULL_WIDE=0"
  "cull_edits_count_wide|cull_edits|BL_CULL_WRITE=0,BL_CULL_LEAF=0,BL_CULL_WIDE=1"
  "cull_edits_write_wide|cull_edits|BL_CULL_WRITE=1,BL_CULL_LEAF=0,BL_CULL_WIDE=1"
  "cull_edits_count_leaf|cull_edits|BL_CULL_WRITE=0,BL_CULL_LEAF=1,BL_CULL_WIDE=0"
  "cull_edits_write_leaf|cull_edits|BL_CULL_WRITE=1,BL_CULL_LEAF=1,BL_CULL_WIDE=0"
  "evaluate_bricks_8|evaluate_bricks|BL_ATLAS_BITS=8"
  "evaluate_bricks_16|evaluate_bricks|BL_ATLAS_BITS=16"
  "evaluate_bricks_8_column_shared|evaluate_bricks|BL_ATLAS_BITS=8,BL_EVAL_SHARED=1"
  "evaluate_bricks_16_column_shared|evaluate_bricks|BL_ATLAS_BITS=16,BL_EVAL_SHARED=1"
  "evaluate_bricks_8_half_shared|evaluate_bricks|BL_ATLAS_BITS=8,BL_EVAL_SHARED=1,BL_EVAL_SPT=4u"
  "evaluate_bricks_16_half_shared|evaluate_bricks|BL_ATLAS_BITS=16,BL_EVAL_SHARED=1,BL_EVAL_SPT=4u"
  "evaluate_bricks_8_sample_shared|evaluate_bricks|BL_ATLAS_BITS=8,BL_EVAL_SHARED=1,BL_EVAL_SPT=1u"
  "evaluate_bricks_16_sample_shared|evaluate_bricks|BL_ATLAS_BITS=16,BL_EVAL_SHARED=1,BL_EVAL_SPT=1u"
  "write_aabbs|write_aabbs|"
  "mesh_count_8|mesh_count|BL_ATLAS_BITS=8"
  "mesh_count_16|mesh_count|BL_ATLAS_BITS=16"
  "mesh_emit_8|mesh_emit|BL_ATLAS_BITS=8"
  "mesh_emit_16|mesh_emit|BL_ATLAS_BITS=16"
  "load_atlas_8|load_atlas|BL_ATLAS_BITS=8"    # a saved atlas into the image (render F.brk)
  "load_atlas_16|load_atlas|BL_ATLAS_BITS=16"
  "sqrt_check|sqrt_check|"  # a self-check of blSqrt with perturbed guesses (not a pass)
  "trace_rayquery|trace_rayquery|"  # render step (GL_EXT_ray_query: SPIR-V 1.4+, vulkan1.2 gives 1.5)
  "trace_cells|trace_cells|"      # render step, compute path: the cell table from the leaf bricks
  "trace_compute|trace_compute|"  # render step, compute path: no ray tracing at all
  # The render step's ray-tracing pipeline path (GL_EXT_ray_tracing): source NAME.STAGE means
  # NAME.STAGE.glsl compiled with -S STAGE. No HLSL for these (Debian's spirv-cross cannot
  # translate ray-tracing stages: "Unsupported builtin in HLSL: 5319", LaunchIdKHR).
  "trace_pipeline_rgen|trace_pipeline.rgen|"
  "trace_pipeline_rint|trace_pipeline.rint|"
  "trace_pipeline_rchit|trace_pipeline.rchit|"
  "trace_pipeline_rmiss|trace_pipeline.rmiss|"
  "trace_pipeline_next_rint|trace_pipeline.rint|BL_NEXT_BRICK=1"
)

file(GLOB BL_SHADER_HEADERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/shared/*.h ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(BL_SPV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spv)
set(BL_HLSL_DIR ${CMAKE_CURRENT_BINARY_DIR}/hlsl)
file(MAKE_DIRECTORY ${BL_SPV_DIR} ${BL_HLSL_DIR})

# Every float op of every shader is decorated NoContraction (no a*b+c fusing on any driver).
# Cross-compiling (ci/build-windows.sh), the tool must run on the build machine: the script
# builds it with the host compiler and passes its path as BL_HOST_SPIRV_NO_CONTRACTION.
if(CMAKE_CROSSCOMPILING)
  if(NOT BL_HOST_SPIRV_NO_CONTRACTION)
    message(FATAL_ERROR "cross-compiling: set BL_HOST_SPIRV_NO_CONTRACTION to a host build of "
                        "shaders/spirv_no_contraction.cpp (ci/build-windows.sh does)")
  endif()
  set(BL_NO_CONTRACTION_TOOL ${BL_HOST_SPIRV_NO_CONTRACTION})
else()
  add_executable(bl_spirv_no_contraction spirv_no_contraction.cpp)
  bl_target_defaults(bl_spirv_no_contraction)
  set(BL_NO_CONTRACTION_TOOL bl_spirv_no_contraction)
endif()

set(BL_SPV_FILES)
set(BL_HLSL_FILES)
set(BL_SHADER_NAMES)
set(BL_PASS_HLSL_NAMES)
foreach(variant IN LISTS BL_SHADER_VARIANTS)
  string(REPLACE "|" ";" parts "${variant}")
  list(GET parts 0 name)
  list(GET parts 1 source)
  list(LENGTH parts n)
  set(defines)
  if(n GREATER 2)
    list(GET parts 2 defs)
    string(REPLACE "," ";" defs "${defs}")
    foreach(d IN LISTS defs)
      if(d)
        list(APPEND defines "-D${d}")
      endif()
    endforeach()
  endif()
  if(source MATCHES "\\.(rgen|rint|rchit|rmiss)$")
    set(stage ${CMAKE_MATCH_1})
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/${source}.glsl)
  else()
    set(stage comp)
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/${source}.comp.glsl)
  endif()
  set(spv ${BL_SPV_DIR}/${name}.spv)
  add_custom_command(OUTPUT ${spv}
    COMMAND ${BL_GLSLANG} -S ${stage} --target-env vulkan1.2 -I${CMAKE_CURRENT_SOURCE_DIR}
            ${defines} -DBL_SQRT_MODE=${BL_SQRT_MODE} -o ${spv}.raw ${src}
    COMMAND ${BL_NO_CONTRACTION_TOOL} ${spv}.raw ${spv}
    DEPENDS ${src} ${BL_SHADER_HEADERS} ${BL_NO_CONTRACTION_TOOL}
    COMMENT "glslang ${name}.spv" VERBATIM)
  list(APPEND BL_SPV_FILES ${spv})
  list(APPEND BL_SHADER_NAMES ${name})
  if(NOT stage STREQUAL "comp")
    continue()  # ray-tracing stages: no HLSL (see BL_SHADER_VARIANTS)
  endif()
  # HLSL for the D3D12 backend: spirv-opt -O first (on a copy; the Vulkan SPIR-V stays
  # unoptimized), spirv-cross to shader model 6.5, then fix_hlsl.cmake (the numeric-argument bug
  # of CommitProceduralPrimitiveHit; fails the build if it cannot be fixed, or on any `double`:
  # the shaders are FP32 only). Any failure fails
  # the build. Then check_hlsl_bindings.cmake: every register() must be a slot of the one binding
  # scheme (shared/bl_slots.h) of its type, and b0 the pass's constants block, or the build
  # fails. All of them are embedded (bl_hlsl).
  set(hlsl ${BL_HLSL_DIR}/${name}.hlsl)
  if(name STREQUAL "trace_cells")
    set(cbuffer TraceCellGridBlock)
  elseif(name MATCHES "^trace_")
    set(cbuffer TraceConstantsBlock)
  else()
    set(cbuffer PassConstantsBlock)
  endif()
  set(check_cmd COMMAND ${CMAKE_COMMAND} -DHLSL=${hlsl} -DSLOTS_H=${CMAKE_CURRENT_SOURCE_DIR}/shared/bl_slots.h
                        -DCBUFFER=${cbuffer} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_hlsl_bindings.cmake)
  list(APPEND BL_PASS_HLSL_NAMES ${name})
  add_custom_command(OUTPUT ${hlsl}
    COMMAND ${BL_SPIRV_OPT} -O ${spv} -o ${BL_HLSL_DIR}/${name}.opt.spv
    COMMAND ${BL_SPIRV_CROSS} --hlsl --shader-model 65 --output ${hlsl}.raw ${BL_HLSL_DIR}/${name}.opt.spv
    COMMAND ${CMAKE_COMMAND} -DIN=${hlsl}.raw -DOUT=${hlsl} -P ${CMAKE_CURRENT_SOURCE_DIR}/fix_hlsl.cmake
    ${check_cmd}
    DEPENDS ${spv} ${CMAKE_CURRENT_SOURCE_DIR}/fix_hlsl.cmake
            ${CMAKE_CURRENT_SOURCE_DIR}/check_hlsl_bindings.cmake ${CMAKE_CURRENT_SOURCE_DIR}/shared/bl_slots.h
    COMMENT "spirv-cross ${name}.hlsl (SM 6.5)" VERBATIM)
  list(APPEND BL_HLSL_FILES ${hlsl})
endforeach()

set(BL_SPIRV_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_spirv.cpp)
add_custom_command(OUTPUT ${BL_SPIRV_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${BL_SPIRV_CPP} -DSPV_DIR=${BL_SPV_DIR}
          "-DNAMES=${BL_SHADER_NAMES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
  DEPENDS ${BL_SPV_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
  COMMENT "embedding SPIR-V" VERBATIM)

add_library(bl_shaders STATIC ${BL_SPIRV_CPP})
target_include_directories(bl_shaders PUBLIC ${PROJECT_SOURCE_DIR})
bl_target_defaults(bl_shaders)
# Every embedded module, for tests/CMakeLists.txt's check that none declares a 64-bit float.
set_property(TARGET bl_shaders PROPERTY BL_SPV_FILES ${BL_SPV_FILES})
add_custom_target(bl_shaders_hlsl ALL DEPENDS ${BL_HLSL_FILES})

# bl_hlsl: the HLSL of the construction passes and of the render step's trace_rayquery,
# embedded like the SPIR-V (core/passes/hlsl_sources.h), for the D3D12 backend, which compiles
# it to DXIL at run time (backends/d3d12/dxc.cpp) unless the build embedded DXIL too (below).
set(BL_HLSL_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_hlsl.cpp)
set(BL_PASS_HLSL_FILES ${BL_PASS_HLSL_NAMES})
list(TRANSFORM BL_PASS_HLSL_FILES PREPEND ${BL_HLSL_DIR}/)
list(TRANSFORM BL_PASS_HLSL_FILES APPEND .hlsl)
# DXIL at build time, for D3D12 builds that find DXC (MSVC with the Vulkan SDK, whose Bin holds
# dxc; -DBL_DXC=PATH names another; -DBL_DXC=OFF turns it off): every embedded HLSL compiled
# with the flags of Dxc::compile (backends/d3d12/dxc.cpp), embedded beside it, so bricklayer.exe
# needs no dxcompiler.dll. Debian has no DXC, so the Linux and MinGW builds never take this
# branch: it has not run with a real dxc (docs/WINDOWS.md).
set(BL_DXIL_FILES)
set(BL_EMBED_DXIL)
if(BL_WITH_D3D12)
  find_program(BL_DXC dxc HINTS "$ENV{VULKAN_SDK}/Bin" "$ENV{VULKAN_SDK}/bin")
endif()
if(BL_WITH_D3D12 AND BL_DXC)
  message(STATUS "DXC (${BL_DXC}): the HLSL is compiled to DXIL at build time and embedded")
  set(BL_DXIL_DIR ${CMAKE_CURRENT_BINARY_DIR}/dxil)
  file(MAKE_DIRECTORY ${BL_DXIL_DIR})
  foreach(name IN LISTS BL_PASS_HLSL_NAMES)
    add_custom_command(OUTPUT ${BL_DXIL_DIR}/${name}.dxil
      COMMAND ${BL_DXC} -E main -T cs_6_5 -HV 2018 -Gis -denorm preserve -O3
              -Fo ${BL_DXIL_DIR}/${name}.dxil ${BL_HLSL_DIR}/${name}.hlsl
      DEPENDS ${BL_HLSL_DIR}/${name}.hlsl
      COMMENT "dxc ${name}.dxil (cs_6_5)" VERBATIM)
    list(APPEND BL_DXIL_FILES ${BL_DXIL_DIR}/${name}.dxil)
  endforeach()
  set(BL_EMBED_DXIL -DDXIL_DIR=${BL_DXIL_DIR})
endif()
add_custom_command(OUTPUT ${BL_HLSL_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${BL_HLSL_CPP} -DHLSL_DIR=${BL_HLSL_DIR} ${BL_EMBED_DXIL}
          "-DNAMES=${BL_PASS_HLSL_NAMES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_hlsl.cmake
  DEPENDS ${BL_PASS_HLSL_FILES} ${BL_DXIL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_hlsl.cmake
  COMMENT "embedding HLSL" VERBATIM)
add_library(bl_hlsl STATIC ${BL_HLSL_CPP})
target_include_directories(bl_hlsl PUBLIC ${PROJECT_SOURCE_DIR})
bl_target_defaults(bl_hlsl)
