// trace_common.glsl — what the render step's three trace paths share (GLSL only): the bindings
// and push constants of core/render/render_step.h (all but the structure a path walks: the
// includer declares its TLAS or cell table), hardware-filtered atlas samples, the camera ray,
// and the per-view colour of each pixel (the formulas: lib/shading.h, as the CPU's). Includers:
// trace_rayquery.comp.glsl (ray query in a compute shader), trace_pipeline.*.glsl (a
// ray-tracing pipeline) and trace_compute.comp.glsl (compute only: a DDA over a cell table).
// The includer defines shadowRayHits() (declared below) and calls writePixel() with its
// primary hit. With BL_TRACE_LOD (trace_compute) it has declared, before including this file,
// the LOD bricks `coarseBricks[]` and `uint traceLeafCount()`: brick index b >= traceLeafCount()
// is then coarse brick b - traceLeafCount() (its samples at atlas slot b, core/passes/pass_list.h).
#include "shared/bl_render.h"
#include "shared/bl_types.h"
#include "lib/trace.h"
#include "lib/albedo.h"
#include "lib/shading.h"

layout(push_constant) uniform TraceConstantsBlock { TraceConstants pc; };
layout(set = 0, binding = BL_SLOT_ATLAS_TEXTURE) uniform sampler3D atlasTex;
layout(std430, set = 0, binding = BL_SLOT_SRC_BRICKS) readonly buffer BricksBuffer { Brick bricks[]; };
layout(std430, set = 0, binding = BL_SLOT_SRC_COLORS) readonly buffer AlbedoBuffer { uint albedoColors[]; };
layout(set = 0, binding = BL_SLOT_PICTURE, rgba8) uniform writeonly image2D colorOut;
layout(std430, set = 0, binding = BL_SLOT_PIXELS) writeonly buffer PixelsBuffer { TracePixel pixels[]; };

#define kInf uintBitsToFloat(0x7f800000u)

// Brick b's record and sample spacing: a leaf's, or with LOD a coarse brick's (4 leaf voxels).
#ifdef BL_TRACE_LOD
bool isCoarse(uint b) { return b >= traceLeafCount(); }
// (Field by field: glslang's struct copy from two differently laid-out blocks fails spirv-opt.)
Brick brickRecord(uint b) {
  Brick r;
  if (isCoarse(b)) {
    r.coord = coarseBricks[b - traceLeafCount()].coord;
    r.list = coarseBricks[b - traceLeafCount()].list;
  } else {
    r.coord = bricks[b].coord;
    r.list = bricks[b].list;
  }
  return r;
}
#else
bool isCoarse(uint b) { return false; }
Brick brickRecord(uint b) { return bricks[b]; }
#endif
float brickVoxel(uint b) { return isCoarse(b) ? BL_LOD_COARSE_VOXELS * pc.voxelSize : pc.voxelSize; }
float brickInvVoxel(uint b) {
  return isCoarse(b) ? pc.invVoxelSize * (1.0f / BL_LOD_COARSE_VOXELS) : pc.invVoxelSize;
}

// Interpolated distance (world units) of brick b at local sample coordinates u (clamped to the
// brick, like core/render/atlas_sampler.h); a coarse brick's samples are stored over its own
// band. Texel centres sit at slot * 8 + s + 0.5.
float brickDistance(uint b, vec3 u) {
  uvec3 slot = uvec3(b % pc.atlasSlotsX, (b / pc.atlasSlotsX) % pc.atlasSlotsY, b / (pc.atlasSlotsX * pc.atlasSlotsY));
  vec3 c = clamp(u, vec3(0.0f), vec3(float(BL_BRICK_CELLS)));
  vec3 texel = vec3(slot) * float(BL_BRICK_SAMPLES) + c + 0.5f;
  return textureLod(atlasTex, texel * pc.invAtlasExtent, 0.0f).x *
         (isCoarse(b) ? pc.coarseBand : pc.band);
}

vec3 brickNormal(uint b, vec3 u) {
  const float h = 0.5f;  // half stencil, voxels (as AtlasSampler::normal)
  vec3 c = gradientStencilCentre(u, h);
  return normalFromDifferences(
      brickDistance(b, vec3(c.x + h, c.y, c.z)), brickDistance(b, vec3(c.x - h, c.y, c.z)),
      brickDistance(b, vec3(c.x, c.y + h, c.z)), brickDistance(b, vec3(c.x, c.y - h, c.z)),
      brickDistance(b, vec3(c.x, c.y, c.z + h)), brickDistance(b, vec3(c.x, c.y, c.z - h)));
}

vec3 brickLo(uint b) {
  uvec4 c = brickRecord(b).coord;
  return vec3(float(c.x * BL_BRICK_CELLS), float(c.y * BL_BRICK_CELLS),
              float(c.z * BL_BRICK_CELLS)) * brickVoxel(b);
}

struct TraceHit {
  float t;      // kInf: no hit
  uint brick;
  uint steps;
};

