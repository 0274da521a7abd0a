// sdf_ops.h — evaluating one edit and combining it into the running field (shared C++/GLSL).
#ifndef BL_SDF_OPS_H
#define BL_SDF_OPS_H
#include "sdf_shapes.h"

BL_BEGIN

// World (grid-relative) point -> the edit's local frame: M * (p - t) / scale.
BL_FN vec3 editLocalPoint(Edit e, vec3 p) {
  vec3 d = p - vec3(e.rot0.w, e.rot1.w, e.rot2.w);
  vec3 q = vec3(blDot(xyz(e.rot0), d), blDot(xyz(e.rot1), d), blDot(xyz(e.rot2), d));
  return q * e.transform.y;
}

// Signed distance of the edit's shape at p (uniform scale keeps it exact and 1-Lipschitz).
BL_FN float editDistance(Edit e, vec3 p) {
  BL_PRECISE float d = shapeDistance(e.kind.x, editLocalPoint(e, p), e.params) * e.transform.x;
  return d;
}

// Quadratic smooth minimum / maximum with blend radius r (inv4r = 1/(4r)):
// e = max(r - |a - b|, 0); smin = min(a, b) - e^2/(4r); smax = max(a, b) + e^2/(4r).
// When |a - b| >= r, e is exactly 0 and the result is exactly min/max (culling relies on it).
BL_FN float sminQuadratic(float a, float b, float r, float inv4r) {
  BL_PRECISE float e = max(r - abs(a - b), 0.0f);
  BL_PRECISE float v = min(a, b) - e * e * inv4r;
  return v;
}
BL_FN float smaxQuadratic(float a, float b, float r, float inv4r) {
  BL_PRECISE float e = max(r - abs(a - b), 0.0f);
  BL_PRECISE float v = max(a, b) + e * e * inv4r;
  return v;
}

// f: running field before the edit, d: the edit's distance. Returns the running field after,
// saturated to [-sat, sat] (docs/DESIGN.md: saturation is what makes culling exact).
BL_FN float combineEdit(float f, float d, uint op, float r, float inv4r, float sat) {
  float b = op == BL_OP_SUBTRACT ? -d : d;
  float v;
  if (op == BL_OP_UNION) {
    v = r > 0.0f ? sminQuadratic(f, b, r, inv4r) : min(f, b);
  } else {
    v = r > 0.0f ? smaxQuadratic(f, b, r, inv4r) : max(f, b);
  }
  return clamp(v, -sat, sat);
}

// The field starts at +sat ("nothing here") and every edit of the list is applied in order.
BL_FN float applyEdit(float f, Edit e, vec3 p, float sat) {
  return combineEdit(f, editDistance(e, p), e.kind.y, e.transform.z, e.transform.w, sat);
}

// Interval form: f = (lo, hi) encloses the running field on a ball of radius `radius` around p,
// where the edit's distance lies in [d(p) - radius, d(p) + radius] (1-Lipschitz). Every combine
// op is monotone (non-decreasing in f; in d for union/intersect, non-increasing for subtract),
// so the ends map to the ends.
BL_FN vec2 applyEditInterval(vec2 f, Edit e, vec3 p, float radius, float sat) {
  float d = editDistance(e, p);
  uint op = e.kind.y;
  float dLo = op == BL_OP_SUBTRACT ? d + radius : d - radius;
  float dHi = op == BL_OP_SUBTRACT ? d - radius : d + radius;
  return vec2(combineEdit(f.x, dLo, op, e.transform.z, e.transform.w, sat),
              combineEdit(f.y, dHi, op, e.transform.z, e.transform.w, sat));
}

// Position of an integer half-voxel index (grid-relative). Exact while the index is < 2^24.
BL_FN vec3 halfVoxelPosition(uint hx, uint hy, uint hz, float halfVoxel) {
  return vec3(float(hx), float(hy), float(hz)) * halfVoxel;
}

// Stored sample: q = floor(clamp(f / band, -1, 1) * qmax + 0.5), qmax = 127 (8-bit) or 32767.
BL_FN int quantizeDistance(float f, float invBand, float qmax) {
  BL_PRECISE float s = clamp(f * invBand, -1.0f, 1.0f) * qmax + 0.5f;
  return int(floor(s));
}

BL_END
#endif  // BL_SDF_OPS_H
