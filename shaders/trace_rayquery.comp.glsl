#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_ray_query : require
// trace_rayquery — the render step's trace pass (C++ counterpart: core/render/render_image.cpp).
// One thread per pixel: a ray query over the TLAS (one instance of the leaf-brick AABB BLAS)
// yields candidate bricks in no particular order; they are sorted by entry t (in windows of
// the nearest BL_TRACE_WINDOW) and each is clipped to its box and sphere-traced in order with
// the shared rules of lib/trace.h on hardware-filtered atlas samples, exactly as the CPU
// tracer does (a PENDING refinement continues into the next brick), so GPU and CPU depths agree
// even at grazing incidence. Generated intersections only shorten a window's query.
// Shading matches core/render/shading.cpp (ported below: that file is C++ only).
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

// Candidate bricks per window: the ray query's candidates arrive unordered, so each window keeps
// the BL_TRACE_WINDOW nearest not yet marched (by entry t, then brick index: unique keys), sorted;
// they are marched in order exactly as the CPU tracer's DDA visits them (cpu_tracer.cpp), a
// PENDING refinement continuing into the next brick. A ray with more bricks than fit takes
// another window (another ray query) after the last key marched. A full window shortens its
// query with a generated intersection at its farthest key, so the traversal culls the rest.
#define BL_TRACE_WINDOW 16
#define BL_TRACE_MAX_WINDOWS 64

bool keyLess(float ta, uint ba, float tb, uint bb) { return ta < tb || (ta == tb && ba < bb); }

// Traces o + t * dir for t in [tMin, tMax], with the CPU tracer's rules.
TraceHit traceRay(vec3 o, vec3 dir, float tMin, float tMax) {
  TraceParams params = defaultTraceParams(pc.eye.w);
  const vec3 invDir = vec3(safeInverse(dir.x), safeInverse(dir.y), safeInverse(dir.z));
  const uint budget = pc.options.y;
  const uint refine = params.refineSteps;
  TraceHit hit;
  hit.t = kInf;
  hit.brick = 0xffffffffu;
  hit.steps = 0u;
  BrickMarch last = brickMarchBegin(1.0f, 0.0f);  // state LEFT: nothing pending
  bool pending = false, done = false;
  float fallbackT = 0.0f;
  uint fallbackBrick = 0xffffffffu;
  float lastT = -kInf;  // key of the last brick marched
  uint lastB = 0u;
  float keyT[BL_TRACE_WINDOW];
  uint keyB[BL_TRACE_WINDOW];
  for (uint window = 0u; window < BL_TRACE_MAX_WINDOWS && !done; ++window) {
    uint count = 0u;
    bool more = false;  // a candidate did not fit this window
    rayQueryEXT q;
    // Later windows skip boxes that end before the last key marched (all of them were seen).
    rayQueryInitializeEXT(q, tlas, gl_RayFlagsNoneEXT, 0xFFu, o, max(tMin, lastT), dir, tMax);
    while (rayQueryProceedEXT(q)) {
      if (rayQueryGetIntersectionTypeEXT(q, false) != gl_RayQueryCandidateIntersectionAABBEXT)
        continue;
      uint b = uint(rayQueryGetIntersectionPrimitiveIndexEXT(q, false));
      vec3 lo = brickLo(b);
      vec2 span = rayBoxClip(o, invDir, lo, lo + float(BL_BRICK_CELLS) * pc.eye.w, tMin);
      if (span.x > min(span.y, tMax) || !keyLess(lastT, lastB, span.x, b)) continue;
      if (count == BL_TRACE_WINDOW) {
        more = true;
        if (!keyLess(span.x, b, keyT[count - 1u], keyB[count - 1u])) continue;
        --count;  // drop the farthest
      }
      uint i = count;  // insertion sort
      while (i > 0u && keyLess(span.x, b, keyT[i - 1u], keyB[i - 1u])) {
        keyT[i] = keyT[i - 1u];
        keyB[i] = keyB[i - 1u];
        --i;
      }
      keyT[i] = span.x;
      keyB[i] = b;
      ++count;
      // A full window needs no box entering beyond its farthest key: committing a generated
      // intersection there lets the traversal cull them (the next window finds them again).
      // commitT is a phi (two reaching values) so that spirv-cross declares it as a variable _N
      // in the HLSL: Debian's spirv-cross prints CommitProceduralPrimitiveHit's argument as the
      // bare SPIR-V id N, which shaders/fix_hlsl.cmake then rewrites into that name. Entry
      // distances are >= 0, so the -1 only marks "window not full".
      float commitT = -1.0f;
      if (count == BL_TRACE_WINDOW) commitT = keyT[count - 1u];
      if (commitT >= 0.0f && commitT <= rayQueryGetIntersectionTEXT(q, true)) {
        rayQueryGenerateIntersectionEXT(q, commitT);
        more = true;
      }
    }
    for (uint k = 0u; k < count && !done; ++k) {
      uint b = keyB[k];
      lastT = keyT[k];
      lastB = b;
      if (hit.steps + refine >= budget) {  // out of budget: stop (a miss unless pending)
        done = true;
        break;
      }
      vec3 lo = brickLo(b);
      vec2 span = rayBoxClip(o, invDir, lo, lo + float(BL_BRICK_CELLS) * pc.eye.w, tMin);
      span.y = min(span.y, tMax);
      TraceParams p = params;
      p.maxSteps = min(p.maxSteps, budget - hit.steps - refine);
      BrickMarch m = brickMarchContinue(last, span.x, span.y);
      while (brickMarchRunning(m))
        m = brickMarchStep(m, brickDistance(b, (o + dir * m.t - lo) * pc.atlas.w), p);
      hit.steps += m.steps;
      if (m.state == BL_MARCH_LEFT) continue;  // (a missed box keeps an earlier pending hit)
      if ((m.state == BL_MARCH_HIT || m.state == BL_MARCH_PENDING) && m.bestHere != 0u) {
        fallbackT = m.tBest;
        fallbackBrick = b;
      }
      if (m.state == BL_MARCH_PENDING) {
        last = m;
        pending = true;
        continue;
      }
      pending = false;
      done = true;
    }
    if (!more) break;
  }
  if ((done || pending) && fallbackBrick != 0xffffffffu) {
    hit.t = fallbackT;
    hit.brick = fallbackBrick;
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

  TraceHit hit = traceRay(eye, dir, 0.0f, 1.0e30f);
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
        if (traceRay(so, kLightDir, 0.0f, 1.0e30f).t < kInf) lit = 0.0f;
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
