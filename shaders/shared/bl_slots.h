// bl_slots.h — the one binding scheme of every GPU pass, construction and render step alike
// (C++ and GLSL): a fixed slot per binding role. core/passes/slots.h lists them with their
// types and which pass family declares which (one table: Vulkan set layouts and D3D12 root
// signatures are both made from it).
#ifndef BL_SLOTS_H
#define BL_SLOTS_H

// Every pass uses descriptor set 0 (HLSL space0). Read-only resources (SRV class) take Vulkan
// bindings 0..15 = HLSL registers t0..t15; read-write buffers and storage images (UAV class)
// take bindings 16..31 = registers u16..u31. The Vulkan binding number IS the HLSL register
// number, which is what spirv-cross emits by default, so no remapping table is needed. The
// push-constant block (one pass's constants struct, bl_passes.h / bl_render.h) is HLSL cbuffer
// b0 (root constants).
// GLSL rule: SRV-slot buffers are declared `readonly`, UAV-slot buffers never are (spirv-cross
// turns readonly buffers into t-register ByteAddressBuffers).
// Each slot's comment names its GLSL type before the first colon; check_hlsl_bindings.cmake reads
// the kind from it ("image3D", "image2D", "sampler3D", "accelerationStructureEXT"; anything else
// is a buffer).
#define BL_SRV(n) (n)
#define BL_UAV(n) (16 + (n))
#define BL_BINDING_LIMIT 32u

// Read-only (SRV). The slots one family reads are consecutive where they can be (D3D12 fills
// a table's gaps with null descriptors): the construction's 0-2 and 5, the ray-tracing trace's
// 3-6, the compute trace's 4-8, trace_cells' 5.
#define BL_SLOT_EDITS BL_SRV(0)       // Edit[]: the scene, grid-relative evaluation form
#define BL_SLOT_SRC_LISTS BL_SRV(1)   // uint[]: the edit lists of the bricks a pass reads
#define BL_SLOT_SAMPLES BL_SRV(2)     // uint[]: stored samples in brick order (load_atlas)
#define BL_SLOT_TLAS BL_SRV(3)        // accelerationStructureEXT: one instance of the brick BLAS
#define BL_SLOT_ATLAS_TEXTURE BL_SRV(4)  // sampler3D: the atlas, snorm view, linear, clamp to edge
#define BL_SLOT_SRC_BRICKS BL_SRV(5)  // Brick[]: the bricks a pass reads (parents / the leaves;
                                      // the trace: primitive index = leaf brick index)
#define BL_SLOT_SRC_COLORS BL_SRV(6)  // uint[512 n]: the build's RGBA8 colours (`colors`), read
#define BL_SLOT_SRC_CELLS BL_SRV(7)   // uint[]: the compute trace's cell table, read
#define BL_SLOT_COARSE_BRICKS BL_SRV(8)  // Brick[]: the compute trace's LOD bricks (the level
                                         // above the leaves; the leaf bricks when there are none)
// Read-write (UAV).
#define BL_SLOT_COUNTERS BL_UAV(0)    // uint[BL_CTR_COUNT]: counts and the overflow record
#define BL_SLOT_BRICKS BL_UAV(1)      // Brick[]: the bricks a pass writes
#define BL_SLOT_LISTS BL_UAV(2)       // uint[]: the edit lists a pass writes
#define BL_SLOT_SCAN BL_UAV(3)        // uint[]: values scanned in place (counts -> offsets)
#define BL_SLOT_SCAN_SUMS BL_UAV(4)   // uint[]: one total per scan block (the next scan level)
#define BL_SLOT_DISPATCH BL_UAV(5)    // DispatchArgs[]: indirect dispatch arguments
#define BL_SLOT_ATLAS BL_UAV(6)       // image3D, integer view (r8i / r16i) of the snorm atlas
#define BL_SLOT_AABBS BL_UAV(7)       // float[6 n]: leaf AABBs, VkAabbPositionsKHR layout
#define BL_SLOT_COLORS BL_UAV(8)      // uint[512 n]: RGBA8 colour per leaf sample (lib/color.h)
// The mesh export's passes (mesh_count, mesh_emit; only with BuildOptions::mesh):
#define BL_SLOT_MESH_VERTEX_OFFSETS BL_UAV(9)     // uint[n]: per leaf brick its vertex count,
                                                  // scanned into its first vertex
#define BL_SLOT_MESH_TRIANGLE_OFFSETS BL_UAV(10)  // uint[n]: the same for its triangles
#define BL_SLOT_MESH_VERTICES BL_UAV(11)          // MeshVertex[]: every brick's, unwelded
#define BL_SLOT_MESH_TRIANGLES BL_UAV(12)         // uint[3 t]: vertex indices per triangle
// The render step's:
#define BL_SLOT_PICTURE BL_UAV(13)  // rgba8 image2D: the picture (sRGB-encoded for lit views)
#define BL_SLOT_PIXELS BL_UAV(14)   // TracePixel[]: per-pixel depth, brick, steps (tests)
#define BL_SLOT_CELLS BL_UAV(15)    // uint[]: the compute trace's cell table, as trace_cells
                                    // writes it (lib/trace_cells.h)

#endif  // BL_SLOTS_H
