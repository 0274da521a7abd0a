// build_error_cause.cpp — see build_error_cause.h. The messages matched here are written by
// core/grid.cpp (makeGrid), core/reference/construct.cpp and core/passes/capacity.cpp
// (budgetError, memoryError) and the GPU backends' memory limits ("(--gpu-memory; ...").
#include "build_error_cause.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shapes.h"

namespace bl {

namespace {
bool has(const std::string& s, const char* part) {
  return s.find(part) != std::string::npos;
}

// Largest side of the box makeGrid would need for this edit alone (one voxel of padding each
// side), world units.
double aloneExtent(const Edit& e, double voxel) {
  const Aabb b = editWorldBounds(e, 1.25 * e.blend);
  double extent = 0;
  for (int i = 0; i < 3; ++i) extent = std::max(extent, b.hi[i] - b.lo[i] + 2 * voxel);
  return extent;
}

// The largest union edit, if it alone is more than any grid at this voxel size can hold.
int tooLargeEdit(const Scene& scene, double voxel) {
  const double gridSide = double(BL_BRICK_CELLS) * std::pow(4.0, double(BL_MAX_LEVELS)) * voxel;
  int worst = -1;
  double worstExtent = gridSide;
  for (size_t i = 0; i < scene.edits.size(); ++i) {
    if (scene.edits[i].op != Op::Union) continue;  // only union edits set the grid's bounds
    const double extent = aloneExtent(scene.edits[i], voxel);
    if (extent > worstExtent) worst = int(i), worstExtent = extent;
  }
  return worst;
}

double voxelOf(const Scene& scene, const BuildOptions& options) {
  return options.voxelSize > 0 ? options.voxelSize : scene.voxelSize;
}
}  // namespace

std::string buildErrorCause(const Scene& scene, const BuildOptions& options,
                            const GivenFlags& given, const std::string& error) {
  const std::string voxel = given.voxelSize ? given.voxelSizeFlag : "voxel_size";
  if (has(error, "(raise --brick-budget")) return given.brickBudget ? "--brick-budget" : voxel;
  if (has(error, "(raise --list-budget")) return given.listBudget ? "--list-budget" : voxel;
  if (has(error, "of GPU memory") && given.gpuMemory && has(error, "(--gpu-memory"))
    return "--gpu-memory";
  if (has(error, "is too small for a scene")) {
    const int edit = tooLargeEdit(scene, voxelOf(scene, options));
    if (edit >= 0) return "edits[" + std::to_string(edit) + "]";
  }
  return voxel;
}

std::string describeBuildError(const std::string& scenePath, const Scene& scene,
                               const BuildOptions& options, const GivenFlags& given,
                               const std::string& error) {
  const std::string cause = buildErrorCause(scene, options, given, error);
  std::string note;
  if (cause.rfind("edits[", 0) == 0) {
    const Edit& e = scene.edits[size_t(std::stoul(cause.substr(6)))];
    char buf[160];
    std::snprintf(buf, sizeof buf, "this %s alone spans %g units; ", shapeName(e.shape),
                  aloneExtent(e, voxelOf(scene, options)));
    note = buf;
  }
  return scenePath + ": " + cause + ": " + note + error;
}

}  // namespace bl
