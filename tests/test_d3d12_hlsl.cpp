// test_d3d12_hlsl.cpp — the embedded HLSL the D3D12 backend compiles at run time (bl_hlsl,
// core/passes/hlsl_sources.h), checked against what the backend binds: every shader variant of
// the pass list and the render step's trace_rayquery is embedded, and every pass of a
// construction plan declares registers only for slots it binds (D3D12 would read a null
// descriptor, silently, where Vulkan's validation layer would complain). Linux only reads text:
// no DXC, no D3D12.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <random>
#include <regex>
#include <set>
#include <string>

#include "backends/d3d12/layout.h"
#include "core/grid.h"
#include "core/passes/hlsl_sources.h"
#include "core/render/render_step.h"
#include "core/scene.h"
#include "small_plan.h"

namespace bl {
namespace {

// "t1", "u16", "b0", "s1" of every register(...) in the text.
std::set<std::string> registers(std::string_view hlsl) {
  std::set<std::string> out;
  static const std::regex re(R"(register\(([tubs][0-9]+), space0\))");
  const std::string text(hlsl);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    out.insert((*it)[1].str());
  return out;
}

// "u16" (built with append: GCC 12's -Wrestrict misfires on "t" + std::to_string(n)).
std::string reg(char cls, uint32_t n) {
  std::string s(1, cls);
  s.append(std::to_string(n));
  return s;
}

passes::ConstructionPlan plan(bool cull, uint32_t bits) {
  return testing_plan::smallPlan(Shape::Box, {1, 0.5, 0.25, 0}, cull, bits);
}

TEST(D3D12Hlsl, EveryShaderTheBackendCompilesIsEmbedded) {
  for (uint32_t i = 0; i < passes::kShaderCount; ++i) {
    const char* name = passes::shaderVariantName(passes::ShaderId(i));
    const passes::HlslSource* src = passes::findHlsl(name);
    ASSERT_NE(src, nullptr) << name;
    EXPECT_NE(src->text.find("void main("), std::string_view::npos) << name;
    EXPECT_NE(src->text.find("cbuffer PassConstantsBlock : register(b0, space0)"),
              std::string_view::npos)
        << name;
  }
  const passes::HlslSource* trace = passes::findHlsl(render::TracePassDesc{}.shader);
  ASSERT_NE(trace, nullptr);
  EXPECT_NE(trace->text.find("cbuffer TraceConstantsBlock : register(b0, space0)"),
            std::string_view::npos);
  EXPECT_NE(trace->text.find("RayQuery<"), std::string_view::npos);
  EXPECT_NE(trace->text.find("CommitProceduralPrimitiveHit(_"), std::string_view::npos);
}

TEST(D3D12Hlsl, PassesDeclareOnlyTheRegistersTheyBind) {
  for (bool cull : {true, false})
    for (uint32_t bits : {8u, 16u}) {
      const passes::ConstructionPlan p = plan(cull, bits);
      for (const passes::Pass& pass : p.passes) {
        const passes::HlslSource* src = passes::findHlsl(passes::shaderVariantName(pass.shader));
        ASSERT_NE(src, nullptr);
        EXPECT_GE(registers(src->text).size(), 2u) << pass.label;  // b0 and at least one slot
        std::set<std::string> bound = {"b0"};
        for (const passes::Binding& b : pass.bindings)
          bound.insert(reg(b.slot < 16 ? 't' : 'u', b.slot));
        for (const std::string& r : registers(src->text))
          EXPECT_TRUE(bound.count(r))
              << pass.label << ": the HLSL declares " << r << ", which the pass does not bind";
      }
    }
}

TEST(D3D12Hlsl, TraceRegistersAreTheTraceRootLayout) {
  const d3d12::TraceRootLayout layout = d3d12::traceRootLayout();
  std::set<std::string> expected = {"b0"};
  for (const d3d12::TraceRootParameter& p : layout.parameters)
    for (const d3d12::TraceTableEntry& e : p.entries)
      expected.insert(reg(p.kind == d3d12::RootParameterKind::SrvTable ? 't' : 'u', e.binding));
  for (uint32_t s : layout.staticSamplers) expected.insert(reg('s', s));
  EXPECT_EQ(registers(passes::findHlsl("trace_rayquery")->text), expected);
}

// shaders/fix_hlsl.cmake's bl_sqrt_rn, line for line in C++, over a "device" float sqrt that is
// off by `error` ulps (D3D does not promise a correctly rounded float sqrt).
float deviceSqrt(float x, int error) {
  float s = std::sqrt(x);
  for (; error > 0; --error) s = std::nextafter(s, INFINITY);
  for (; error < 0; ++error) s = std::nextafter(s, 0.0f);
  return s;
}
float blSqrtRn(float x, int error) {
  const double v = double(x);
  if (!(x > 0.0f) || std::isinf(x)) return std::sqrt(x);
  const bool tiny = x < 1.17549435082228750797e-38f;
  float s = deviceSqrt(tiny ? x * 16777216.0f : x, error) * (tiny ? 0.000244140625f : 1.0f);
  for (int i = 0; i < 3; i++) {
    const float up = std::bit_cast<float>(std::bit_cast<uint32_t>(s) + 1u);
    const float down = std::bit_cast<float>(std::bit_cast<uint32_t>(s) - 1u);
    const double hi = (double(s) + double(up)) * 0.5;
    const double lo = (double(down) + double(s)) * 0.5;
    if (v >= hi * hi)
      s = up;
    else if (v < lo * lo)
      s = down;
  }
  return s;
}

TEST(D3D12Hlsl, DoubleSqrtReplacementIsCorrectlyRounded) {
  std::mt19937 rng(7);
  uint64_t checked = 0;
  auto check = [&](float x) {
    for (int error = -2; error <= 2; ++error) {
      const float want = std::sqrt(x), got = blSqrtRn(x, error);
      ASSERT_EQ(std::bit_cast<uint32_t>(got), std::bit_cast<uint32_t>(want))
          << "x = " << x << " (0x" << std::hex << std::bit_cast<uint32_t>(x) << "), device error "
          << std::dec << error;
      ++checked;
    }
  };
  for (int i = 0; i < 200000; ++i)
    check(std::bit_cast<float>(uint32_t(rng()) & 0x7f7fffffu));                    // finite >= 0
  for (uint32_t bits = 1; bits < 4096; ++bits) check(std::bit_cast<float>(bits));  // denormals
  for (float x : {0.0f, -0.0f, 1.0f, 2.0f, 4.0f, 1.17549435e-38f, 3.40282347e38f, 1e-45f}) check(x);
  EXPECT_TRUE(std::isnan(blSqrtRn(-1.0f, 1)));
  EXPECT_EQ(blSqrtRn(INFINITY, 1), INFINITY);
  EXPECT_GT(checked, 1000000u);
}

TEST(D3D12Hlsl, NoDoubleSqrtReachesDxc) {
  size_t using_ = 0;
  for (const passes::HlslSource& src : passes::embeddedHlsl()) {
    EXPECT_EQ(src.text.find("sqrt(double"), std::string_view::npos) << src.name;
    if (src.text.find("bl_sqrt_rn(double(") != std::string_view::npos) {
      ++using_;
      EXPECT_NE(src.text.find("double bl_sqrt_rn(double v)"), std::string_view::npos) << src.name;
    }
  }
  EXPECT_GE(using_, 4u);  // count_children, cull_edits_*, evaluate_bricks_*
}

}  // namespace
}  // namespace bl
