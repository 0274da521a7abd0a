// test_d3d12_hlsl.cpp — the embedded HLSL the D3D12 backend compiles at run time (bl_hlsl,
// core/passes/hlsl_sources.h), checked against what the backend binds: every shader variant of
// the pass list and the render step's trace_rayquery is embedded, and every pass of a
// construction plan declares registers only for slots it binds (D3D12 would read a null
// descriptor, silently, where Vulkan's validation layer would complain); no HLSL uses double,
// and blSqrt arrives as the correction of shaders/lib/sqrt_rn.h. Linux only reads text:
// no DXC, no D3D12.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>
#include <string_view>

#include "backends/d3d12/layout.h"
#include "core/grid.h"
#include "core/passes/hlsl_sources.h"
#include "core/passes/slots.h"
#include "core/render/render_step.h"
#include "core/scene.h"
#include "small_plan.h"

namespace bl {
namespace {

// "t1", "u16", "b0", "s1" of every "register(X<digits>, space0)" in the text. A plain scan, not
// <regex>: GCC 12 reports -Werror=maybe-uninitialized inside <regex> under -fsanitize.
std::set<std::string> registers(std::string_view hlsl) {
  std::set<std::string> out;
  constexpr std::string_view kOpen = "register(", kClose = ", space0)";
  for (size_t at = hlsl.find(kOpen); at != std::string_view::npos; at = hlsl.find(kOpen, at + 1)) {
    size_t p = at + kOpen.size();
    if (p >= hlsl.size() || std::string_view("tubs").find(hlsl[p]) == std::string_view::npos)
      continue;
    size_t digits = p + 1;
    while (digits < hlsl.size() && hlsl[digits] >= '0' && hlsl[digits] <= '9') ++digits;
    if (digits == p + 1 || hlsl.substr(digits, kClose.size()) != kClose) continue;
    out.insert(std::string(hlsl.substr(p, digits - p)));
  }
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

// Issue 13, defect 9: the scan that replaced <regex> (which did not compile under -fsanitize)
// reads what the regex R"(register\(([tubs][0-9]+), space0\))" read, and nothing else.
TEST(D3D12Hlsl, RegisterScanReadsEverySpace0Register) {
  const std::string text =
      "cbuffer C : register(b0, space0) {}; RWBuffer<uint> u : register(u16, space0);\n"
      "Texture3D t : register(t1, space0); SamplerState s : register(s2, space0);\n"
      "x : register(t3, space1); y : register(x4, space0); z : register(u, space0);\n"
      "w : register(t5,space0); register(u7, space0";
  EXPECT_EQ(registers(text), (std::set<std::string>{"b0", "u16", "t1", "s2"}));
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
  const passes::HlslSource* trace =
      passes::findHlsl(render::traceShader(TracePath::RayQuery).shader);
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
  const d3d12::RootLayout layout = d3d12::traceRootLayout();
  std::set<std::string> expected = {"b0"};
  for (const d3d12::RootParameter& p : layout.parameters)
    for (const d3d12::TableEntry& e : p.entries)
      expected.insert(reg(p.kind == d3d12::RootParameterKind::SrvTable ? 't' : 'u', e.binding));
  for (uint32_t s : layout.staticSamplers) expected.insert(reg('s', s));
  EXPECT_EQ(registers(passes::findHlsl("trace_rayquery")->text), expected);
}

// Every trace pass declares exactly the slots of its family in the one slot table (a sampled
// image also its sampler), so the table, not a list per backend, says what each pass binds.
TEST(D3D12Hlsl, TracePassesDeclareTheirSlotFamily) {
  for (const render::TraceShader& pass :
       {render::traceShader(TracePath::RayQuery), render::traceShader(TracePath::Compute),
        render::cellShader()}) {
    const char* name = pass.shader;
    const passes::SlotFamily family = pass.family;
    std::set<std::string> expected = {"b0"};
    for (const passes::SlotInfo& s : passes::familySlots(family)) {
      expected.insert(reg(s.slotClass() == passes::SlotClass::Srv ? 't' : 'u', s.binding));
      if (s.type == passes::SlotType::SampledImage3D) expected.insert(reg('s', s.binding));
    }
    const passes::HlslSource* src = passes::findHlsl(name);
    ASSERT_NE(src, nullptr) << name;
    EXPECT_EQ(registers(src->text), expected) << name;
  }
}

// How often `what` occurs in the text.
size_t count(std::string_view text, std::string_view what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string_view::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The shaders are FP32 only (shaders/fix_hlsl.cmake fails the build on a `double`; this checks
// what was embedded), and the double-sqrt rewrite of earlier builds is gone.
TEST(D3D12Hlsl, NoDoubleReachesDxc) {
  for (const passes::HlslSource& src : passes::embeddedHlsl()) {
    EXPECT_EQ(src.text.find("double"), std::string_view::npos) << src.name;
    EXPECT_EQ(src.text.find("bl_sqrt_rn"), std::string_view::npos) << src.name;
  }
}

// blSqrt reaches HLSL as shaders/lib/sqrt_rn.h's correction (inlined by spirv-opt), as the
// build's BL_SQRT_MODE says: in every construction pass, each integer correction reads its
// device sqrt only as bits (asuint(sqrt(...)), the guess of blSqrtFromGuessInt), next to the
// subnormal normalization (firstbithigh) and the quiet NaN of a negative input; with the fast
// path (mode 2, the default), every blSqrt also has a plain device sqrt split by Veltkamp
// (4097.0f * s) before that fallback. The render step's trace_rayquery uses a plain sqrt for the
// sky colour only.
// With BL_SQRT_MODE=0 (the driver's sqrt, for timing) no pass may carry a correction.
// sqrt_check (a self-check with a perturbed device sqrt, not a pass) is left out.
TEST(D3D12Hlsl, BlSqrtIsTheCorrectedAlgorithm) {
  size_t using_ = 0;
  for (const passes::HlslSource& src : passes::embeddedHlsl()) {
    const std::string_view name(src.name);
    if (name.starts_with("trace_") || name == "sqrt_check") continue;
    if (BL_TEST_SQRT_MODE == 0) {
      EXPECT_EQ(count(src.text, "asuint(sqrt("), 0u) << src.name;
      EXPECT_EQ(count(src.text, "4097.0f * "), 0u) << src.name;
      using_ += count(src.text, "sqrt(") > 0 ? 1 : 0;
      continue;
    }
    const size_t sqrts = count(src.text, "sqrt("), asBits = count(src.text, "asuint(sqrt(");
    if (BL_TEST_SQRT_MODE == 2) {
      EXPECT_EQ(sqrts, 2 * asBits) << src.name;
      EXPECT_EQ(count(src.text, "4097.0f * "), asBits) << src.name;
    } else {
      EXPECT_EQ(asBits, sqrts) << src.name;
    }
    if (sqrts == 0) continue;
    ++using_;
    EXPECT_NE(src.text.find("firstbithigh("), std::string_view::npos) << src.name;
    EXPECT_NE(src.text.find("0x7fc00000u"), std::string_view::npos) << src.name;
  }
  EXPECT_GE(using_, 5u);  // count_children, cull_edits_*, evaluate_bricks_*
}

}  // namespace
}  // namespace bl
