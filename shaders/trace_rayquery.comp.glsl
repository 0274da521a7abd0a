#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_ray_query : require
// trace_rayquery — the render step's trace pass (C++ counterpart: core/render/render_image.cpp).
// One thread per pixel: a ray query over the TLAS (one instance of the leaf-brick AABB BLAS)
// yields candidate bricks in no particular order; each is clipped to its box and sphere-traced
// with the shared rules of lib/trace.h on hardware-filtered atlas samples, and a hit becomes a
// generated intersection, which shortens the ray for the candidates still to come. Candidates
// are unordered, so a march that ends PENDING (its refinement points into the next brick) is
// committed at its best point, as trace.h prescribes for ray queries. Shading matches
// core/render/shading.cpp (ported below: that file is C++ only).
#include "shared/bl_render.h"
// `sample` is a GLSL keyword (LevelConstants.sample in bl_types.h): rename it for GLSL.
#define sample sampleParams
#include "shared/bl_types.h"
#include "lib/trace.h"

layout(local_size_x = BL_TRACE_WG_X, local_size_y = BL_TRACE_WG_Y) in;

layout(push_constant) uniform TraceConstantsBlock { TraceConstants pc; };
layout(set = 0, binding = BL_TRACE_BINDING_TLAS) uniform accelerationStructureEXT tlas;
layout(set = 0, binding = BL_TRACE_BINDING_ATLAS) uniform sampler3D atlasTex;
layout(std430, set = 0, binding = BL_TRACE_BINDING_BRICKS) readonly buffer BricksBuffer { Brick bricks[]; };
layout(set = 0, binding = BL_TRACE_BINDING_COLOR, rgba8) uniform writeonly image2D colorOut;
layout(std430, set = 0, binding = BL_TRACE_BINDING_PIXELS) writeonly buffer PixelsBuffer { TracePixel pixels[]; };

#define kInf uintBitsToFloat(0x7f800000u)

// Interpolated distance (world units) of brick b at local sample coordinates u (clamped to the
// brick, like core/render/atlas_sampler.h). Texel centres sit at slot * 8 + s + 0.5.
float brickDistance(uint b, vec3 u) {
  uvec3 slot = uvec3(b % pc.size.z, (b / pc.size.z) % pc.size.w, b / (pc.size.z * pc.size.w));
  vec3 c = clamp(u, vec3(0.0f), vec3(float(BL_BRICK_CELLS)));
  vec3 texel = vec3(slot) * float(BL_BRICK_SAMPLES) + c + 0.5f;
  return textureLod(atlasTex, texel * pc.atlas.xyz, 0.0f).x * pc.depth.z;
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
  return vec3(float(bricks[b].coord.x * BL_BRICK_CELLS), float(bricks[b].coord.y * BL_BRICK_CELLS),
              float(bricks[b].coord.z * BL_BRICK_CELLS)) * pc.eye.w;
}

struct TraceHit {
  float t;      // kInf: no hit
  uint brick;
  uint steps;
};

// Traces o + t * dir for t in [tMin, tMax]. anyHit: stop at the first hit (shadow rays).
TraceHit traceRay(vec3 o, vec3 dir, float tMin, float tMax, bool anyHit) {
  TraceParams params = defaultTraceParams(pc.eye.w);
  const vec3 invDir = vec3(safeInverse(dir.x), safeInverse(dir.y), safeInverse(dir.z));
  const uint budget = pc.options.y;
  TraceHit hit;
  hit.t = kInf;
  hit.brick = 0xffffffffu;
  hit.steps = 0u;
  float tEnd = tMax;  // shortened by every generated intersection
  rayQueryEXT q;
  uint flags = anyHit ? gl_RayFlagsTerminateOnFirstHitEXT : gl_RayFlagsNoneEXT;
  rayQueryInitializeEXT(q, tlas, flags, 0xFFu, o, tMin, dir, tMax);
  while (rayQueryProceedEXT(q)) {
    if (rayQueryGetIntersectionTypeEXT(q, false) != gl_RayQueryCandidateIntersectionAABBEXT)
      continue;
    if (hit.steps + params.refineSteps >= budget) continue;  // out of budget: skip the rest
    uint b = uint(rayQueryGetIntersectionPrimitiveIndexEXT(q, false));
    vec3 lo = brickLo(b);
    vec3 hi = lo + float(BL_BRICK_CELLS) * pc.eye.w;
    vec2 span = rayBoxClip(o, invDir, lo, hi, tMin);
    span.y = min(span.y, tEnd);
    TraceParams p = params;
    p.maxSteps = min(p.maxSteps, budget - hit.steps - params.refineSteps);
    BrickMarch m = brickMarchBegin(span.x, span.y);
    while (brickMarchRunning(m))
      m = brickMarchStep(m, brickDistance(b, (o + dir * m.t - lo) * pc.atlas.w), p);
    hit.steps += m.steps;
    if ((m.state == BL_MARCH_HIT || m.state == BL_MARCH_PENDING) && m.bestHere != 0u &&
        m.tBest >= tMin && m.tBest <= tEnd) {
      rayQueryGenerateIntersectionEXT(q, m.tBest);
      tEnd = m.tBest;
      hit.t = m.tBest;
      hit.brick = b;
    }
  }
  return hit;
}

// ---- Shading: core/render/shading.cpp in GLSL ----
const vec3 kLightDir = vec3(-0.5209f, 0.8050f, 0.2841f);
const float kAmbient = 0.22f;
const vec3 kAlbedo = vec3(0.72f, 0.70f, 0.66f);
const float kStepsHeatmapScale = 48.0f;

