// shapes.h — per-shape facts on the CPU side: local bounding boxes and the conversion of an edit
// into its grid-relative evaluation form (glsl::Edit) shared with the GPU.
#pragma once
#include "gpu_types.h"
#include "scene.h"

namespace bl {

// Half extents of the axis-aligned box that contains the shape in its local frame (scale 1).
dvec3 shapeLocalHalfExtents(const Edit& e);

struct Aabb {
  dvec3 lo{0, 0, 0};
  dvec3 hi{0, 0, 0};
  bool empty = true;
  void extend(const Aabb& o);
};

// World-space box that contains the edit's shape inflated by `margin` (rotation, scale applied).
Aabb editWorldBounds(const Edit& e, double margin);

// The edit in evaluation form, with positions relative to `origin` (computed in double).
glsl::Edit toGpuEdit(const Edit& e, const dvec3& origin);

}  // namespace bl
