#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_ray_tracing : require
// trace_pipeline.rmiss — no brick surface along the ray: a miss (raygen shades the sky).
#include "trace_pipeline.glsl"

layout(location = 0) rayPayloadInEXT TracePayload payload;

void main() {
  payload.hit.t = kInf;
  payload.hit.steps = 0u;
  payload.brick = 0xffffffffu;
  payload.kind = BL_HIT_KIND_SURFACE;
}