vec3 skyColor(vec3 dir) {
  const vec3 horizon = vec3(0.78f, 0.84f, 0.92f), zenith = vec3(0.28f, 0.45f, 0.78f),
             below = vec3(0.42f, 0.45f, 0.50f);
  if (dir.y < 0.0f) return mix(horizon, below, min(-dir.y * 2.0f, 1.0f));
  return mix(horizon, zenith, sqrt(dir.y));
}

vec3 shadeSurface(vec3 n, float lit) {
  float diffuse = max(dot(n, kLightDir), 0.0f) * lit;
  float hemi = 0.5f + 0.5f * n.y;
  vec3 ambient = mix(vec3(0.6f, 0.55f, 0.5f), vec3(0.8f, 0.9f, 1.1f), hemi) * kAmbient;
  return kAlbedo * (vec3(1.0f, 0.95f, 0.88f) * diffuse + ambient);
}

vec3 heatColor(float x) {
  const vec3 stops[6] = vec3[6](vec3(0.0f), vec3(0.1f, 0.2f, 0.9f), vec3(0.1f, 0.85f, 0.9f),
                                vec3(0.95f, 0.9f, 0.1f), vec3(0.95f, 0.15f, 0.05f), vec3(1.0f));
  float s = clamp(x, 0.0f, 1.0f) * 5.0f;
  int i = min(int(s), 4);
  return mix(stops[i], stops[i + 1], s - float(i));
}

uint hash32(uint x) {  // lowbias32, as shading.cpp
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

vec3 brickColor(uvec3 c, vec3 n, vec3 local) {
  uint h = hash32(c.x * 73856093u ^ c.y * 19349663u ^ c.z * 83492791u);
  vec3 base = vec3(0.25f) + 0.7f * vec3(float(h & 255u), float((h >> 8) & 255u),
                                        float((h >> 16) & 255u)) / 255.0f;
  float lambert = 0.35f + 0.65f * max(dot(n, kLightDir), 0.0f);
  const float kEdge = 0.2f;
  bool edge = any(lessThan(local, vec3(kEdge))) || any(greaterThan(local, vec3(7.0f - kEdge)));
  return base * (lambert * (edge ? 0.25f : 1.0f));
}

vec3 toSrgb(vec3 v) {
  v = clamp(v, 0.0f, 1.0f);
  vec3 s = mix(1.055f * pow(v, vec3(1.0f / 2.4f)) - 0.055f, 12.92f * v,
               lessThanEqual(v, vec3(0.0031308f)));
  return floor(s * 255.0f + 0.5f) / 255.0f;
}

void main() {
  uvec2 px = gl_GlobalInvocationID.xy;
  if (px.x >= pc.size.x || px.y >= pc.size.y) return;
  // The ray through the pixel centre (core/render/camera.cpp: pixelDirection, in float here).
  float x = (2.0f * (float(px.x) + 0.5f) / float(pc.size.x) - 1.0f) * pc.forward.w;
  float y = (1.0f - 2.0f * (float(px.y) + 0.5f) / float(pc.size.y)) * pc.right.w;
  vec3 dir = normalize(pc.forward.xyz + x * pc.right.xyz + y * pc.up.xyz);
  vec3 eye = pc.eye.xyz;

  TraceHit hit = traceRay(eye, dir, 0.0f, 1.0e30f, false);
  bool isHit = hit.t < kInf;
  vec3 n = vec3(0.0f);
  vec3 local = vec3(0.0f);
  if (isHit) {
    local = (eye + dir * hit.t - brickLo(hit.brick)) * pc.atlas.w;
    n = brickNormal(hit.brick, local);
  }
  vec3 color;
  bool linear = false;
  bool shadowRay = false;
  uint view = pc.options.z;
  if (view == BL_VIEW_SHADED) {
    if (!isHit) {
      color = skyColor(dir);
    } else {
      float lit = 1.0f;
      if (pc.options.x != 0u && dot(n, kLightDir) > 0.0f) {
        shadowRay = true;
        vec3 so = eye + dir * hit.t + n * pc.up.w;
        if (traceRay(so, kLightDir, 0.0f, 1.0e30f, true).t < kInf) lit = 0.0f;
      }
      color = shadeSurface(n, lit);
    }
  } else if (view == BL_VIEW_NORMALS) {
    linear = true;
    color = isHit ? n * 0.5f + 0.5f : vec3(0.0f);
  } else if (view == BL_VIEW_DEPTH) {
    linear = true;
    float t01 = (hit.t - pc.depth.x) / (pc.depth.y - pc.depth.x);
    color = isHit ? vec3(1.0f - 0.85f * clamp(t01, 0.0f, 1.0f)) : vec3(0.0f);
  } else if (view == BL_VIEW_STEPS) {
    linear = true;
    color = heatColor(float(hit.steps) / kStepsHeatmapScale);
  } else {
    color = isHit ? brickColor(bricks[hit.brick].coord.xyz, n, local) : skyColor(dir);
  }
  vec3 encoded = linear ? floor(clamp(color, 0.0f, 1.0f) * 255.0f + 0.5f) / 255.0f : toSrgb(color);
  imageStore(colorOut, ivec2(px), vec4(encoded, 1.0f));
  uint i = px.y * pc.size.x + px.x;
  pixels[i].t = hit.t;
  pixels[i].brick = hit.brick;
  pixels[i].steps = hit.steps;
  pixels[i].flags = (isHit ? 1u : 0u) | (shadowRay ? 2u : 0u);
}
