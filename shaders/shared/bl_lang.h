// bl_lang.h — the small common language of code shared by C++ and GLSL.
//
// Files under shaders/shared and shaders/lib are compiled twice: by glslang as GLSL 4.60 and by
// the C++ compiler for the CPU reference. This header makes the GLSL subset we use valid C++ —
// vec2/vec3/vec4, ivec/uvec, componentwise operators, and the built-ins (dot, length, min, max,
// clamp, abs, floor, sqrt) — with GLM (bl_glm.h) and exactly the evaluation order of GLSL on
// lavapipe, so that the CPU reference and the GPU give bit-identical floats (CPU built with
// -ffp-contract=off).
//
// Rules for shared code (both languages must read it the same way):
//   - float literals carry an `f` suffix (a bare 0.5 is a double in C++);
//   - no swizzles beyond .x .y .z .w member access (write vec2(p.x, p.z));
//   - functions are declared with BL_FN; no out/inout parameters; no recursion;
//   - no transcendental functions in stored values (their last bits differ between devices).
#ifndef BL_LANG_H
#define BL_LANG_H

#ifdef __cplusplus
#include <cmath>
#include <cstdint>

#include "bl_glm.h"

#define BL_FN inline
#define BL_CONST constexpr
#define BL_PRECISE
#define BL_BEGIN namespace bl::glsl {
#define BL_END }

// The C++ side is GLM's GLSL-style types and built-ins (configured in bl_glm.h: no SIMD, x y z w
// only, explicit conversions; as in GLSL, `vec3 v;` is uninitialized and `vec3 v{}` zero),
// except where GLM's differs from the GPU's; those few are written here, each with the reason and
// the unit test in tests/test_glm_lang.cpp that shows the difference:
//   vec4, uvec4, ivec4  glm's types, 16-byte aligned as std430 lays them out and zero when
//                       default-constructed (glm's own are 4-byte aligned, and its aligned types
//                       need SIMD) — GlmLang.Vec4IsStd430.
//   abs (float vectors) glm::abs(x) is x >= 0 ? x : -x, so abs(-0.0f) is -0.0f and a NaN's sign
//                       flips; GLSL's FAbs clears the sign bit — GlmLang.AbsClearsTheSignBit.
//   xyz                 GLSL's v.xyz: GLM's swizzles are off (bl_glm.h).
// The rest is GLM's, evaluated as lavapipe evaluates GLSL (GlmLang.* checks each on edge inputs):
// min(x, y) = y < x ? y : x, max(x, y) = x < y ? y : x, clamp = min(max(x, lo), hi), dot summed
// left to right ((x + y) + z), length = sqrt(dot(v, v)), floor and sqrt from <cmath>, the
// componentwise operators one IEEE operation per component.
namespace bl::glsl {
using uint = uint32_t;

using vec2 = glm::vec2;
using vec3 = glm::vec3;
using uvec2 = glm::uvec2;
using uvec3 = glm::uvec3;

// glm's 4-vectors with std430's 16-byte alignment (offsets of shared structs are checked in
// core/gpu_layout_checks.cpp), zero by default, trivially copyable. GLM's operators take them
// and their results convert back implicitly; GLM's functions that also have a scalar form (dot,
// min, abs, ...) deduce the scalar form for them and fail to compile (GLM's static_assert), so
// shared code applies functions to vec4 only through bl_lang.h's overloads below (none need
// more yet), and host code passes the glm::vec4 base.
struct alignas(16) vec4 : glm::vec4 {
  using glm::vec4::vec4;
  constexpr vec4() : glm::vec4(0.0f) {}
  constexpr vec4(const glm::vec4& v) : glm::vec4(v) {}  // implicit, as for a GLM result
};
struct alignas(16) uvec4 : glm::uvec4 {
  using glm::uvec4::uvec4;
  constexpr uvec4() : glm::uvec4(0u) {}
  constexpr uvec4(const glm::uvec4& v) : glm::uvec4(v) {}  // implicit, as for a GLM result
};
struct alignas(16) ivec4 : glm::ivec4 {
  using glm::ivec4::ivec4;
  constexpr ivec4() : glm::ivec4(0) {}
  constexpr ivec4(const glm::ivec4& v) : glm::ivec4(v) {}  // implicit, as for a GLM result
};

using glm::bitCount;
using glm::clamp;
using glm::dot;
using glm::findMSB;  // -1 for 0, as in GLSL
using glm::floatBitsToUint;
using glm::floor;
using glm::length;
using glm::max;
using glm::min;
using glm::sqrt;
using glm::uintBitsToFloat;

// GLSL's abs clears the sign bit (SPIR-V FAbs); glm::abs(-0.0f) is -0.0f (see above). The
// vector form is a template over GLM's vectors so that it, more specialized than glm::abs, is
// chosen for every float vector (glm::abs is found too, by argument-dependent lookup); integer
// abs is glm's (x >= 0 ? x : -x, GLSL's SAbs).
using glm::abs;
inline float abs(float v) { return std::fabs(v); }
template <glm::length_t L, glm::qualifier Q>
inline glm::vec<L, float, Q> abs(const glm::vec<L, float, Q>& v) {
  glm::vec<L, float, Q> r{};
  for (glm::length_t i = 0; i < L; ++i) r[i] = std::fabs(v[i]);
  return r;
}
inline vec4 abs(const vec4& v) { return {abs(v.x), abs(v.y), abs(v.z), abs(v.w)}; }

// GLSL's v.xyz (swizzles are off, bl_glm.h).
inline vec3 xyz(vec4 v) { return {v.x, v.y, v.z}; }

}  // namespace bl::glsl

