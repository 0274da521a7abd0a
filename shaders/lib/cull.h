// cull.h — the exact edit-culling criterion (shared C++/GLSL). The argument that it is exact
// is in docs/DESIGN.md ("Edit culling"); in short:
//
// A brick's candidate list is walked from the last edit to the first, keeping two thresholds:
// `upper` (U) and `lower` (W), both starting at the band B of that level. Two running fields
// are "equivalent" when they are bit-identical, or both > U, or both < -W. An edit may be
// dropped when, for every point of the region, skipping it keeps the culled running field
// equivalent to the full one; a kept smooth edit widens one threshold by its blend radius,
// because a smooth min can pull values above U+r down to (just above) U, and a smooth max
// values below -(W+r) up to -W. With U = W = B at the end, equivalent fields give the same
// stored sample (everything beyond the band clamps) and the same brick test (|f| <= B).
//
// dc: the edit's distance at the region centre; radius: the region's bounding-sphere radius
// (plus margin), so the edit's distance anywhere in the region is within dc +- radius.
// eps: margin for float rounding (docs/DESIGN.md), added to every inequality.
#ifndef BL_CULL_H
#define BL_CULL_H
#include "sdf_ops.h"

BL_BEGIN

BL_FN bool editIsDroppable(uint op, float r, float dc, float radius, float upper, float lower,
                           float eps) {
  if (op == BL_OP_UNION) return dc - radius > upper + r + eps;      // shape far outside: no effect
  if (op == BL_OP_SUBTRACT) return dc - radius > lower + r + eps;   // carving far away: no effect
  return dc + radius < -(lower + r + eps);                          // intersect: deep inside
}

// Threshold updates for a kept edit (hard edits change nothing: min/max are exact).
BL_FN float widenUpper(uint op, float r, float upper, float eps) {
  return (op == BL_OP_UNION && r > 0.0f) ? upper + r + eps : upper;
}
BL_FN float widenLower(uint op, float r, float lower, float eps) {
  return (op != BL_OP_UNION && r > 0.0f) ? lower + r + eps : lower;
}

BL_END
#endif  // BL_CULL_H
