#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_ray_tracing : require
// trace_pipeline.rint — one candidate brick (primitive i = leaf brick i).
// Default (hit group 0): clip the ray to the brick's box and march it with lib/trace.h from the
// entry, as the CPU tracer marches a brick it enters; report a hit at m.tBest, BL_HIT_KIND_SURFACE,
// or, when the refinement points past the exit, BL_HIT_KIND_PENDING with the march state in the
// attributes (raygen continues it in the next brick, as the CPU does).
// BL_NEXT_BRICK=1 (hit group 1): report the brick's entry t if it exits after the ray's tMin
// (the previous brick's exit), no march: the closest is the next brick along the ray.
#include "trace_pipeline.glsl"

hitAttributeEXT BrickHitAttributes attribs;

void main() {
  const uint b = uint(gl_PrimitiveID);
  const vec3 o = gl_WorldRayOriginEXT;  // grid-relative (the instance translates the AABBs)
  const vec3 dir = gl_WorldRayDirectionEXT;
  const vec3 invDir = vec3(safeInverse(dir.x), safeInverse(dir.y), safeInverse(dir.z));
  const vec3 lo = brickLo(b);
  // Clipped at t >= 0 and the original tMax (every trace uses 1e30), not the current tMin/tMax,
  // so entries and marches are the same whatever order the traversal visits bricks in.
  vec2 span = rayBoxClip(o, invDir, lo, lo + float(BL_BRICK_CELLS) * pc.voxelSize, 0.0f);
  span.y = min(span.y, 1.0e30f);
#if BL_NEXT_BRICK
  // (The attributes are written only for a report that will be accepted: lavapipe lets a
  // rejected report's attributes replace the committed hit's.)
  // A brick after the previous one exits after it (that one's exit, the tMin, is computed with
  // the same rayBoxClip, so it fails the test). Its entry can lie an ulp before that exit: box
  // corners lo + 7 * voxel and the neighbour's lo are not the same float, so the report is at
  // max(entry, tMin).
  const float key = max(span.x, gl_RayTminEXT);
  if (span.y > gl_RayTminEXT && span.x <= span.y && key <= gl_RayTmaxEXT) {
    attribs.t = span.x;
    attribs.steps = 0u;
    reportIntersectionEXT(key, BL_HIT_KIND_NEXT_BRICK);
  }
#else
  if (span.x < gl_RayTminEXT) span.x = gl_RayTminEXT;
  const TraceParams params = defaultTraceParams(pc.voxelSize);
  BrickMarch m = brickMarchBegin(span.x, span.y);
  while (brickMarchRunning(m))
    m = brickMarchStep(m, brickDistance(b, (o + dir * m.t - lo) * pc.invVoxelSize), params);
  if ((m.state == BL_MARCH_HIT || m.state == BL_MARCH_PENDING) && m.tBest <= gl_RayTmaxEXT) {
    attribs.t = m.tBest;
    attribs.steps = m.steps;
    attribs.next = m.t;
    attribs.tPrev = m.tPrev;
    attribs.dPrev = m.dPrev;
    attribs.dBest = m.dBest;
    attribs.refine = m.refine;
    reportIntersectionEXT(m.tBest,
                          m.state == BL_MARCH_HIT ? BL_HIT_KIND_SURFACE : BL_HIT_KIND_PENDING);
  }
#endif
}
