// sdf_shapes.h — signed distance of every primitive in its local frame (shared C++/GLSL).
// Each formula is an exact Euclidean distance (hence 1-Lipschitz), and each shape lies inside
// the local bounding box given by core/shapes.cpp: culling and the brick test rely on both.
// Parameters arrive in evaluation form (Edit.params), see docs/FORMATS.md.
#ifndef BL_SDF_SHAPES_H
#define BL_SDF_SHAPES_H
#include "../shared/bl_config.h"
#include "../shared/bl_types.h"

BL_BEGIN

BL_FN float maxComponent(vec3 v) { return max(v.x, max(v.y, v.z)); }

// radius r = a.x
BL_FN float sdSphere(vec3 p, vec4 a) { return blLength(p) - a.x; }

// a.xyz: half extents minus rounding, a.w: rounding radius.
BL_FN float sdBox(vec3 p, vec4 a) {
  vec3 q = abs(p) - vec3(a.x, a.y, a.z);
  return blLength(max(q, 0.0f)) + min(maxComponent(q), 0.0f) - a.w;
}

// Torus around the local Y axis: a.x major radius, a.y minor radius.
BL_FN float sdTorus(vec3 p, vec4 a) {
  vec2 q = vec2(blLength(vec2(p.x, p.z)) - a.x, p.y);
  return blLength(q) - a.y;
}

// Capsule along Y: segment from y = -a.x to y = +a.x (a.x half height), radius a.y.
BL_FN float sdCapsule(vec3 p, vec4 a) {
  vec3 q = vec3(p.x, p.y - clamp(p.y, -a.x, a.x), p.z);
  return blLength(q) - a.y;
}

// Capped cylinder along Y: a.x half height, a.y radius.
BL_FN float sdCylinder(vec3 p, vec4 a) {
  vec2 d = abs(vec2(blLength(vec2(p.x, p.z)), p.y)) - vec2(a.y, a.x);
  return min(max(d.x, d.y), 0.0f) + blLength(max(d, 0.0f));
}

// Capped cone along Y: a.x half height h, a.y radius at y = -h, a.z radius at y = +h,
// a.w = 1 / ((a.z - a.y)^2 + (2h)^2) (precomputed so no division happens per sample).
BL_FN float sdCone(vec3 p, vec4 a) {
  float h = a.x;
  vec2 q = vec2(blLength(vec2(p.x, p.z)), p.y);
  vec2 k1 = vec2(a.z, h);
  vec2 k2 = vec2(a.z - a.y, 2.0f * h);
  float rEnd = q.y < 0.0f ? a.y : a.z;
  vec2 ca = vec2(q.x - min(q.x, rEnd), abs(q.y) - h);
  vec2 cb = q - k1 + k2 * clamp(blDot(k1 - q, k2) * a.w, 0.0f, 1.0f);
  float s = (cb.x < 0.0f && ca.y < 0.0f) ? -1.0f : 1.0f;
  return s * blSqrt(min(blDot(ca, ca), blDot(cb, cb)));
}

// Regular octahedron |x|+|y|+|z| = a.x (a.x: centre-to-vertex distance), exact distance.
BL_FN float sdOctahedron(vec3 p, vec4 a) {
  vec3 q = abs(p);
  float s = a.x;
  float m = q.x + q.y + q.z - s;
  vec3 r;
  if (3.0f * q.x < m) {
    r = q;
  } else if (3.0f * q.y < m) {
    r = vec3(q.y, q.z, q.x);
  } else if (3.0f * q.z < m) {
    r = vec3(q.z, q.x, q.y);
  } else {
    return m * 0.57735027f;
  }
  float k = clamp(0.5f * (r.z - r.y + s), 0.0f, s);
  return blLength(vec3(r.x, r.y - s + k, r.z - k));
}

// Box frame: a.xyz half extents, a.w edge thickness (half width of the bars).
BL_FN float sdBoxFrameArm(vec3 v) { return blLength(max(v, 0.0f)) + min(maxComponent(v), 0.0f); }
BL_FN float sdBoxFrame(vec3 p, vec4 a) {
  vec3 b = abs(p) - vec3(a.x, a.y, a.z);
  float e = a.w;
  vec3 q = abs(b + e) - e;
  float d0 = sdBoxFrameArm(vec3(b.x, q.y, q.z));
  float d1 = sdBoxFrameArm(vec3(q.x, b.y, q.z));
  float d2 = sdBoxFrameArm(vec3(q.x, q.y, b.z));
  return min(min(d0, d1), d2);
}

BL_FN float shapeDistance(uint shape, vec3 p, vec4 a) {
  if (shape == BL_SHAPE_SPHERE) return sdSphere(p, a);
  if (shape == BL_SHAPE_BOX) return sdBox(p, a);
  if (shape == BL_SHAPE_TORUS) return sdTorus(p, a);
  if (shape == BL_SHAPE_CAPSULE) return sdCapsule(p, a);
  if (shape == BL_SHAPE_CYLINDER) return sdCylinder(p, a);
  if (shape == BL_SHAPE_CONE) return sdCone(p, a);
  if (shape == BL_SHAPE_OCTAHEDRON) return sdOctahedron(p, a);
  return sdBoxFrame(p, a);
}

BL_END
#endif  // BL_SDF_SHAPES_H
