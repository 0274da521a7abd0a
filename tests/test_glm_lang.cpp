// test_glm_lang.cpp — shaders/shared/bl_lang.h's C++ side on GLM (bl_glm.h) and the host-side
// math on GLM (core/scene.cpp, core/shapes.cpp, core/render/camera.cpp): each GLM function used
// gives the bits of the rule it replaced (GLSL's on lavapipe, or the hand-written formula), and
// each one not used has a concrete input on which GLM's result differs — the reason it stayed.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <type_traits>
#include <vector>

#include "core/glm_convert.h"
#include "core/render/camera.h"
#include "core/scene.h"
#include "shaders/lib/shading.h"
#include "shaders/shared/bl_lang.h"
#include "shaders/shared/bl_render.h"
#include "shaders/shared/bl_types.h"

// Unqualified calls from inside bl::glsl, as shared code (shaders/lib) makes them: overload
// resolution sees bl_lang.h's functions and, by argument-dependent lookup, GLM's.
namespace bl::glsl::lookup {
inline float absOf(float v) { return abs(v); }
inline vec3 absOf(vec3 v) { return abs(v); }
inline vec2 absOf(vec2 v) { return abs(v); }
inline vec4 absOf(vec4 v) { return abs(v); }
inline int absOf(int v) { return abs(v); }
inline float minOf(float a, float b) { return min(a, b); }
inline float maxOf(float a, float b) { return max(a, b); }
inline float clampOf(float v, float lo, float hi) { return clamp(v, lo, hi); }
inline vec3 maxOf(vec3 a, float s) { return max(a, s); }
inline float dotOf(vec3 a, vec3 b) { return dot(a, b); }
inline float lengthOf(vec3 a) { return length(a); }
}  // namespace bl::glsl::lookup

namespace {

using bl::glsl::vec2;
using bl::glsl::vec3;
using bl::glsl::vec4;
namespace lookup = bl::glsl::lookup;

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }
uint64_t bits(double d) { return std::bit_cast<uint64_t>(d); }

// Edge inputs: signed zeros, subnormals, infinities, NaN, ordinary values.
std::vector<float> edgeFloats() {
  const float inf = std::numeric_limits<float>::infinity();
  return {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -2.5f, 1e-40f, -1e-40f, 3.4e38f, -3.4e38f, inf, -inf,
          std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN()};
}

TEST(GlmLang, Vec4IsStd430) {
  // GLM's own 4-vectors are 4-byte aligned; std430 (and bl_types.h's offsets) want 16.
  static_assert(alignof(glm::vec4) == 4);
  static_assert(sizeof(vec4) == 16 && alignof(vec4) == 16);
  static_assert(sizeof(bl::glsl::uvec4) == 16 && alignof(bl::glsl::uvec4) == 16);
  static_assert(sizeof(bl::glsl::ivec4) == 16 && alignof(bl::glsl::ivec4) == 16);
  static_assert(sizeof(vec3) == 12 && sizeof(vec2) == 8);
  // Shared structs are copied into GPU buffers byte for byte.
  static_assert(std::is_trivially_copyable_v<vec2> && std::is_trivially_copyable_v<vec3>);
  static_assert(std::is_trivially_copyable_v<vec4> &&
                std::is_trivially_copyable_v<bl::glsl::uvec4>);
  static_assert(std::is_trivially_copyable_v<bl::glsl::Edit> &&
                std::is_trivially_copyable_v<bl::glsl::TraceConstants>);
  const vec4 zero;
  const bl::glsl::uvec4 uzero;
  EXPECT_TRUE(zero.x == 0 && zero.y == 0 && zero.z == 0 && zero.w == 0);
  EXPECT_TRUE(uzero.x == 0 && uzero.y == 0 && uzero.z == 0 && uzero.w == 0);
  EXPECT_EQ(vec3{}, vec3(0.0f));  // value-initialized GLM vectors are zero
  // GLM's operators take the aligned type and their result converts back; GLM's functions with
  // a scalar overload (dot, min, abs, ...) are given its glm::vec4 base (otherwise they fail to
  // compile: GLM's static_assert on a non-arithmetic scalar type).
  const vec4 a(1.0f, 2.0f, 3.0f, 4.0f);
  const vec4 s = a + a;
  EXPECT_EQ(s.w, 8.0f);
  const glm::vec4& base = a;
  EXPECT_EQ(glm::dot(base, base), 30.0f);
  EXPECT_EQ(bl::glsl::xyz(a), vec3(1.0f, 2.0f, 3.0f));
}

