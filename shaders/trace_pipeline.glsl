// trace_pipeline.glsl — what the ray-tracing pipeline's four shaders share (included after
// GL_EXT_ray_tracing): trace_common.glsl plus the payload and the hit attributes.
//
// The pipeline path (devices with VK_KHR_ray_tracing_pipeline but no ray query, e.g. the H100):
//   raygen (trace_pipeline.rgen.glsl): the camera ray per pixel, traceRayEXT, then shading
//     (writePixel, as the ray-query path) and a terminate-on-first-hit shadow ray;
//   intersection (trace_pipeline.rint.glsl): per candidate brick, the lib/trace.h march from the
//     brick's entry (clip to its box, sphere-trace, refine), reportIntersectionEXT at the hit;
//   closest hit (trace_pipeline.rchit.glsl): records the hit and its march state in the payload;
//   miss (trace_pipeline.rmiss.glsl): marks the payload as a miss (raygen shades the sky).
// The traversal keeps the closest reported t, which is the first brick along the ray that hits
// (brick boxes are disjoint), as the CPU tracer's in-order march. A refinement that points past
// that brick's exit (BL_MARCH_PENDING) is continued by raygen exactly as on the CPU: a second
// trace with hit group 1 (the same intersection shader built with BL_NEXT_BRICK: report the
// entry, no march) finds the next brick along the ray, and raygen marches it with
// brickMarchContinue.
#ifndef BL_TRACE_PIPELINE_GLSL
#define BL_TRACE_PIPELINE_GLSL
#include "trace_common.glsl"

layout(set = 0, binding = BL_SLOT_TLAS) uniform accelerationStructureEXT tlas;

// From the intersection shader to the closest-hit shader: the hit, and for a BL_HIT_KIND_PENDING
// hit the march state that the raygen shader continues in the next brick (7 words: within the
// 32-byte minimum of maxRayHitAttributeSize).
struct BrickHitAttributes {
  float t;      // the hit: m.tBest (BL_HIT_KIND_NEXT_BRICK: the brick's entry t)
  uint steps;   // distance samples of this brick's march
  float next;   // PENDING: the refinement's next point (m.t, past the exit)
  float tPrev;
  float dPrev;
  float dBest;
  uint refine;
};

struct TracePayload {
  BrickHitAttributes hit;  // hit.t = kInf: miss (shadow rays: 0 until the miss shader runs)
  uint brick;              // 0xffffffff: none
  uint kind;               // BL_HIT_KIND_*
};

#define BL_HIT_KIND_SURFACE 0u
#define BL_HIT_KIND_PENDING 1u     // a refinement that points past the brick's exit
#define BL_HIT_KIND_NEXT_BRICK 2u  // hit group 1: the next brick along the ray, not marched

#endif  // BL_TRACE_PIPELINE_GLSL
