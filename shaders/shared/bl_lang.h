// bl_lang.h — the small common language of code shared by C++ and GLSL.
//
// Files under shaders/shared and shaders/lib are compiled twice: by glslang as GLSL 4.60 and by
// the C++ compiler for the CPU reference. This header makes the GLSL subset we use valid C++:
// vec2/vec3/vec4, ivec/uvec, componentwise operators, and the built-ins (dot, length, min, max,
// clamp, abs, floor, sqrt) with exactly the evaluation order of GLSL on lavapipe, so that the
// CPU reference and the GPU give bit-identical floats (CPU built with -ffp-contract=off).
//
// Rules for shared code (both languages must read it the same way):
//   - float literals carry an `f` suffix (a bare 0.5 is a double in C++);
//   - no swizzles beyond .x .y .z .w member access (write vec2(p.x, p.z));
//   - functions are declared with BL_FN; no out/inout parameters; no recursion;
//   - no transcendental functions in stored values (their last bits differ between devices).
#ifndef BL_LANG_H
#define BL_LANG_H

#ifdef __cplusplus
#include <bit>
#include <cmath>
#include <cstdint>

#define BL_FN inline
#define BL_CONST constexpr
#define BL_PRECISE
#define BL_BEGIN namespace bl::glsl {
#define BL_END }

namespace bl::glsl {
using uint = uint32_t;

struct vec2 {
  float x, y;
  constexpr vec2() : x(0), y(0) {}
  constexpr explicit vec2(float s) : x(s), y(s) {}
  constexpr vec2(float x_, float y_) : x(x_), y(y_) {}
};
struct vec3 {
  float x, y, z;
  constexpr vec3() : x(0), y(0), z(0) {}
  constexpr explicit vec3(float s) : x(s), y(s), z(s) {}
  constexpr vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
};
struct alignas(16) vec4 {
  float x, y, z, w;
  constexpr vec4() : x(0), y(0), z(0), w(0) {}
  constexpr vec4(float x_, float y_, float z_, float w_) : x(x_), y(y_), z(z_), w(w_) {}
};
struct alignas(16) uvec4 {
  uint x, y, z, w;
  constexpr uvec4() : x(0), y(0), z(0), w(0) {}
  constexpr uvec4(uint x_, uint y_, uint z_, uint w_) : x(x_), y(y_), z(z_), w(w_) {}
  constexpr uint& operator[](uint i) { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
  constexpr uint operator[](uint i) const { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
};
struct alignas(16) ivec4 {
  int32_t x, y, z, w;
};
struct uvec2 {
  uint x, y;
  constexpr uvec2() : x(0), y(0) {}
  constexpr uvec2(uint x_, uint y_) : x(x_), y(y_) {}
};
struct uvec3 {
  uint x, y, z;
  constexpr uvec3() : x(0), y(0), z(0) {}
  constexpr uvec3(uint x_, uint y_, uint z_) : x(x_), y(y_), z(z_) {}
};

// GLSL: min(x, y) = y < x ? y : x; max(x, y) = x < y ? y : x; clamp = min(max(x, lo), hi).
inline float min(float a, float b) { return b < a ? b : a; }
inline float max(float a, float b) { return a < b ? b : a; }
inline float clamp(float v, float lo, float hi) { return min(max(v, lo), hi); }
inline float abs(float v) { return std::fabs(v); }
inline float sqrt(float v) { return std::sqrt(v); }
inline float floor(float v) { return std::floor(v); }
inline uint min(uint a, uint b) { return b < a ? b : a; }
inline uint max(uint a, uint b) { return a < b ? b : a; }
inline uint floatBitsToUint(float v) { return std::bit_cast<uint>(v); }
inline float uintBitsToFloat(uint v) { return std::bit_cast<float>(v); }
inline int findMSB(uint v) { return int(std::bit_width(v)) - 1; }  // -1 for 0, as in GLSL
inline int bitCount(uint v) { return std::popcount(v); }

inline vec2 operator+(vec2 a, vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline vec2 operator-(vec2 a, vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline vec2 operator*(vec2 a, vec2 b) { return {a.x * b.x, a.y * b.y}; }
inline vec2 operator*(vec2 a, float s) { return {a.x * s, a.y * s}; }
inline vec2 operator*(float s, vec2 a) { return {s * a.x, s * a.y}; }
inline vec2 operator-(vec2 a) { return {-a.x, -a.y}; }
inline vec3 operator+(vec3 a, vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 operator-(vec3 a, vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 operator*(vec3 a, vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline vec3 operator*(vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline vec3 operator*(float s, vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline vec3 operator+(vec3 a, float s) { return {a.x + s, a.y + s, a.z + s}; }
inline vec3 operator-(vec3 a, float s) { return {a.x - s, a.y - s, a.z - s}; }
inline vec3 operator-(vec3 a) { return {-a.x, -a.y, -a.z}; }
inline vec2 operator+(vec2 a, float s) { return {a.x + s, a.y + s}; }
inline vec2 operator-(vec2 a, float s) { return {a.x - s, a.y - s}; }

inline vec2 abs(vec2 a) { return {abs(a.x), abs(a.y)}; }
inline vec3 abs(vec3 a) { return {abs(a.x), abs(a.y), abs(a.z)}; }
inline vec2 max(vec2 a, float s) { return {max(a.x, s), max(a.y, s)}; }
inline vec3 max(vec3 a, float s) { return {max(a.x, s), max(a.y, s), max(a.z, s)}; }
inline vec3 min(vec3 a, float s) { return {min(a.x, s), min(a.y, s), min(a.z, s)}; }
// dot is evaluated left to right: (a.x*b.x + a.y*b.y) + a.z*b.z, as lavapipe does.
inline float dot(vec2 a, vec2 b) { return a.x * b.x + a.y * b.y; }
inline float dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline float length(vec2 a) { return sqrt(dot(a, a)); }
inline float length(vec3 a) { return sqrt(dot(a, a)); }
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
