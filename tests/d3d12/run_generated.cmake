# run_generated.cmake — one D3D12 conformance test on a generated scene (tests/d3d12):
#   cmake -DEXE=bricklayer.exe -DGEN="drops --edits 1024" -DVOXEL=0.05 -DSCENE=out.json -P run_generated.cmake
# writes the scene with `bricklayer gen`, then runs `compare --backends d3d12,cpu` on WARP with
# the debug layer; fails unless compare exits 0 (identical, no debug-layer error).
separate_arguments(gen_args UNIX_COMMAND "${GEN}")
execute_process(COMMAND ${EXE} gen ${gen_args} OUTPUT_FILE ${SCENE} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bricklayer gen ${GEN} failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${EXE} compare ${SCENE} --backends d3d12,cpu --device warp --validation --voxel-size ${VOXEL}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bricklayer compare --backends d3d12,cpu on ${SCENE} (${GEN}) exited ${rc}")
endif()
