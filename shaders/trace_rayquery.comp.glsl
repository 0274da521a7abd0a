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
// Bindings, sampling and shading: trace_common.glsl (shared with the ray-tracing pipeline path).
#include "trace_common.glsl"

layout(set = 0, binding = BL_SLOT_TLAS) uniform accelerationStructureEXT tlas;

// Candidate bricks per window: the ray query's candidates arrive unordered, so each window keeps
// the BL_TRACE_WINDOW nearest not yet marched (by entry t, then brick index: unique keys), sorted;
// they are marched in order exactly as the CPU tracer's DDA visits them (cpu_tracer.cpp), a
// PENDING refinement continuing into the next brick. A ray with more bricks than fit takes
// another window (another ray query) after the last key marched. A full window shortens its
// query with a generated intersection at its farthest key, so the traversal culls the rest.
#define BL_TRACE_MAX_WINDOWS 64

// Traces o + t * dir for t in [tMin, tMax], with the CPU tracer's rules.
TraceHit traceRay(vec3 o, vec3 dir, float tMin, float tMax) {
  TraceParams params = defaultTraceParams(pc.voxelSize);
  const vec3 invDir = vec3(safeInverse(dir.x), safeInverse(dir.y), safeInverse(dir.z));
  RayMarch r = rayMarchBegin();
  float lastT = -kInf;  // key of the last brick marched
  uint lastB = 0u;
  float keyT[BL_TRACE_WINDOW];
  uint keyB[BL_TRACE_WINDOW];
  for (uint window = 0u; window < BL_TRACE_MAX_WINDOWS && !r.done; ++window) {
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
      vec2 span = rayBoxClip(o, invDir, lo, lo + float(BL_BRICK_CELLS) * pc.voxelSize, tMin);
      if (span.x > min(span.y, tMax) || !keyLess(lastT, lastB, span.x, b)) continue;
      uint offered = windowOffer(keyT, keyB, count, span.x, b);
      if (offered != BL_WINDOW_INSERTED) more = true;
      if (offered == BL_WINDOW_REJECTED) continue;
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
    for (uint k = 0u; k < count && !r.done; ++k) {
      lastT = keyT[k];
      lastB = keyB[k];
      rayMarchBrick(r, keyB[k], o, dir, invDir, tMin, tMax, params);
    }
    if (!more) break;
  }
  return rayMarchEnd(r);
}

#include "trace_pixel.glsl"
