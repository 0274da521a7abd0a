#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_ray_tracing : require
// trace_pipeline.rgen — the ray-tracing pipeline path's ray generation shader: one launch per
// pixel, the primary ray through the brick TLAS (closest hit), a pending refinement continued
// brick by brick as the CPU tracer does (trace_pipeline.glsl), then the same shading and
// per-pixel record as trace_rayquery.comp.glsl (trace_common.glsl: writePixel). Shadow rays
// terminate on the first hit (any brick hit occludes, as on the CPU).
#include "trace_pipeline.glsl"

// Most bricks a pending refinement continues through (BL_TRACE_REFINE_STEPS bounds it anyway:
// each brick it enters takes at least one refinement step).
#define BL_PENDING_MAX_BRICKS 8u

layout(location = 0) rayPayloadEXT TracePayload payload;

void traceBricks(vec3 o, vec3 dir, float tMin, uint hitGroup) {
  payload.hit.t = kInf;
  payload.brick = 0xffffffffu;
  payload.kind = BL_HIT_KIND_SURFACE;
  traceRayEXT(tlas, gl_RayFlagsOpaqueEXT, 0xFFu, hitGroup, 0u, 0u, o, tMin, dir, 1.0e30f, 0);
}

TraceHit traceClosest(vec3 o, vec3 dir) {
  traceBricks(o, dir, 0.0f, 0u);
  TraceHit hit;
  hit.t = payload.hit.t;
  hit.brick = payload.brick;
  hit.steps = payload.hit.steps;
  if (hit.t == kInf || payload.kind != BL_HIT_KIND_PENDING) return hit;

  // The march state of the pending brick, as brickMarchStep left it.
  BrickMarch last = brickMarchBegin(0.0f, 0.0f);
  last.state = BL_MARCH_PENDING;
  last.t = payload.hit.next;
  last.tPrev = payload.hit.tPrev;
  last.dPrev = payload.hit.dPrev;
  last.tBest = payload.hit.t;
  last.dBest = payload.hit.dBest;
  last.refine = payload.hit.refine;
  const TraceParams params = defaultTraceParams(pc.voxelSize);
  const vec3 invDir = vec3(safeInverse(dir.x), safeInverse(dir.y), safeInverse(dir.z));
  vec3 lo = brickLo(hit.brick);
  float exitT = rayBoxClip(o, invDir, lo, lo + float(BL_BRICK_CELLS) * pc.voxelSize, 0.0f).y;
  for (uint k = 0u; k < BL_PENDING_MAX_BRICKS; ++k) {
    traceBricks(o, dir, exitT, 1u);  // the next brick along the ray
    if (payload.hit.t == kInf) break;
    uint b = payload.brick;
    lo = brickLo(b);
    vec2 span = rayBoxClip(o, invDir, lo, lo + float(BL_BRICK_CELLS) * pc.voxelSize, 0.0f);
    span.y = min(span.y, 1.0e30f);
    exitT = span.y;
    BrickMarch m = brickMarchContinue(last, span.x, span.y);
    while (brickMarchRunning(m))
      m = brickMarchStep(m, brickDistance(b, (o + dir * m.t - lo) * pc.invVoxelSize), params);
    hit.steps += m.steps;
    if (m.state == BL_MARCH_LEFT) continue;  // (a missed box keeps the pending hit)
    if ((m.state == BL_MARCH_HIT || m.state == BL_MARCH_PENDING) && m.bestHere != 0u) {
      hit.t = m.tBest;
      hit.brick = b;
    }
    if (m.state != BL_MARCH_PENDING) break;
    last = m;
  }
  return hit;
}

bool shadowRayHits(vec3 o, vec3 dir) {
  payload.hit.t = 0.0f;  // a hit unless the miss shader runs
  traceRayEXT(tlas,
              gl_RayFlagsOpaqueEXT | gl_RayFlagsTerminateOnFirstHitEXT |
                  gl_RayFlagsSkipClosestHitShaderEXT,
              0xFFu, 0u, 0u, 0u, o, 0.0f, dir, 1.0e30f, 0);
  return payload.hit.t < kInf;
}

void main() {
  uvec2 px = gl_LaunchIDEXT.xy;
  if (px.x >= pc.width || px.y >= pc.height) return;
  vec3 dir = pixelRay(px);
  writePixel(px, dir, traceClosest(pc.eye, dir));
}
