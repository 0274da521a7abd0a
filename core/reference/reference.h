// reference.h — the CPU reference of every construction pass. Each function is the exact
// counterpart of the GPU pass of the same name (shaders/<name>.comp.glsl): same inputs, same
// outputs, same arithmetic (shaders/lib), so GPU buffers can be compared with these bit for bit.
#pragma once
#include <cstdint>
#include <vector>

#include "../build_report.h"
#include "../gpu_types.h"
#include "../grid.h"

namespace bl::reference {

// The bricks of one level and the edit lists they own.
struct LevelData {
  std::vector<glsl::Brick> bricks;
  std::vector<uint32_t> lists;
};

// count_children: for every brick of level l, evaluate its list in interval form over the
// bounding spheres of its 64 children; child m exists iff the interval contains 0. Writes the
// 64-bit child mask into brick.list.z (bits 0-31) and brick.list.w (bits 32-63).
void countChildren(const glsl::LevelConstants& c, const std::vector<glsl::Edit>& edits,
                   LevelData& level, unsigned threads);

// scan: exclusive prefix sum; returns the total.
uint64_t exclusiveScan(const std::vector<uint32_t>& counts, std::vector<uint32_t>& offsets);

// Number of children of each brick (popcount of its mask).
std::vector<uint32_t> childCounts(const LevelData& level);

// build_children: child bricks in order (parent order, then Morton index m).
void buildChildren(const LevelData& parents, const std::vector<uint32_t>& offsets,
                   std::vector<glsl::Brick>& children, unsigned threads);

// cull_edits (count half): for every brick of level l+1, the number of edits of its parent's
// list that can change its values (forward walk at its centre with the running value,
// shaders/lib/cull.h: identities are dropped, and a restart drops everything before it).
// Writes the count into counts[j] and child.list.y, and the position of the last restart in
// the parent's list into child.list.z (for the write half). `c` = constants of the child level.
// leaf: the children are leaf bricks, tested on the 8 octants of their samples.
void cullEditsCount(const glsl::LevelConstants& c, bool leaf, const std::vector<glsl::Edit>& edits,
                    const LevelData& parents, std::vector<glsl::Brick>& children,
                    std::vector<uint32_t>& counts, unsigned threads);

// cull_edits (write half): writes each child's list at its offset, in edit order, walking
// from the restart the count half recorded; clears child.list.z.
void cullEditsWrite(const glsl::LevelConstants& c, bool leaf, const std::vector<glsl::Edit>& edits,
                    const LevelData& parents, LevelData& children,
                    const std::vector<uint32_t>& offsets, unsigned threads);

// evaluate_bricks: every sample of every leaf brick from its list, quantized.
// Also the colours (atlas.colors, shaders/lib/color.h) when `color`.
void evaluateBricks(const glsl::LevelConstants& c, const std::vector<glsl::Edit>& edits,
                    const LevelData& leaves, bool color, BrickAtlas& atlas, unsigned threads);

// Evaluates a list of edits at p (the field as the passes see it), saturated at `sat`.
float evaluateList(const std::vector<glsl::Edit>& edits, const uint32_t* list, uint32_t count,
                   glsl::vec3 p, float sat);

// The whole construction on the CPU.
Result<BuildOutput> construct(const Scene& scene, const BuildOptions& options,
                              const ProgressFn& progress = {});

}  // namespace bl::reference
