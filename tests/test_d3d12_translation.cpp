// test_d3d12_translation.cpp — the D3D12 backend's translation of the pass list (root
// signature, command signature, resource states; backends/d3d12/layout.h), checked on Linux
// with no D3D12 anywhere: the backend itself only builds for Windows and never runs here.
#include <gtest/gtest.h>

#include <set>

#include "backends/d3d12/layout.h"
#include "core/grid.h"
#include "core/render/render_step.h"
#include "core/scene.h"
#include "small_plan.h"

namespace bl {
namespace {

using d3d12::RootParameterKind;
using d3d12::ViewKind;

passes::ConstructionPlan makePlan(bool cull, uint32_t bits) {
  return testing_plan::smallPlan(Shape::Sphere, {1, 0, 0, 0}, cull, bits);
}

TEST(D3D12Translation, RootLayoutFollowsTheBindingScheme) {
  const d3d12::RootLayout layout = d3d12::constructionRootLayout();
  ASSERT_EQ(layout.parameters.size(), 3u);
  const auto& constants = layout.parameter(RootParameterKind::Constants);
  EXPECT_EQ(constants.baseRegister, 0u);  // cbuffer b0
  EXPECT_EQ(constants.space, 0u);
  EXPECT_EQ(constants.constantCount * 4, sizeof(glsl::PassConstants));
  EXPECT_EQ(constants.constantCount, 20u);

  const auto& srv = layout.parameter(RootParameterKind::SrvTable);
  const auto& uav = layout.parameter(RootParameterKind::UavTable);
  EXPECT_EQ(srv.baseRegister, uint32_t(BL_SLOT_EDITS));     // t0
  EXPECT_EQ(srv.entries.size(), 6u);  // t0..t5 (t3, t4: the trace's TLAS and atlas texture)
  EXPECT_FALSE(srv.entries[BL_SLOT_TLAS].used);
  EXPECT_FALSE(srv.entries[BL_SLOT_ATLAS_TEXTURE].used);
  EXPECT_EQ(uav.baseRegister, uint32_t(BL_SLOT_COUNTERS));  // u16
  EXPECT_EQ(uav.entries.size(), 13u);                       // u16..u28
  EXPECT_EQ(srv.heapOffset, 0u);
  EXPECT_EQ(uav.heapOffset, 6u);
  EXPECT_EQ(layout.descriptorsPerPass, 19u);
  EXPECT_LE(layout.costInDwords(), 64u);  // D3D12's root-signature limit
  EXPECT_EQ(layout.costInDwords(), 22u);

  // Every construction slot has exactly one descriptor, in its class's table, at its register.
  std::set<uint32_t> indices;
  for (const passes::SlotInfo& s : passes::familySlots(passes::kConstructionSlots)) {
    const auto& table = s.slotClass() == passes::SlotClass::Srv ? srv : uav;
    ASSERT_GE(s.binding, table.baseRegister) << s.role;
    const d3d12::TableEntry& e = table.entries[s.binding - table.baseRegister];
    EXPECT_EQ(e.binding, s.binding) << s.role;
    EXPECT_TRUE(e.used) << s.role;
    EXPECT_EQ(e.view, s.type == passes::SlotType::StorageImage3D ? ViewKind::Texture3DSint
                                                               : ViewKind::RawBuffer)
        << s.role;
    uint32_t index = layout.descriptorIndex(s.binding);
    EXPECT_EQ(index, table.heapOffset + s.binding - table.baseRegister) << s.role;
    EXPECT_TRUE(indices.insert(index).second) << s.role << ": descriptor shared with another slot";
  }
  EXPECT_EQ(layout.descriptorIndex(BL_SLOT_ATLAS), 6u + 6u);
  EXPECT_EQ(uav.entries[BL_SLOT_ATLAS - BL_SLOT_COUNTERS].view, ViewKind::Texture3DSint);
}

TEST(D3D12Translation, RootLayoutHasGapsAsNullEntriesAndSkipsEmptyClasses) {
  const passes::SlotInfo slots[] = {{BL_SRV(1), "a", passes::SlotType::StorageBuffer},
                                    {BL_SRV(4), "b", passes::SlotType::StorageBuffer},
                                    {BL_UAV(2), "img", passes::SlotType::StorageImage3D}};
  const d3d12::RootLayout layout = d3d12::rootLayout(slots);
  ASSERT_EQ(layout.parameters.size(), 3u);
  const auto& srv = layout.parameter(RootParameterKind::SrvTable);
  EXPECT_EQ(srv.baseRegister, 1u);
  ASSERT_EQ(srv.entries.size(), 4u);  // t1..t4: t2, t3 are gaps
  EXPECT_TRUE(srv.entries[0].used);
  EXPECT_FALSE(srv.entries[1].used);
  EXPECT_FALSE(srv.entries[2].used);
  EXPECT_TRUE(srv.entries[3].used);
  EXPECT_EQ(layout.descriptorIndex(BL_SRV(4)), 3u);
  EXPECT_EQ(layout.descriptorIndex(BL_UAV(2)), 4u);
  EXPECT_EQ(layout.descriptorsPerPass, 5u);

  const passes::SlotInfo uavOnly[] = {{BL_UAV(0), "c", passes::SlotType::StorageBuffer}};
  const d3d12::RootLayout small = d3d12::rootLayout(uavOnly);
  ASSERT_EQ(small.parameters.size(), 2u);  // constants + the UAV table: no empty SRV table
  EXPECT_EQ(small.parameters[1].kind, RootParameterKind::UavTable);
  EXPECT_EQ(small.parameterIndex(RootParameterKind::UavTable), 1u);
}

TEST(D3D12Translation, CommandSignatureReadsDispatchArgs) {
  const d3d12::CommandSignatureLayout sig = d3d12::dispatchCommandSignature();
  EXPECT_EQ(sig.byteStride, sizeof(glsl::DispatchArgs));
  EXPECT_EQ(sig.byteStride, 16u);
  EXPECT_EQ(sig.dispatchArgumentsOffset, 0u);
  EXPECT_EQ(sig.dispatchArgumentsBytes, 12u);  // D3D12_DISPATCH_ARGUMENTS: 3 UINTs
  EXPECT_FALSE(sig.needsRootSignature);
  // Every indirect pass of a plan reads a whole command inside the arguments buffer, at an
  // offset ExecuteIndirect accepts (a multiple of 4).
  for (bool cull : {true, false}) {
    const passes::ConstructionPlan plan = makePlan(cull, 8);
    size_t indirect = 0;
    for (const passes::Pass& p : plan.passes) {
      if (!p.dispatch.indirect()) continue;
      ++indirect;
      EXPECT_EQ(p.dispatch.argsOffset % 4, 0u) << p.label;
      EXPECT_EQ(p.dispatch.argsOffset % sig.byteStride, 0u) << p.label;
      EXPECT_LE(p.dispatch.argsOffset + sig.dispatchArgumentsBytes,
                plan.resource(p.dispatch.argsBuffer).bytes)
          << p.label;
      EXPECT_TRUE(plan.resource(p.dispatch.argsBuffer).indirectArgs) << p.label;
    }
    EXPECT_GT(indirect, 0u);
  }
}

TEST(D3D12Translation, StatesFollowThePassList) {
  for (bool cull : {true, false})
    for (uint32_t bits : {8u, 16u}) {
      const passes::ConstructionPlan plan = makePlan(cull, bits);
      auto sp = d3d12::planStates(plan);
      ASSERT_TRUE(sp.ok()) << sp.error();
      ASSERT_EQ(sp->passes.size(), plan.passes.size());
      ASSERT_EQ(sp->initial.size(), plan.resources.size());
      for (uint32_t s : sp->initial) EXPECT_EQ(s, uint32_t(d3d12::StateCommon));

      // Replaying the transitions gives every pass exactly the states its bindings need, and
      // every transition starts from the state the resource is really in.
      std::vector<uint32_t> state = sp->initial;
      auto apply = [&](const std::vector<d3d12::Transition>& ts, const std::string& where) {
        for (const d3d12::Transition& t : ts) {
          EXPECT_EQ(state[t.resource.index], t.before)
              << where << ": " << plan.resource(t.resource).name;
          EXPECT_NE(t.before, t.after) << where << ": a transition that changes nothing";
          state[t.resource.index] = t.after;
        }
      };
      apply(sp->upload, "upload");
      for (size_t i = 0; i < plan.resources.size(); ++i) {
        const auto& d = plan.resources[i];
        bool uploaded = d.initial == passes::InitialData::Upload && !d.data.empty();
        EXPECT_EQ(state[i],
                  uploaded ? uint32_t(d3d12::StateCopyDest) : uint32_t(d3d12::StateCommon))
            << d.name;
      }
      size_t uavToSrv = 0;
      for (size_t i = 0; i < plan.passes.size(); ++i) {
        const passes::Pass& p = plan.passes[i];
        apply(sp->passes[i].transitions, p.label);
        for (const passes::Binding& b : p.bindings) {
          bool srv = passes::findSlot(b.slot)->slotClass() == passes::SlotClass::Srv;
          EXPECT_EQ(state[b.resource.index] &
                        (srv ? d3d12::StateNonPixelShaderResource : d3d12::StateUnorderedAccess),
                    srv ? uint32_t(d3d12::StateNonPixelShaderResource)
                        : uint32_t(d3d12::StateUnorderedAccess))
              << p.label << " slot " << b.slot << ": " << d3d12::stateName(state[b.resource.index]);
        }
        if (p.dispatch.indirect()) {
          EXPECT_EQ(state[p.dispatch.argsBuffer.index], uint32_t(d3d12::StateIndirectArgument))
              << p.label;
        }
        EXPECT_EQ(sp->passes[i].uavBarrier, p.barrier != passes::Barrier::None) << p.label;
        for (const d3d12::Transition& t : sp->passes[i].transitions)
          if (t.before == d3d12::StateUnorderedAccess &&
              t.after == d3d12::StateNonPixelShaderResource)
            ++uavToSrv;
      }
      // Ping-pong bricks: written as UAV at one level, read as SRV at the next.
      EXPECT_GT(uavToSrv, 0u);
      // The dispatch arguments alternate between write_args (UAV) and the indirect dispatches.
      const passes::ResourceId args = plan.passes[1].dispatch.argsBuffer;
      ASSERT_TRUE(args.valid());
      size_t argsTransitions = 0;
      for (const auto& pb : sp->passes)
        for (const d3d12::Transition& t : pb.transitions) argsTransitions += t.resource == args;
      EXPECT_GE(argsTransitions, 2u * plan.leafLevel);

      apply(sp->readback, "readback");
      EXPECT_EQ(state, sp->final);
      EXPECT_EQ(state[plan.counters.index], uint32_t(d3d12::StateCopySource));
      EXPECT_EQ(state[plan.atlas.index], uint32_t(d3d12::StateCopySource));
      EXPECT_EQ(state[plan.leafBricks.index], uint32_t(d3d12::StateCopySource));
    }
}

TEST(D3D12Translation, ReadAndWriteOfOneResourceInOnePassIsAnError) {
  passes::Pass p;
  p.label = "bad";
  p.bindings = {{BL_SLOT_SRC_BRICKS, passes::ResourceId{3}},
                {BL_SLOT_BRICKS, passes::ResourceId{3}}};
  auto states = d3d12::passStates(p);
  ASSERT_FALSE(states.ok());
  EXPECT_NE(states.error().find("bad"), std::string::npos);

  // Two read states combine (an SRV that is also the indirect-argument buffer).
  passes::Pass q;
  q.label = "reads";
  q.bindings = {{BL_SLOT_EDITS, passes::ResourceId{1}}};
  q.dispatch.argsBuffer = passes::ResourceId{1};
  auto ok = d3d12::passStates(q);
  ASSERT_TRUE(ok.ok());
  ASSERT_EQ(ok->size(), 1u);
  EXPECT_EQ((*ok)[0].second,
            uint32_t(d3d12::StateNonPixelShaderResource | d3d12::StateIndirectArgument));
  EXPECT_EQ(d3d12::stateName((*ok)[0].second), "NON_PIXEL_SHADER_RESOURCE|INDIRECT_ARGUMENT");
}

TEST(D3D12Translation, TraceRootLayoutMatchesTheGeneratedHlsl) {
  // shaders/trace_rayquery.comp.glsl through spirv-cross: tlas t3, atlas Texture3D t4 (+ s4),
  // leaf bricks ByteAddressBuffer t5, colours ByteAddressBuffer t6, picture RWTexture2D u29,
  // pixels RWByteAddressBuffer u30, and the TraceConstants cbuffer b0.
  const d3d12::RootLayout layout = d3d12::traceRootLayout();
  ASSERT_EQ(layout.parameters.size(), 3u);
  const auto& constants =
      layout.parameters[layout.parameterIndex(d3d12::RootParameterKind::Constants)];
  EXPECT_EQ(constants.baseRegister, 0u);
  EXPECT_EQ(constants.constantCount, sizeof(glsl::TraceConstants) / 4);
  EXPECT_EQ(constants.constantCount, 32u);
  const auto& srv = layout.parameters[layout.parameterIndex(d3d12::RootParameterKind::SrvTable)];
  EXPECT_EQ(srv.baseRegister, uint32_t(BL_SLOT_TLAS));
  ASSERT_EQ(srv.entries.size(), 4u);
  EXPECT_EQ(srv.entries[0].view, ViewKind::AccelerationStructure);
  EXPECT_EQ(srv.entries[1].view, ViewKind::Texture3DSnorm);
  EXPECT_EQ(srv.entries[2].view, ViewKind::RawBuffer);
  EXPECT_EQ(srv.entries[2].binding, uint32_t(BL_SLOT_SRC_BRICKS));
  EXPECT_EQ(srv.entries[3].view, ViewKind::RawBuffer);
  EXPECT_EQ(srv.entries[3].binding, uint32_t(BL_SLOT_SRC_COLORS));
  const auto& uav = layout.parameters[layout.parameterIndex(d3d12::RootParameterKind::UavTable)];
  EXPECT_EQ(uav.baseRegister, uint32_t(BL_SLOT_PICTURE));
  ASSERT_EQ(uav.entries.size(), 2u);
  EXPECT_EQ(uav.entries[0].view, ViewKind::Texture2DUnorm);
  EXPECT_EQ(uav.entries[1].view, ViewKind::RawBuffer);
  EXPECT_EQ(uav.entries[1].binding, uint32_t(BL_SLOT_PIXELS));
  EXPECT_EQ(layout.descriptorsPerPass, 6u);
  EXPECT_EQ(layout.descriptorIndex(BL_SLOT_PIXELS), 5u);
  for (const d3d12::RootParameter& p : layout.parameters)  // no gaps (render.cpp relies on it)
    for (const d3d12::TableEntry& e : p.entries) EXPECT_TRUE(e.used) << e.binding;
  ASSERT_EQ(layout.staticSamplers.size(), 1u);
  EXPECT_EQ(layout.staticSamplers[0], uint32_t(BL_SLOT_ATLAS_TEXTURE));
  EXPECT_LE(layout.costInDwords(), 64u);
}

// The compute path's two passes (render.cpp writes every table entry: no gaps allowed).
TEST(D3D12Translation, ComputeTraceRootLayoutsHaveNoGaps) {
  const d3d12::RootLayout trace = d3d12::familyRootLayout(
      passes::kTraceComputeSlots, uint32_t(sizeof(glsl::TraceConstants) / 4));
  const auto& srv = trace.parameter(RootParameterKind::SrvTable);
  EXPECT_EQ(srv.baseRegister, uint32_t(BL_SLOT_ATLAS_TEXTURE));  // t4..t8
  ASSERT_EQ(srv.entries.size(), 5u);
  EXPECT_EQ(srv.entries[0].view, ViewKind::Texture3DSnorm);
  EXPECT_EQ(srv.entries[BL_SLOT_SRC_CELLS - BL_SLOT_ATLAS_TEXTURE].binding,
            uint32_t(BL_SLOT_SRC_CELLS));
  const auto& uav = trace.parameter(RootParameterKind::UavTable);
  EXPECT_EQ(uav.baseRegister, uint32_t(BL_SLOT_PICTURE));  // u29, u30
  ASSERT_EQ(uav.entries.size(), 2u);
  EXPECT_EQ(uav.entries[0].view, ViewKind::Texture2DUnorm);
  EXPECT_EQ(trace.descriptorsPerPass, 7u);
  ASSERT_EQ(trace.staticSamplers.size(), 1u);
  EXPECT_EQ(trace.staticSamplers[0], uint32_t(BL_SLOT_ATLAS_TEXTURE));

  const d3d12::RootLayout cells =
      d3d12::familyRootLayout(passes::kTraceCellSlots, uint32_t(sizeof(glsl::TraceCellGrid) / 4));
  EXPECT_EQ(cells.parameter(RootParameterKind::Constants).constantCount, 8u);
  EXPECT_EQ(cells.parameter(RootParameterKind::SrvTable).baseRegister,
            uint32_t(BL_SLOT_SRC_BRICKS));
  EXPECT_EQ(cells.parameter(RootParameterKind::UavTable).baseRegister, uint32_t(BL_SLOT_CELLS));
  EXPECT_EQ(cells.descriptorsPerPass, 2u);
  EXPECT_TRUE(cells.staticSamplers.empty());
  for (const d3d12::RootLayout* l : {&trace, &cells})
    for (const d3d12::RootParameter& p : l->parameters)
      for (const d3d12::TableEntry& e : p.entries) EXPECT_TRUE(e.used) << e.binding;
}

TEST(D3D12Translation, TracePathChoice) {
  const d3d12::TraceCaps dxr{.name = "RTX", .rayQuery = true, .software = false};
  const d3d12::TraceCaps noDxr{.name = "GTX 970", .rayQuery = false, .software = false};
  const d3d12::TraceCaps warp{.name = "WARP", .rayQuery = true, .software = true};
  EXPECT_EQ(*d3d12::chooseTracePath(dxr, TracePath::Auto), TracePath::RayQuery);
  EXPECT_EQ(*d3d12::chooseTracePath(noDxr, TracePath::Auto), TracePath::Compute);
  EXPECT_EQ(*d3d12::chooseTracePath(warp, TracePath::Auto), TracePath::Compute);
  EXPECT_EQ(*d3d12::chooseTracePath(dxr, TracePath::Compute), TracePath::Compute);
  EXPECT_EQ(*d3d12::chooseTracePath(noDxr, TracePath::Compute), TracePath::Compute);
  EXPECT_EQ(*d3d12::chooseTracePath(warp, TracePath::RayQuery), TracePath::RayQuery);
  auto none = d3d12::chooseTracePath(noDxr, TracePath::RayQuery);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("GTX 970 has no DXR 1.1"), std::string::npos) << none.error();
  EXPECT_NE(none.error().find("--trace compute"), std::string::npos) << none.error();
  auto pipeline = d3d12::chooseTracePath(dxr, TracePath::Pipeline);
  ASSERT_FALSE(pipeline.ok());
  EXPECT_NE(pipeline.error().find("--trace pipeline"), std::string::npos) << pipeline.error();
}

TEST(D3D12Translation, AdapterChoice) {
  std::vector<d3d12::AdapterCandidate> list = {
      {"Intel UHD", 128ull << 20, false, true},
      {"NVIDIA RTX", 8ull << 30, false, true},
      {"Old GPU", 16ull << 30, false, false},  // no D3D12: never the default
      {"Microsoft Basic Render Driver", 0, true, true},
  };
  auto best = d3d12::chooseAdapter(list, -1);
  ASSERT_TRUE(best.ok()) << best.error();
  EXPECT_EQ(*best, 1u);
  auto first = d3d12::chooseAdapter(list, 0);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(*first, 0u);
  auto software = d3d12::chooseAdapter(list, 3);  // asked for by index: allowed
  ASSERT_TRUE(software.ok());
  EXPECT_EQ(*software, 3u);
  auto noD3d12 = d3d12::chooseAdapter(list, 2);
  ASSERT_FALSE(noD3d12.ok());
  EXPECT_NE(noD3d12.error().find("Old GPU"), std::string::npos);
  auto outOfRange = d3d12::chooseAdapter(list, 7);
  ASSERT_FALSE(outOfRange.ok());
  EXPECT_NE(outOfRange.error().find("--device 7"), std::string::npos);
  // Equal memory: the first one; only software adapters: an error that points at WARP.
  std::vector<d3d12::AdapterCandidate> twins = {{"A", 1 << 30, false, true},
                                                {"B", 1 << 30, false, true}};
  EXPECT_EQ(*d3d12::chooseAdapter(twins, -1), 0u);
  std::vector<d3d12::AdapterCandidate> none = {{"Microsoft Basic Render Driver", 0, true, true}};
  auto err = d3d12::chooseAdapter(none, -1);
  ASSERT_FALSE(err.ok());
  EXPECT_NE(err.error().find("warp"), std::string::npos);
}

// The readback buffer as D3D12's CopyTextureRegion fills a placed footprint (rows rowPitch
// apart, slices rowPitch * height apart, from textureOffset), then unpacked: every brick's
// samples come out in BrickAtlas order, for both texel sizes and partially filled atlases, and
// with slots read past the leaf bricks (an LOD build's coarse bricks follow the leaves).
TEST(D3D12Translation, AtlasReadbackRoundTrip) {
  struct Case {
    uint32_t leaves;
    std::array<uint32_t, 3> slots;
    uint32_t texelBytes;
    uint32_t extra = 0;  // slots read after the leaves'
  };
  for (const Case& c :
       {Case{1, {4, 3, 5}, 1}, Case{3, {4, 3, 5}, 1}, Case{4, {4, 3, 5}, 2}, Case{13, {4, 3, 5}, 1},
        Case{37, {4, 3, 5}, 2}, Case{60, {4, 3, 5}, 1}, Case{100, {33, 3, 2}, 1},
        Case{10, {4, 3, 5}, 1, 3}, Case{0, {4, 3, 5}, 2, 5}, Case{40, {4, 3, 5}, 2, 20}}) {
    const uint32_t count = c.leaves + c.extra;  // slots whose samples are read
    const d3d12::AtlasReadbackLayout l =
        d3d12::atlasReadbackLayout(c.leaves, count, c.slots, c.texelBytes);
    EXPECT_EQ(l.rowPitch % d3d12::kTexturePitchAlignment, 0u);
    EXPECT_EQ(l.textureOffset % d3d12::kTexturePlacementAlignment, 0u);
    EXPECT_GE(l.textureOffset, l.brickBytes);
    EXPECT_GE(l.rowPitch, uint64_t(l.width) * c.texelBytes);
    EXPECT_EQ(l.brickBytes, uint64_t(c.leaves) * sizeof(glsl::Brick));
    // Every brick's slot lies inside the copied box.
    const uint32_t nx = c.slots[0], ny = c.slots[1];
    for (uint32_t b = 0; b < count; ++b) {
      EXPECT_LE((b % nx + 1) * 8, l.width);
      EXPECT_LE((b / nx % ny + 1) * 8, l.height);
      EXPECT_LE((b / (nx * ny) + 1) * 8, l.depth);
    }
    auto texel = [&](uint32_t x, uint32_t y, uint32_t z, uint32_t byte) {
      return uint8_t((x * 7 + y * 131 + z * 31 + byte * 101) & 0xff);
    };
    std::vector<uint8_t> buffer(l.totalBytes, 0xcd);
    for (uint32_t z = 0; z < l.depth; ++z)
      for (uint32_t y = 0; y < l.height; ++y)
        for (uint32_t x = 0; x < l.width; ++x)
          for (uint32_t k = 0; k < c.texelBytes; ++k)
            buffer[l.textureOffset + (uint64_t(z) * l.height + y) * l.rowPitch +
                   uint64_t(x) * c.texelBytes + k] = texel(x, y, z, k);
    std::vector<uint8_t> samples(size_t(count) * 512 * c.texelBytes);
    d3d12::unpackAtlasSamples(l, buffer.data(), samples.data());
    for (uint32_t b = 0; b < count; ++b) {
      const uint32_t sx = b % nx, sy = b / nx % ny, sz = b / (nx * ny);
      for (uint32_t z = 0; z < 8; ++z)
        for (uint32_t y = 0; y < 8; ++y)
          for (uint32_t x = 0; x < 8; ++x)
            for (uint32_t k = 0; k < c.texelBytes; ++k)
              ASSERT_EQ(samples[((size_t(b) * 512 + z * 64 + y * 8 + x) * c.texelBytes) + k],
                        texel(sx * 8 + x, sy * 8 + y, sz * 8 + z, k))
                  << "count " << count << " brick " << b << " sample " << x << "," << y << "," << z;
    }
  }
  const d3d12::AtlasReadbackLayout empty = d3d12::atlasReadbackLayout(0, 0, {4, 3, 5}, 1);
  EXPECT_EQ(empty.totalBytes, 0u);
  const d3d12::AtlasReadbackLayout bricksOnly = d3d12::atlasReadbackLayout(5, 0, {4, 3, 5}, 1);
  EXPECT_EQ(bricksOnly.totalBytes, 5 * sizeof(glsl::Brick));
}

}  // namespace
}  // namespace bl
