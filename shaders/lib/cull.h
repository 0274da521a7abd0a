// cull.h — the exact edit-culling and brick tests (shared C++/GLSL). The argument is in
// docs/DESIGN.md ("Edit culling"); in short:
//
// The running field is saturated: every combine result is clamped to [-sat, sat]. So for a
// region where an edit's distance d satisfies d > sat + r everywhere, a union (or subtract) with
// it is an exact identity: |f - d| > r makes e exactly 0 and min(f, d) = f for every possible
// running value f in [-sat, sat] — bit for bit, whatever the other edits are. Dropping such an
// edit from the region's list changes no bit of any value computed in the region. Likewise an
// edit that forces the value to exactly -sat or +sat for every input ("reset") makes all edits
// before it irrelevant. No threshold accumulates, so smooth-blend chains need no special care.
//
// dc: the edit's distance at the region centre; radius: the region's bounding-sphere radius
// (plus margin): the edit's distance anywhere in the region lies in dc +- radius.
// eps: margin for float rounding (docs/DESIGN.md), added to every inequality.
#ifndef BL_CULL_H
#define BL_CULL_H
#include "sdf_ops.h"

BL_BEGIN

// The edit leaves every running value of the region unchanged, bit for bit.
BL_FN bool editIsNoOp(uint op, float r, float dc, float radius, float sat, float eps) {
  if (op == BL_OP_INTERSECT) return dc + radius < -(sat + r + eps);  // region deep inside
  return dc - radius > sat + r + eps;  // union / subtract: the shape is far outside
}

// The edit sets every running value of the region to exactly -sat or +sat, whatever came
// before: a union deep inside (-sat), a subtract deep inside (+sat), an intersect far outside.
BL_FN bool editResets(uint op, float r, float dc, float radius, float sat, float eps) {
  if (op == BL_OP_INTERSECT) return dc - radius > sat + r + eps;
  return dc + radius < -(sat + r + eps);
}

// Brick test: the region may contain surface only if its field interval contains 0.
BL_FN bool intervalMayContainSurface(vec2 f, float eps) { return f.x <= eps && f.y >= -eps; }

BL_END
#endif  // BL_CULL_H
