# D3D12 compute conformance on WARP (Windows only; -DBL_D3D12_CONFORMANCE=ON, ci/windows.yml):
# `bricklayer compare --backends d3d12,cpu --device warp --validation` — the D3D12 build must
# equal the CPU reference byte for byte, with the debug layer and GPU-based validation on
# (any debug-layer error makes compare exit 1). The same scenes as tests/conformance's Vulkan
# tests: the bundled scenes (culled, --no-cull at twice the voxel size, 16-bit samples), the
# 1024-edit drops scene at voxel size 0.05, and random scenes; and two render smoke runs. Nobody
# has run these: the development machines have no Windows (ci/build-windows.sh only registers
# them, see docs/WINDOWS.md).
set(bl_compare $<TARGET_FILE:bricklayer> compare --backends d3d12,cpu --device warp --validation)
foreach(scene default far_away shapes)
  set(file ${PROJECT_SOURCE_DIR}/scenes/${scene}.json)
  add_test(NAME d3d12_warp_${scene} COMMAND ${bl_compare} ${file})
  add_test(NAME d3d12_warp_${scene}_no_cull COMMAND ${bl_compare} ${file} --no-cull --voxel-size 0.024)
  add_test(NAME d3d12_warp_${scene}_16bit COMMAND ${bl_compare} ${file} --bits 16)
endforeach()
# Generated scenes: `bricklayer gen` writes the scene, compare checks it (run_generated.cmake).
foreach(gen "drops --edits 1024 --seed 1|0.05|drops" "random --seed 1|0.05|random_1" "random --seed 2|0.05|random_2"
            "random --seed 3|0.05|random_3")
  string(REPLACE "|" ";" parts "${gen}")
  list(GET parts 0 gen_args)
  list(GET parts 1 voxel)
  list(GET parts 2 name)
  add_test(NAME d3d12_warp_${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:bricklayer> "-DGEN=${gen_args}" -DVOXEL=${voxel}
                   -DSCENE=${CMAKE_CURRENT_BINARY_DIR}/${name}.json -P ${CMAKE_CURRENT_SOURCE_DIR}/run_generated.cmake)
endforeach()
# The render step's two D3D12 paths on WARP with the debug layer on (its messages are printed):
# each must exit 0 and write its PNG.
foreach(path rayquery compute)
  add_test(NAME d3d12_warp_render_${path}
           COMMAND $<TARGET_FILE:bricklayer> render ${PROJECT_SOURCE_DIR}/scenes/default.json
                   --backend d3d12 --device warp --validation --trace ${path} --width 320 --height 180
                   --out ${CMAKE_CURRENT_BINARY_DIR}/render_${path}.png)
endforeach()
get_property(bl_d3d12_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${bl_d3d12_tests} PROPERTIES LABELS "conformance;d3d12" TIMEOUT 1800)
