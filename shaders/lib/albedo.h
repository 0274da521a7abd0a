// albedo.h — the surface colour at a point of a leaf brick: trilinear in the brick's stored
// RGBA8 colours (shaders/lib/color.h), as linear RGB 0..1 (shared C++/GLSL: the CPU renderer and
// both GPU trace paths). `local` is the point in the brick's voxel units (0..7 per axis);
// the cell is the one holding it, clamped into the brick.
#ifndef BL_ALBEDO_H
#define BL_ALBEDO_H
#include "../shared/bl_lang.h"

BL_BEGIN

// Lower corner (0..6) of the cell holding coordinate v along one axis, and the fraction in it.
BL_FN uint albedoCorner(float v) { return uint(clamp(floor(v), 0.0f, 6.0f)); }
BL_FN float albedoFraction(float v, uint corner) { return clamp(v - float(corner), 0.0f, 1.0f); }

// Sample index (x + 8 y + 64 z) of the cell's corner k (bit 0: +x, bit 1: +y, bit 2: +z).
BL_FN uint albedoSampleIndex(uint cx, uint cy, uint cz, uint k) {
  return (cx + (k & 1u)) + 8u * (cy + ((k >> 1u) & 1u)) + 64u * (cz + ((k >> 2u) & 1u));
}

BL_FN vec3 unpackAlbedo(uint c) {
  return vec3(float(c & 255u), float((c >> 8u) & 255u), float((c >> 16u) & 255u)) *
         (1.0f / 255.0f);
}

BL_FN vec3 lerpAlbedo(vec3 a, vec3 b, float t) { return a + (b - a) * t; }

// Trilinear mix of the cell's corner colours c0..c7 (corner k as above) at fractions f.
BL_FN vec3 mixAlbedo(uint c0, uint c1, uint c2, uint c3, uint c4, uint c5, uint c6, uint c7,
                     vec3 f) {
  vec3 x00 = lerpAlbedo(unpackAlbedo(c0), unpackAlbedo(c1), f.x);
  vec3 x10 = lerpAlbedo(unpackAlbedo(c2), unpackAlbedo(c3), f.x);
  vec3 x01 = lerpAlbedo(unpackAlbedo(c4), unpackAlbedo(c5), f.x);
  vec3 x11 = lerpAlbedo(unpackAlbedo(c6), unpackAlbedo(c7), f.x);
  return lerpAlbedo(lerpAlbedo(x00, x10, f.y), lerpAlbedo(x01, x11, f.y), f.z);
}

BL_END
#endif  // BL_ALBEDO_H