TEST(GlmLang, AbsClearsTheSignBit) {
  // The difference: glm::abs(x) is x >= 0 ? x : -x, so -0 stays -0 and a NaN's sign flips.
  EXPECT_EQ(bits(glm::abs(-0.0f)), 0x80000000u);
  EXPECT_NE(bits(glm::abs(std::numeric_limits<float>::quiet_NaN())) >> 31, 0u);
  // GLSL's abs (SPIR-V FAbs) clears the sign bit: bl_lang.h's, whichever overload is reached.
  for (float f : edgeFloats()) {
    const uint32_t want = bits(f) & 0x7fffffffu;
    EXPECT_EQ(bits(lookup::absOf(f)), want) << f;
    const vec3 v3 = lookup::absOf(vec3(f, -f, f));
    EXPECT_EQ(bits(v3.x), want);
    EXPECT_EQ(bits(v3.y), want);
    EXPECT_EQ(bits(lookup::absOf(vec2(-f, f)).x), want);
    EXPECT_EQ(bits(lookup::absOf(vec4(f, f, f, -f)).w), want);
    EXPECT_EQ(bits(lookup::absOf(glm::vec3(f) * 1.0f).z), want);  // a GLM expression's type
  }
  EXPECT_EQ(lookup::absOf(-7), 7);  // integers: glm::abs
}

TEST(GlmLang, MinMaxClampAreGlslRules) {
  // GLSL on lavapipe: min(x, y) = y < x ? y : x, max(x, y) = x < y ? y : x (so the sign of a
  // zero and a NaN's position decide as these say), clamp = min(max(x, lo), hi).
  const auto floats = edgeFloats();
  for (float x : floats)
    for (float y : floats) {
      EXPECT_EQ(bits(lookup::minOf(x, y)), bits(y < x ? y : x)) << x << " " << y;
      EXPECT_EQ(bits(lookup::maxOf(x, y)), bits(x < y ? y : x)) << x << " " << y;
      const float lo = std::fmin(x, y), hi = std::fmax(x, y);
      for (float v : floats) {
        const float m = v < lo ? lo : v;
        EXPECT_EQ(bits(lookup::clampOf(v, lo, hi)), bits(hi < m ? hi : m));
      }
    }
  const vec3 m = lookup::maxOf(vec3(-0.0f, -1.0f, 2.0f), 0.0f);
  EXPECT_EQ(bits(m.x), bits(-0.0f));  // -0 < 0 is false: x stays
  EXPECT_EQ(m.y, 0.0f);
  EXPECT_EQ(m.z, 2.0f);
}

TEST(GlmLang, DotSumsLeftToRightAndLengthIsSqrtOfDot) {
  // ((x*x' + y*y') + z*z'): here 1 + 1e8 rounds to 1e8, so the sum is 0 (summed from the right
  // it would be 1).
  EXPECT_EQ(lookup::dotOf(vec3(1.0f, 1e8f, -1e8f), vec3(1.0f)), 0.0f);
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> u(-1e3f, 1e3f);
  for (int i = 0; i < 100000; ++i) {
    const vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const float want = a.x * b.x + a.y * b.y + a.z * b.z;  // -ffp-contract=off: no fma
    ASSERT_EQ(bits(lookup::dotOf(a, b)), bits(want));
    ASSERT_EQ(bits(bl::glsl::blDot(a, b)), bits(want));
    ASSERT_EQ(bits(lookup::lengthOf(a)), bits(std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z)));
  }
}

TEST(GlmLang, BitFunctionsAreGlsl) {
  EXPECT_EQ(bl::glsl::findMSB(0u), -1);
  EXPECT_EQ(bl::glsl::findMSB(1u), 0);
  EXPECT_EQ(bl::glsl::findMSB(0x80000000u), 31);
  std::mt19937 rng(5);
  for (int i = 0; i < 100000; ++i) {
    const uint32_t v = rng() >> (rng() % 32);
    ASSERT_EQ(bl::glsl::findMSB(v), int(std::bit_width(v)) - 1);
    ASSERT_EQ(bl::glsl::bitCount(v), std::popcount(v));
    ASSERT_EQ(bl::glsl::floatBitsToUint(bl::glsl::uintBitsToFloat(v)), v);
    ASSERT_EQ(bl::glsl::floatBitsToUint(std::bit_cast<float>(v)), v);
  }
}

