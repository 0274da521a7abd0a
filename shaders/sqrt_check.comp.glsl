#version 460
#extension GL_GOOGLE_include_directive : require
// sqrt_check — a self-check of the correctly rounded sqrt, not a construction pass: out[i] =
// blSqrt(in[i]) (the build's BL_SQRT_MODE correction, shared/bl_lang.h) where the device sqrt's
// guess is moved by -2..+2 floats, chosen by a hash of the input. lavapipe's own sqrt is already
// correctly rounded, so without this the correction's steps never run in CI; GPUs whose sqrt is
// 1 ulp off (NVIDIA) take them. tests/conformance/test_sqrt_check.cpp compares with std::sqrt.
// A direct dispatch of any size: thread t takes values t, t + threads, ... Constants:
// SqrtCheckConstants (bl_passes.h).
// Bindings: src_lists (SRV 2) = input float bits, lists (UAV 2) = output float bits.

// The perturbed guess (0, inf and NaN unchanged; a positive normal root moved by -2..+2 ulps
// stays a positive normal float: roots of normal inputs are >= 2^-63).
float blPerturbedSqrt(float v) {
  float s = sqrt(v);
  if (!(s > 0.0f) || isinf(s)) return s;
  int offset = int(((floatBitsToUint(v) * 2654435761u) >> 29u) % 5u) - 2;
  return uintBitsToFloat(uint(int(floatBitsToUint(s)) + offset));
}
#define BL_DEVICE_SQRT(v) blPerturbedSqrt(v)

#define BL_CONSTANTS SqrtCheckConstants
#define BL_USE_SRC_LISTS
#define BL_USE_LISTS
#include "pass_common.glsl"

layout(local_size_x = BL_WG_LINEAR) in;

void main() {
  uint stride = pc.stride;  // threads dispatched (no gl_NumWorkGroups: HLSL has no register for it)
  for (uint i = gl_GlobalInvocationID.x; i < pc.count; i += stride)
    lists[i] = floatBitsToUint(blSqrt(uintBitsToFloat(srcLists[i])));
}