#else  // GLSL

#define BL_FN
#define BL_CONST const
#define BL_PRECISE precise
#define BL_BEGIN
#define BL_END
vec3 xyz(vec4 v) { return v.xyz; }

#endif

// blSqrtGuessInput / blSqrtFromGuess: the correctly rounded sqrt from the device's, in the
// common subset above (float arithmetic without fma or subnormals, and 32-bit integers).
#include "../lib/sqrt_rn.h"

// Device-independent forms of the built-ins whose last bit differs between GPUs: sqrt is
// correctly rounded in C++ (IEEE) and on the GLSL side corrected from the driver's sqrt by
// lib/sqrt_rn.h (no double: FP64 is slow or missing on consumer GPUs; BL_SQRT_MODE, from
// shaders/CMakeLists.txt, picks the correction: 2 float fast path + integer fallback, 1 integer
// only, 0 none). dot and length are spelled out so no driver reorders or fuses them (every
// float op of our SPIR-V is also decorated NoContraction at build time, so a*b+c is never
// fused).
#ifdef __cplusplus
namespace bl::glsl {
inline float blSqrt(float v) { return std::sqrt(v); }
inline float blDot(vec2 a, vec2 b) { return a.x * b.x + a.y * b.y; }
inline float blDot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline float blLength(vec2 a) { return blSqrt(blDot(a, a)); }
inline float blLength(vec3 a) { return blSqrt(blDot(a, a)); }
}  // namespace bl::glsl
#else  // GLSL
// The device's sqrt, the guess the correction starts from. shaders/sqrt_check.comp.glsl
// replaces it with a perturbed one, so lavapipe (whose sqrt is correctly rounded) runs every
// branch of the correction that a GPU's inexact sqrt takes.
#ifndef BL_DEVICE_SQRT
#define BL_DEVICE_SQRT(v) sqrt(v)
#endif
#if defined(BL_SQRT_MODE) && BL_SQRT_MODE == 0
float blSqrt(float v) { return BL_DEVICE_SQRT(v); }  // the driver's: fast, not correctly rounded
#elif defined(BL_SQRT_MODE) && BL_SQRT_MODE == 1
float blSqrt(float v) { return blSqrtFromGuessInt(v, BL_DEVICE_SQRT(blSqrtGuessInput(v))); }
#else
// blSqrtFromGuess(v, sqrt(blSqrtGuessInput(v))), with the scaled guess only on the fallback:
// where blSqrtFast decides, v is a normal float, which blSqrtGuessInput returns unchanged.
float blSqrt(float v) {
  float fast = blSqrtFast(v, BL_DEVICE_SQRT(v));
  if (fast > 0.0f) return fast;
  return blSqrtFromGuessInt(v, BL_DEVICE_SQRT(blSqrtGuessInput(v)));
}
#endif
float blDot(vec2 a, vec2 b) { precise float r = a.x * b.x + a.y * b.y; return r; }
float blDot(vec3 a, vec3 b) { precise float r = a.x * b.x + a.y * b.y + a.z * b.z; return r; }
float blLength(vec2 a) { return blSqrt(blDot(a, a)); }
float blLength(vec3 a) { return blSqrt(blDot(a, a)); }
#endif

#endif  // BL_LANG_H
