#include "grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bl {

namespace {
constexpr const char* kEvalKernelNames[] = {"column", "column-shared", "half-shared",
                                            "sample-shared"};
}

const char* evalKernelName(EvalKernel k) {
  return kEvalKernelNames[uint32_t(k)];
}

bool parseEvalKernel(const std::string& name, EvalKernel& out) {
  for (uint32_t i = 0; i < 4; ++i)
    if (name == kEvalKernelNames[i]) {
      out = EvalKernel(i);
      return true;
    }
  return false;
}

Result<Grid> makeGrid(const Scene& scene, const BuildOptions& options) {
  Grid g;
  g.voxelSize = options.voxelSize > 0 ? options.voxelSize : scene.voxelSize;
  g.editCount = uint32_t(scene.edits.size());
  // The surface lies inside the union of the union-edits' boxes, each inflated by 5/4 of its
  // blend radius (smooth unions bulge at most that far; subtract/intersect only remove).
  for (const Edit& e : scene.edits)
    if (e.op == Op::Union) g.surfaceBounds.extend(editWorldBounds(e, 1.25 * e.blend));
  if (g.surfaceBounds.empty) g.surfaceBounds = Aabb{{0, 0, 0}, {0, 0, 0}, false};

  const double v = g.voxelSize;
  double extent = 0;
  for (int i = 0; i < 3; ++i) {
    g.origin[i] = g.surfaceBounds.lo[i] - v;  // one voxel of padding
    extent = std::max(extent, g.surfaceBounds.hi[i] - g.surfaceBounds.lo[i] + 2 * v);
  }
  uint32_t levels = 1;
  while (double(BL_BRICK_CELLS) * std::pow(4.0, levels) * v < extent) {
    if (++levels > BL_MAX_LEVELS) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "voxel_size %g is too small for a scene %g units across (more than %u levels)",
                    v, extent, BL_MAX_LEVELS);
      return Error{buf};
    }
  }
  g.leafLevel = levels;
  g.halfVoxel = float(v * 0.5);
  g.eps = float(v / 64.0 + extent / 262144.0);
  g.quantBits = options.quantBits;
  g.qmax = options.quantBits == 16 ? BL_QMAX_16 : BL_QMAX_8;
  g.band = float(options.bandVoxels * v);

  double maxBlend = 0;
  for (const Edit& e : scene.edits) maxBlend = std::max(maxBlend, e.blend);
  g.saturation = float(options.bandVoxels * v + 2.0 * maxBlend + g.eps);
  g.coarseBand = std::min(g.saturation, float(options.bandVoxels * BL_CHILDREN_PER_AXIS * v));
  // The margin of every pruning test (docs/DESIGN.md, "Float rounding"): four times the float
  // error of the running field (each smooth combine rounds by at most 3 ulp of the saturation;
  // hard ones are exact): twice for two point values, twice more for the interval ends of the
  // brick test; plus eps and the rounding of a test's own few float operations.
  uint32_t smoothEdits = 0;
  for (const Edit& e : scene.edits) smoothEdits += e.blend > 0 ? 1u : 0u;
  const double ulp = std::ldexp(1.0, -24);
  g.cells.resize(levels + 1);
  g.testRadius.resize(levels + 1);
  for (uint32_t l = 0; l <= levels; ++l) {
    g.cells[l] = BL_BRICK_CELLS * (1u << (2 * (levels - l)));
    double halfDiagonal = g.cells[l] * v * std::sqrt(3.0) * 0.5;
    g.testRadius[l] = float(halfDiagonal + g.eps);
  }
  // A leaf's 8 octants of 4^3 samples (3 voxels across): half diagonal + eps.
  g.octantRadius = float(1.5 * v * std::sqrt(3.0) + g.eps);
  const double saturation = g.saturation;
  g.pruneMargin = float(12.0 * ulp * saturation * smoothEdits + g.eps +
                        std::ldexp(saturation + double(g.testRadius[0]), -19));
  return g;
}

glsl::LevelConstants Grid::levelConstants(uint32_t level) const {
  // The leaf level has no children: childRadius is the radius of its sample octants.
  return glsl::LevelConstants{
      .index = level,
      .brickCells = cells[level],
      .childCells = level < leafLevel ? cells[level + 1] : 0,
      .editCount = editCount,
      .childRadius = level < leafLevel ? testRadius[level + 1] : octantRadius,
      .cullRadius = testRadius[level],
      .saturation = saturation,
      .eps = eps,
      .halfVoxel = halfVoxel,
      .invBand = 1.0f / band,
      .qmax = qmax,
      .pruneMargin = pruneMargin,
  };
}

glsl::LevelConstants Grid::coarseLevelConstants() const {
  glsl::LevelConstants c = levelConstants(leafLevel - 1);
  c.invBand = 1.0f / coarseBand;
  return c;
}

std::vector<glsl::Edit> gpuEdits(const Scene& scene, const Grid& grid) {
  std::vector<glsl::Edit> out;
  out.reserve(scene.edits.size());
  for (const Edit& e : scene.edits) out.push_back(toGpuEdit(e, grid.origin));
  return out;
}

}  // namespace bl
