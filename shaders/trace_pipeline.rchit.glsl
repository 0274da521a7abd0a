#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_ray_tracing : require
// trace_pipeline.rchit — the closest brick hit (both hit groups): the intersection shader's
// attributes (depth, steps, a pending march's state), the brick and the hit kind.
#include "trace_pipeline.glsl"

layout(location = 0) rayPayloadInEXT TracePayload payload;
hitAttributeEXT BrickHitAttributes attribs;

void main() {
  payload.hit = attribs;
  payload.brick = uint(gl_PrimitiveID);
  payload.kind = gl_HitKindEXT;
}
