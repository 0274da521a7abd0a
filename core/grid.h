// grid.h — the brick hierarchy of one build: where the grid sits in the world, how many levels,
// and every per-level constant the passes use (computed once, in double, rounded to float).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gpu_types.h"
#include "result.h"
#include "scene.h"
#include "shapes.h"

namespace bl {

// How evaluate_bricks maps threads to a brick's 8^3 samples (shaders/evaluate_bricks.comp.glsl):
// 8 x 8 threads of a z column each, or staged edits in shared memory with 8, 4 or 1 samples per
// thread. Every kernel stores the same bytes; which is fastest is measured per device.
enum class EvalKernel : uint32_t { Column, ColumnShared, HalfShared, SampleShared };
const char* evalKernelName(EvalKernel k);  // "column", "column-shared", ...
bool parseEvalKernel(const std::string& name, EvalKernel& out);

struct BuildOptions {
  double voxelSize = 0;             // 0: the scene's voxel_size
  bool cull = true;                 // false: every brick evaluates every edit (--no-cull)
  double bandVoxels = 4.0;          // stored samples clamp to +-band (in voxels)
  uint32_t quantBits = 8;           // 8 or 16
  uint64_t brickBudget = 1u << 20;  // most bricks allowed in any level
  uint64_t listBudget = 1u << 28;   // most edit-list entries allowed in any level
  unsigned threads = 0;             // 0: hardware concurrency
  EvalKernel evalKernel = EvalKernel::Column;  // GPU backends only
  bool color = true;                // store a colour per sample (--no-color: distances only)
  // Also extract the mesh of the zero level set (BuildOutput::mesh; `bricklayer mesh`): GPU
  // backends run the mesh passes after the construction, the CPU reference their reference.
  bool mesh = false;
  // LOD: also evaluate a coarse brick for every brick of the level above the leaves
  // (BrickAtlas::coarser; the compute trace samples it where a pixel is wider than its voxel).
  bool lod = false;
  uint32_t meshVerticesPerBrick = 128;  // the GPU's first guess of the mesh pools (they grow)
  // LOD: the first guess of the coarse slots, per brick of the pools (they grow; at least 1).
  double coarseSlotsPerBrick = 0.25;
  // GPU backends: the most edit evaluations one dispatch may do (core/passes/dispatch_split.h).
  // 2^30: about 1.4 ms on an H100 (0.78 T evaluations/s), under 0.2 s on a GPU 100x slower,
  // far from a driver's ~2 s watchdog.
  uint64_t dispatchWork = 1ull << 30;
};

// Level 0 is one brick covering the whole scene (its list is every edit); levels 1..leafLevel
// are tested and refined; leafLevel holds the 8^3-sample leaf bricks.
struct Grid {
  dvec3 origin{0, 0, 0};  // world position of grid coordinate 0 (double precision)
  double voxelSize = 0;
  uint32_t leafLevel = 0;
  Aabb surfaceBounds;  // contains every point where the field can be <= 0
  float halfVoxel = 0;
  float eps = 0;   // rounding margin (docs/DESIGN.md)
  float band = 0;  // storage band, world units
  // The running field is clamped to [-saturation, saturation] after every edit:
  // band + 2 x the largest blend radius (so far-field values stay above the band) + eps.
  float saturation = 0;
  // LOD: the coarse bricks' storage band (BrickAtlas::coarser[0].band): their own band voxels
  // (bandVoxels coarse voxels), or the saturation where that is less (no stored value is larger).
  float coarseBand = 0;
  float octantRadius = 0;  // radius of a leaf's 8 sample octants (leaf cull_edits)
  float pruneMargin = 0;   // margin of the pruning and brick tests (docs/DESIGN.md)
  float qmax = 127.0f;
  uint32_t quantBits = 8;
  uint32_t editCount = 0;
  // Per level l = 0..leafLevel:
  std::vector<uint32_t> cells;    // voxels per brick side: 7 * 4^(leafLevel - l)
  std::vector<float> testRadius;  // half diagonal + eps: the radius of a brick's region

  // Constants of the passes that read level-l bricks (and build level l+1).
  glsl::LevelConstants levelConstants(uint32_t level) const;
  // LOD: the coarse evaluate_bricks pass's (level leafLevel - 1, stored over coarseBand).
  glsl::LevelConstants coarseLevelConstants() const;
  double brickSide(uint32_t level) const { return cells[level] * voxelSize; }
};

// Builds the grid for a scene, or an error naming what cannot be built (too many levels).
Result<Grid> makeGrid(const Scene& scene, const BuildOptions& options);

// Every edit in evaluation form, relative to the grid origin.
std::vector<glsl::Edit> gpuEdits(const Scene& scene, const Grid& grid);

}  // namespace bl