// ---- The march over candidate bricks in increasing entry order (trace_rayquery and
// trace_compute: their candidates differ, the rules of cpu_tracer.cpp are these) ----

// Candidate keys: entry t, then brick index (unique keys).
bool keyLess(float ta, uint ba, float tb, uint bb) { return ta < tb || (ta == tb && ba < bb); }

// Inserts key (t, b) into the sorted window keyT/keyB of `count` keys (count < BL_TRACE_WINDOW).
#define BL_TRACE_WINDOW 16
void windowInsert(inout float keyT[BL_TRACE_WINDOW], inout uint keyB[BL_TRACE_WINDOW], uint count,
                  float t, uint b) {
  uint i = count;  // insertion sort
  while (i > 0u && keyLess(t, b, keyT[i - 1u], keyB[i - 1u])) {
    keyT[i] = keyT[i - 1u];
    keyB[i] = keyB[i - 1u];
    --i;
  }
  keyT[i] = t;
  keyB[i] = b;
}

// Offers key (t, b) to the sorted window of `count` keys: inserted if there is room, or in
// place of the farthest key if nearer than it. Returns BL_WINDOW_INSERTED, BL_WINDOW_DROPPED
// (inserted, the farthest left out) or BL_WINDOW_REJECTED (left out itself); the last two
// mean the ray needs another window after this one.
#define BL_WINDOW_INSERTED 0u
#define BL_WINDOW_DROPPED 1u
#define BL_WINDOW_REJECTED 2u
uint windowOffer(inout float keyT[BL_TRACE_WINDOW], inout uint keyB[BL_TRACE_WINDOW],
                 inout uint count, float t, uint b) {
  uint result = BL_WINDOW_INSERTED;
  if (count == BL_TRACE_WINDOW) {
    if (!keyLess(t, b, keyT[count - 1u], keyB[count - 1u])) return BL_WINDOW_REJECTED;
    --count;  // drop the farthest
    result = BL_WINDOW_DROPPED;
  }
  windowInsert(keyT, keyB, count, t, b);
  ++count;
  return result;
}

struct RayMarch {
  TraceHit hit;      // steps so far; t and brick set by rayMarchEnd
  BrickMarch last;   // the last brick's march (PENDING: continue it in the next brick)
  bool pending;
  bool done;         // hit, or out of budget
  float fallbackT;   // the best hit point so far (a PENDING refinement's, or the hit)
  uint fallbackBrick;
};

RayMarch rayMarchBegin() {
  RayMarch r;
  r.hit.t = kInf;
  r.hit.brick = 0xffffffffu;
  r.hit.steps = 0u;
  r.last = brickMarchBegin(1.0f, 0.0f);  // state LEFT: nothing pending
  r.pending = false;
  r.done = false;
  r.fallbackT = 0.0f;
  r.fallbackBrick = 0xffffffffu;
  return r;
}

// Marches candidate brick b of the ray o + t * dir, t in [tMin, tMax] (invDir = safeInverse of
// dir), after the bricks marched before it (cpu_tracer.cpp's visitBrick). `params`: the
// thresholds of b's level (defaultTraceParams(brickVoxel(b))).
void rayMarchBrick(inout RayMarch r, uint b, vec3 o, vec3 dir, vec3 invDir, float tMin,
                   float tMax, TraceParams params) {
  const uint budget = pc.maxSteps;
  const uint refine = params.refineSteps;
  if (r.hit.steps + refine >= budget) {  // out of budget: stop (a miss unless pending)
    r.done = true;
    return;
  }
  vec3 lo = brickLo(b);
  const float invVoxel = brickInvVoxel(b);
  vec2 span = rayBoxClip(o, invDir, lo, lo + float(BL_BRICK_CELLS) * brickVoxel(b), tMin);
  span.y = min(span.y, tMax);
  TraceParams p = params;
  p.maxSteps = min(p.maxSteps, budget - r.hit.steps - refine);
  BrickMarch m = brickMarchContinue(r.last, span.x, span.y);
  while (brickMarchRunning(m))
    m = brickMarchStep(m, brickDistance(b, (o + dir * m.t - lo) * invVoxel), p);
  r.hit.steps += m.steps;
  if (m.state == BL_MARCH_LEFT) return;  // (a missed box keeps an earlier pending hit)
  if ((m.state == BL_MARCH_HIT || m.state == BL_MARCH_PENDING) && m.bestHere != 0u) {
    r.fallbackT = m.tBest;
    r.fallbackBrick = b;
  }
  if (m.state == BL_MARCH_PENDING) {
    r.last = m;
    r.pending = true;
    return;
  }
  r.pending = false;
  r.done = true;
}

TraceHit rayMarchEnd(RayMarch r) {
  TraceHit hit = r.hit;
  if ((r.done || r.pending) && r.fallbackBrick != 0xffffffffu) {
    hit.t = r.fallbackT;
    hit.brick = r.fallbackBrick;
  }
  return hit;
}

