// color.h — the running colour of the field (shared C++/GLSL): each edit's colour is blended
// into it with the weight its distance gets in the same combine (docs/DESIGN.md, "Colour").
//
// Channels are floats in 0..255 (the edits' RGBA8 colours unpacked without a division, so every
// device computes the same bits). For running value f and the edit's term b (d, or -d for
// subtract), with e = max(r - |f - b|, 0) as in sminQuadratic / smaxQuadratic:
//   the edit's term wins where it is the min (union) or the max (subtract, intersect);
//   weight w = 1 - e / (2r) where it wins, e / (2r) where it does not (hard ops: 1 or 0),
//   i.e. the classic h = clamp(0.5 + 0.5 (f - b) / r, 0, 1) of the smooth union, written from e
//   so that w is exactly 0 or 1 wherever |f - b| >= r: an edit the culling drops (e = 0, loses)
//   changes no bit of the colour, and an edit that restarts a list (e = 0, wins) sets it to its
//   own colour whatever came before.
//   colour' = colour * (1 - w) + edit colour * w, per channel.
#ifndef BL_COLOR_H
#define BL_COLOR_H
#include "sdf_ops.h"

BL_BEGIN

// The running colour before the first edit: white.
BL_CONST float kStartColor = 255.0f;

BL_FN float editColorWeight(float f, float d, uint op, float r, float inv4r) {
  float b = op == BL_OP_SUBTRACT ? -d : d;
  bool wins = op == BL_OP_UNION ? b < f : b > f;
  if (!(r > 0.0f)) return wins ? 1.0f : 0.0f;
  BL_PRECISE float e = max(r - abs(f - b), 0.0f);
  BL_PRECISE float h = 2.0f * e * inv4r;  // e / (2r)
  BL_PRECISE float w = wins ? 1.0f - h : h;
  return w;
}

// Channel `shift` (0, 8, 16) of an RGBA8 colour, 0..255.
BL_FN float colorChannel(uint rgba, uint shift) { return float((rgba >> shift) & 255u); }

BL_FN float blendChannel(float c, float edit, float w) {
  BL_PRECISE float v = c * (1.0f - w) + edit * w;
  return v;
}

// The colour after edit e (packed RGBA8 in e.kind.z) at running value f, the edit's distance d.
BL_FN vec3 blendEditColor(vec3 c, Edit e, float f, float d) {
  float w = editColorWeight(f, d, e.kind.y, e.transform.z, e.transform.w);
  return vec3(blendChannel(c.x, colorChannel(e.kind.z, 0u), w),
              blendChannel(c.y, colorChannel(e.kind.z, 8u), w),
              blendChannel(c.z, colorChannel(e.kind.z, 16u), w));
}

// Stored colour: RGBA8, each channel floor(clamp(c, 0, 255) + 0.5), alpha 255.
BL_FN uint packStoredColor(vec3 c) {
  uint r = uint(floor(clamp(c.x, 0.0f, 255.0f) + 0.5f));
  uint g = uint(floor(clamp(c.y, 0.0f, 255.0f) + 0.5f));
  uint b = uint(floor(clamp(c.z, 0.0f, 255.0f) + 0.5f));
  return r | (g << 8u) | (b << 16u) | (255u << 24u);
}

BL_END
#endif  // BL_COLOR_H
