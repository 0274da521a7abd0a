// gpu_report.h — what a GPU backend's build reports (core/build_report.h), from what it read
// back at the end: the BL_CTR_* counters, the plan's resources and the leaf bricks. Shared by
// backends/vulkan and backends/d3d12, so both report the same figures in the same way.
#pragma once
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "../build_report.h"
#include "pass_list.h"

namespace bl::passes {

// Bricks and stored edit indices per level (unculled levels store every edit for every brick),
// the memory of every resource of the plan, and how much of it holds data.
void reportCounters(BuildReport& report, const Grid& grid, const BuildOptions& options,
                    uint32_t editCount, std::span<const uint32_t> counters,
                    const ConstructionPlan& plan);
// The atlas header of a build on `grid`: voxel size, origin, leaf level, band, quantization.
void setAtlasHeader(BrickAtlas& atlas, const Grid& grid);
// Min / max / mean / total of the leaf bricks' edit-list lengths.
EditsPerBrick editsPerBrick(std::span<const glsl::Brick> leaves);
// The colours of `bricks` atlas slots from `firstSlot` on (plan.color; the leaves are slots
// 0 .., LOD's coarse bricks follow them) into atlas.colors, through `read` (the backend's buffer
// readback: resource, offset, bytes).
using ReadBufferFn =
    std::function<Result<std::vector<uint8_t>>(ResourceId, uint64_t offset, uint64_t bytes)>;
Status readColors(const ConstructionPlan& plan, uint32_t bricks, BrickAtlas& atlas,
                  const ReadBufferFn& read, uint32_t firstSlot = 0);
// With plan.lod: the coarse level (BrickAtlas::coarser[0]; ConstructionPlan::lod) from what the
// build left, for every backend (the CPU reference's host memory, a GPU's readback): the header
// (the leaves' with 4x the voxel size and leafLevel - 1), the coordinates and edit counts of
// level leafLevel - 1's bricks (plan.coarseBricks, through `read`); and where atlas.samples
// holds the samples of the leaf slots followed by the coarse ones (a readback of leaves + coarse
// slots), the coarse ones are moved into coarser[0].samples (atlas.samples keeps the leaves'),
// and the colours of those slots read (plan.color). Without samples (they stayed on the GPU)
// coarser[0] has bricks but no samples, as the atlas then has. Without plan.lod: nothing.
Status readCoarseLevel(const ConstructionPlan& plan, const Grid& grid,
                       std::span<const uint32_t> counters, BrickAtlas& atlas, bool samples,
                       const ReadBufferFn& read);
// With plan.lod: BuildReport::coarseBricks and coarseMemoryBytes (the samples and colours of
// the coarse slots), the same figures on every backend.
void reportCoarse(BuildReport& report, const ConstructionPlan& plan, const Grid& grid,
                  std::span<const uint32_t> counters);
// With plan.mesh: the mesh passes' output (counts from the counters read back) as a soup.
Status readMesh(const ConstructionPlan& plan, const std::vector<uint32_t>& counters,
                uint32_t leafBricks, mesh::MeshSoup& soup, const ReadBufferFn& read);
// The GPU ran every level in one submission: report them all once it is done.
void reportProgress(const ProgressFn& progress, const BuildReport& report, const Grid& grid);

}  // namespace bl::passes