// Why shading.h's C++ shadingMix stays a + (b - a) t: glm::mix is x (1 - a) + y a.
TEST(GlmLang, MixIsNotShadingMix) {
  const float a = -0x1.7e6a74p+0f, b = 0x1.7b546p+0f, t = 0x1.92328p-5f;
  EXPECT_EQ(bits(glm::mix(a, b, t)), bits(-0x1.590456p+0f));
  EXPECT_EQ(bits(bl::glsl::shadingMix(vec3(a), vec3(b), t).x), bits(-0x1.590454p+0f));
}

// ---- host-side math -----------------------------------------------------------------------

// scene.cpp's Euler angles: GLM's quaternion product against the hand-written one it replaced,
// bit for bit (signed zeros included) on whole, special and random angles.
TEST(GlmHost, EulerQuaternionIsTheWrittenProduct) {
  auto mul = [](const bl::dquat& a, const bl::dquat& b) -> bl::dquat {
    return {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
            a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
            a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
            a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
  };
  auto written = [&](double rx, double ry, double rz) {
    const double k = std::numbers::pi / 360.0;
    const bl::dquat qx{std::sin(rx * k), 0, 0, std::cos(rx * k)};
    const bl::dquat qy{0, std::sin(ry * k), 0, std::cos(ry * k)};
    const bl::dquat qz{0, 0, std::sin(rz * k), std::cos(rz * k)};
    return mul(qz, mul(qy, qx));
  };
  std::vector<double> angles = {0.0, -0.0, 90, -90, 180, -180, 360, 45, 30, -30, 270, 720, 1e-300};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-400, 400);
  for (int i = 0; i < 30; ++i) angles.push_back(u(rng));
  for (double x : angles)
    for (double y : angles)
      for (double z : angles) {
        const bl::dquat g = bl::quatFromEulerDegrees(x, y, z), w = written(x, y, z);
        ASSERT_EQ(std::memcmp(g.data(), w.data(), sizeof g), 0) << x << " " << y << " " << z;
      }
}

// shapes.cpp's rotation matrix: glm::mat3_cast against the row-major formula it replaced.
TEST(GlmHost, Mat3CastIsTheWrittenFormula) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n;
  for (int i = 0; i < 100000; ++i) {
    double x = n(rng), y = n(rng), z = n(rng), w = n(rng);
    const double l = std::sqrt(x * x + y * y + z * z + w * w);
    x /= l, y /= l, z /= l, w /= l;
    const double rows[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                               {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                               {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    const glm::dmat3 m = glm::mat3_cast(bl::toGlm(bl::dquat{x, y, z, w}));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(bits(m[c][r]), bits(rows[r][c])) << r << c;
  }
}

// Why camera.cpp normalizes by dividing: glm::normalize multiplies by inversesqrt (1 / sqrt).
TEST(GlmHost, NormalizeIsNotDivisionByLength) {
  const glm::dvec3 v(-0x1.1bdbd0e70f9b4p-1, -0x1.5e940512a5708p-2, 0x1.a7e5a912ae8fp+1);
  const double l = std::sqrt(glm::dot(v, v));
  EXPECT_EQ(bits(v.y / l), bits(-0x1.9f7a0028f65ap-4));
  EXPECT_EQ(bits(glm::normalize(v).y), bits(-0x1.9f7a0028f659fp-4));
  // The pinhole's basis is unit length and orthogonal (to rounding), as before.
  bl::Camera cam;
  cam.eye = {1.5, 2.0, 3.0};
  cam.target = {0.25, 0.0, -1.0};
  const bl::render::Pinhole p = bl::render::makePinhole(cam, 64, 48);
  const glm::dvec3 f = bl::toGlm(p.forward), r = bl::toGlm(p.right), up = bl::toGlm(p.up);
  EXPECT_NEAR(glm::length(f), 1.0, 1e-15);
  EXPECT_NEAR(glm::length(r), 1.0, 1e-15);
  EXPECT_NEAR(glm::dot(f, r), 0.0, 1e-15);
  EXPECT_NEAR(glm::dot(up, r), 0.0, 1e-15);
  EXPECT_GT(up.y, 0.0);
  const glm::dvec3 want = glm::normalize(bl::toGlm(cam.target) - bl::toGlm(cam.eye));
  EXPECT_NEAR(glm::length(f - want), 0.0, 1e-15);
}

}  // namespace
