// shading.h — how a traced pixel becomes a colour (shared C++/GLSL): the light, the sky, the
// lit surface and the colours of the debug views, written once for the CPU renderer
// (core/render/render_image.cpp) and the GPU trace paths (shaders/trace_common.glsl). Colours are
// linear RGB 0..1 until srgb8 / unorm8 turn them into 8-bit codes.
//
// Two built-ins stay the device's on the GPU and the C++ library's on the CPU, as they were
// when each side had its own copy of these formulas, so that writing them once changed no
// pixel on either side:
//   shadingMix  GLSL: the built-in mix() (FMix is not among the ops that spirv_no_contraction
//               decorates, so each driver rounds it its own way); C++: a + (b - a) t (not
//               glm::mix, x (1 - a) + y a: GlmLang.MixIsNotShadingMix).
//   shadingPow  GLSL: the built-in pow(); C++: std::pow. Only the sRGB curve uses it.
// Their last bits may differ between the sides (tests/conformance compares GPU and CPU images
// within a tolerance); making them agree could change GPU pixels, so it is a change of its own.
#ifndef BL_SHADING_H
#define BL_SHADING_H
#include "../shared/bl_lang.h"

BL_BEGIN

#ifdef __cplusplus
BL_FN vec3 shadingMix(vec3 a, vec3 b, float t) { return a + (b - a) * t; }
BL_FN float shadingPow(float x, float y) { return std::pow(x, y); }
#else
vec3 shadingMix(vec3 a, vec3 b, float t) { return mix(a, b, t); }
float shadingPow(float x, float y) { return pow(x, y); }
#endif

// The one directional light (unit vector towards the light) and the ambient term.
// From the upper left of the default view (which looks from +x +z), so shadows fall to the
// right, in view.
BL_CONST vec3 kLightDir = vec3(-0.5209f, 0.8050f, 0.2841f);  // normalize(-0.55, 0.85, 0.3)
BL_CONST float kAmbient = 0.22f;
// The albedo of an atlas without colours (build --no-color); with colours, the stored colour
// interpolated at the hit (albedo.h).
BL_CONST vec3 kAlbedo = vec3(0.72f, 0.70f, 0.66f);
// Steps view: step counts map onto the colour ramp from 0 to this many steps (saturating).
BL_CONST float kStepsHeatmapScale = 48.0f;
// Edits view (the seed's heatmap): edits evaluated by the hit brick, 0 .. this many (saturating).
BL_CONST float kEditsHeatmapScale = 64.0f;
// Bricks view: the surface is darkened within this many voxels of a brick face.
BL_CONST float kBrickEdgeVoxels = 0.2f;

// Background: a vertical gradient from the horizon to the zenith (below the horizon: ground).
BL_FN vec3 skyColor(vec3 dir) {
  BL_CONST vec3 horizon = vec3(0.78f, 0.84f, 0.92f);
  BL_CONST vec3 zenith = vec3(0.28f, 0.45f, 0.78f);
  BL_CONST vec3 below = vec3(0.42f, 0.45f, 0.50f);
  if (dir.y < 0.0f) return shadingMix(horizon, below, min(-dir.y * 2.0f, 1.0f));
  return shadingMix(horizon, zenith, sqrt(dir.y));
}

// Lambert + ambient (with a sky/ground hemisphere tint); lit = 0 in shadow.
BL_FN vec3 shadeSurface(vec3 n, float lit, vec3 albedo) {
  float diffuse = max(dot(n, kLightDir), 0.0f) * lit;
  // Hemisphere ambient: more from the sky above than from the ground below.
  float hemi = 0.5f + 0.5f * n.y;
  vec3 ambient = shadingMix(vec3(0.6f, 0.55f, 0.5f), vec3(0.8f, 0.9f, 1.1f), hemi) * kAmbient;
  return albedo * (vec3(1.0f, 0.95f, 0.88f) * diffuse + ambient);
}

BL_FN vec3 normalColor(vec3 n) { return n * 0.5f + 0.5f; }

// t01: 0 near (white) .. 1 far (dark grey); misses are black (the caller's).
BL_FN vec3 depthColor(float t01) { return vec3(1.0f - 0.85f * clamp(t01, 0.0f, 1.0f)); }

// Stop i (0..5) of the heat ramp: black, blue, cyan, yellow, red, white.
BL_FN vec3 heatStop(int i) {
  if (i == 0) return vec3(0.0f);
  if (i == 1) return vec3(0.1f, 0.2f, 0.9f);
  if (i == 2) return vec3(0.1f, 0.85f, 0.9f);
  if (i == 3) return vec3(0.95f, 0.9f, 0.1f);
  if (i == 4) return vec3(0.95f, 0.15f, 0.05f);
  return vec3(1.0f);
}

// 0 (no steps) .. 1 (kStepsHeatmapScale steps or more) along the heat ramp, linear per segment.
BL_FN vec3 heatColor(float x01) {
  float s = clamp(x01, 0.0f, 1.0f) * 5.0f;  // 5 segments between the 6 stops
  int i = int(s) < 4 ? int(s) : 4;
  return shadingMix(heatStop(i), heatStop(i + 1), s - float(i));
}

BL_FN uint shadingHash(uint x) {  // lowbias32 (Chris Wellons)
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}

// Whether local coordinate u (voxels, 0..7) lies within kBrickEdgeVoxels of a brick face.
BL_FN bool nearBrickFace(float u) { return u < kBrickEdgeVoxels || u > 7.0f - kBrickEdgeVoxels; }

// A stable pseudo-random colour per brick coordinate (cx, cy, cz), lit by a wrapped Lambert;
// dark lines where the surface crosses a brick face (`local`: the hit in the brick's voxels).
BL_FN vec3 brickColor(uint cx, uint cy, uint cz, vec3 n, vec3 local) {
  uint h = shadingHash(cx * 73856093u ^ cy * 19349663u ^ cz * 83492791u);
  vec3 base = vec3(0.25f + 0.7f * float(h & 255u) / 255.0f,
                   0.25f + 0.7f * float((h >> 8u) & 255u) / 255.0f,
                   0.25f + 0.7f * float((h >> 16u) & 255u) / 255.0f);
  float lambert = 0.35f + 0.65f * max(dot(n, kLightDir), 0.0f);
  bool edge = nearBrickFace(local.x) || nearBrickFace(local.y) || nearBrickFace(local.z);
  return base * (lambert * (edge ? 0.25f : 1.0f));
}

// The level view: a colour per hierarchy level above the leaves that the hit sampled (0: a leaf
// brick, 1: a coarse brick, LOD), lit by a wrapped Lambert.
BL_FN vec3 levelColor(uint levelsUp, vec3 n) {
  vec3 base = levelsUp == 0u ? vec3(0.30f, 0.65f, 0.95f) : vec3(0.95f, 0.55f, 0.20f);
  float lambert = 0.35f + 0.65f * max(dot(n, kLightDir), 0.0f);
  return base * lambert;
}

// Linear 0..1 -> the 8-bit sRGB code 0..255, as a float (the standard piecewise curve; values
// clamp).
BL_FN float srgb8(float v) {
  float c = clamp(v, 0.0f, 1.0f);
  float s = c <= 0.0031308f ? 12.92f * c : 1.055f * shadingPow(c, 1.0f / 2.4f) - 0.055f;
  return floor(s * 255.0f + 0.5f);
}

// Linear 0..1 -> the 8-bit code 0..255 without the sRGB curve (data views: normals, depth,
// steps, edits), as a float.
BL_FN float unorm8(float v) { return floor(clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

BL_END
#endif  // BL_SHADING_H