// The ray through the pixel centre (core/render/camera.cpp: pixelDirection, in float here).
vec3 pixelRay(uvec2 px) {
  float x = (2.0f * (float(px.x) + 0.5f) / float(pc.width) - 1.0f) * pc.tanHalfFovX;
  float y = (1.0f - 2.0f * (float(px.y) + 0.5f) / float(pc.height)) * pc.tanHalfFovY;
  vec3 dir = normalize(pc.forward + x * pc.right + y * pc.up);
  return dir;
}

// ---- Shading (lib/shading.h; the view switch as core/render/render_image.cpp) ----

// The stored colour at local coordinates u of brick b (shaders/lib/albedo.h), or kAlbedo when
// the build stored none (pc.color = 0).
vec3 surfaceAlbedo(uint b, vec3 u) {
  if (pc.color == 0u) return kAlbedo;
  uint cx = albedoCorner(u.x), cy = albedoCorner(u.y), cz = albedoCorner(u.z);
  uint base = b * BL_BRICK_SAMPLE_COUNT;
  uint c[8];
  for (uint k = 0u; k < 8u; ++k) c[k] = albedoColors[base + albedoSampleIndex(cx, cy, cz, k)];
  vec3 f = vec3(albedoFraction(u.x, cx), albedoFraction(u.y, cy), albedoFraction(u.z, cz));
  return mixAlbedo(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], f);
}

// True when the ray o + t * dir (t > 0) hits any brick surface: the includer's trace.
bool shadowRayHits(vec3 o, vec3 dir);
// LOD: how far the ray being traced has come from the eye before its origin (a shadow ray: the
// primary hit's t), for its pixel's footprint (lib/trace.h lodUseCoarse).
float lodTravelled = 0.0f;

// Shades pixel px (primary ray direction dir, its hit) and writes the colour image and the
// per-pixel buffer.
void writePixel(uvec2 px, vec3 dir, TraceHit hit) {
  vec3 eye = pc.eye;
  bool isHit = hit.t < kInf;
  vec3 n = vec3(0.0f);
  vec3 local = vec3(0.0f);
  if (isHit) {
    local = (eye + dir * hit.t - brickLo(hit.brick)) * brickInvVoxel(hit.brick);
    n = brickNormal(hit.brick, local);
  }
  vec3 color;
  bool linear = false;
  bool shadowRay = false;
  uint view = pc.view;
  if (view == BL_VIEW_SHADED) {
    if (!isHit) {
      color = skyColor(dir);
    } else {
      float lit = 1.0f;
      if (pc.shadows != 0u && dot(n, kLightDir) > 0.0f) {
        shadowRay = true;
        vec3 so = eye + dir * hit.t + n * pc.shadowOffset;
        lodTravelled = hit.t;
        if (shadowRayHits(so, kLightDir)) lit = 0.0f;
      }
      color = shadeSurface(n, lit, surfaceAlbedo(hit.brick, local));
    }
  } else if (view == BL_VIEW_NORMALS) {
    linear = true;
    color = isHit ? normalColor(n) : vec3(0.0f);
  } else if (view == BL_VIEW_DEPTH) {
    linear = true;
    float t01 = (hit.t - pc.depthNear) / (pc.depthFar - pc.depthNear);
    color = isHit ? depthColor(t01) : vec3(0.0f);
  } else if (view == BL_VIEW_STEPS) {
    linear = true;
    color = heatColor(float(hit.steps) / kStepsHeatmapScale);
  } else if (view == BL_VIEW_ALBEDO) {
    color = isHit ? surfaceAlbedo(hit.brick, local) : skyColor(dir);
  } else if (view == BL_VIEW_EDITS) {
    linear = isHit;  // a data view, as steps; the sky of a miss keeps the sRGB curve (as the CPU)
    color = isHit ? heatColor(float(brickRecord(hit.brick).list.y) / kEditsHeatmapScale) : skyColor(dir);
  } else if (view == BL_VIEW_LEVEL) {
    color = isHit ? levelColor(isCoarse(hit.brick) ? 1u : 0u, n) : skyColor(dir);
  } else if (isHit) {  // BL_VIEW_BRICKS
    uvec4 c = brickRecord(hit.brick).coord;
    color = brickColor(c.x, c.y, c.z, n, local);
  } else {
    color = skyColor(dir);
  }
  vec3 encoded = linear ? vec3(unorm8(color.x), unorm8(color.y), unorm8(color.z)) / 255.0f
                        : vec3(srgb8(color.x), srgb8(color.y), srgb8(color.z)) / 255.0f;
  imageStore(colorOut, ivec2(px), vec4(encoded, 1.0f));
  uint i = px.y * pc.width + px.x;
  pixels[i].t = hit.t;
  pixels[i].brick = hit.brick;
  pixels[i].steps = hit.steps;
  pixels[i].flags = (isHit ? 1u : 0u) | (shadowRay ? 2u : 0u);
}
