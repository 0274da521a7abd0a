// trace_pixel.glsl — the entry point of the compute-shader trace paths (trace_rayquery,
// trace_compute): one thread per pixel, BL_TRACE_WG_X x BL_TRACE_WG_Y per workgroup. Included
// after trace_common.glsl and the includer's traceRay(o, dir, tMin, tMax), which finds the
// first hit of o + t * dir for t in [tMin, tMax] by the CPU tracer's rules.
layout(local_size_x = BL_TRACE_WG_X, local_size_y = BL_TRACE_WG_Y) in;

bool shadowRayHits(vec3 o, vec3 dir) { return traceRay(o, dir, 0.0f, 1.0e30f).t < kInf; }

void main() {
  uvec2 px = gl_GlobalInvocationID.xy;
  if (px.x >= pc.width || px.y >= pc.height) return;
  vec3 dir = pixelRay(px);
  writePixel(px, dir, traceRay(pc.eye, dir, 0.0f, 1.0e30f));
}
