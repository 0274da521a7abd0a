// test_passes.cpp — the pass list against the shaders: every pass binds exactly the slots its
// SPIR-V declares (read from the embedded modules), SRV slots are read-only buffers and UAV
// slots are not, plus the devices list and the build report.
#include <map>
#include <set>

#include "backends/vulkan/construction.h"
#include "conformance.h"
#include "core/passes/spirv_blobs.h"
#include "core/render/render_step.h"

namespace bl::conformance {
namespace {

struct DeclaredBinding {
  uint32_t set = 0;
  bool readOnlyBuffer = false;  // a buffer block whose members are all NonWritable
  bool image = false;
};

// A minimal SPIR-V reader: descriptor bindings of the module's resource variables.
std::map<uint32_t, DeclaredBinding> declaredBindings(const passes::SpirvBlob& blob) {
  enum : uint32_t {
    OpTypeImage = 25,
    OpTypeStruct = 30,
    OpTypePointer = 32,
    OpVariable = 59,
    OpDecorate = 71,
    OpMemberDecorate = 72,
    DecorationNonWritable = 24,
    DecorationBinding = 33,
    DecorationSet = 34
  };
  std::map<uint32_t, uint32_t> binding, set, pointee, variableType;
  std::map<uint32_t, std::set<uint32_t>> nonWritableMembers;
  std::map<uint32_t, uint32_t> memberCount;
  std::set<uint32_t> images;
  const uint32_t* w = blob.words;
  for (size_t i = 5; i < blob.wordCount;) {
    uint32_t count = w[i] >> 16, op = w[i] & 0xffff;
    if (count == 0) break;
    if (op == OpDecorate && w[i + 2] == DecorationBinding) binding[w[i + 1]] = w[i + 3];
    if (op == OpDecorate && w[i + 2] == DecorationSet) set[w[i + 1]] = w[i + 3];
    if (op == OpMemberDecorate && w[i + 3] == DecorationNonWritable)
      nonWritableMembers[w[i + 1]].insert(w[i + 2]);
    if (op == OpTypeStruct) memberCount[w[i + 1]] = count - 2;
    if (op == OpTypeImage) images.insert(w[i + 1]);
    if (op == OpTypePointer) pointee[w[i + 1]] = w[i + 3];
    if (op == OpVariable) variableType[w[i + 2]] = w[i + 1];
    i += count;
  }
  std::map<uint32_t, DeclaredBinding> out;
  for (auto [id, b] : binding) {
    DeclaredBinding d;
    d.set = set[id];
    uint32_t type = pointee[variableType[id]];
    d.image = images.count(type) > 0;
    d.readOnlyBuffer =
        !d.image && memberCount[type] > 0 && nonWritableMembers[type].size() == memberCount[type];
    out[b] = d;
  }
  return out;
}

TEST(Passes, BindingsMatchShaderReflection) {
  std::map<passes::ShaderId, std::set<uint32_t>> used;
  Scene s;
  s.voxelSize = 0.05;
  s.edits.push_back(makeEdit(Shape::Sphere, {1, 0, 0, 0}, {0, 0, 0}));
  for (bool cull : {true, false})
    for (uint32_t bits : {8u, 16u})
      for (EvalKernel kernel : {EvalKernel::Column, EvalKernel::ColumnShared,
                                EvalKernel::HalfShared, EvalKernel::SampleShared})
        for (double voxel : {0.0, 0.002}) {  // 2 levels; 4 (wide, thread-per-brick, leaf culls)
          BuildOptions o;
          o.voxelSize = voxel;
          o.cull = cull;
          o.quantBits = bits;
          o.evalKernel = kernel;
          o.mesh = kernel == EvalKernel::Column;  // the mesh passes, once per storage width
          auto grid = makeGrid(s, o);
          ASSERT_TRUE(grid.ok());
          auto plan = passes::planConstruction(*grid, o, gpuEdits(s, *grid),
                                               {5000, 50000, o.mesh ? 5000u : 0u, o.mesh ? 10000u : 0u},
                                               passes::PlanLimits{256, 1ull << 31});
          ASSERT_TRUE(plan.ok()) << plan.error();
          for (const passes::Pass& p : plan->passes) {
            std::set<uint32_t> slots;
            for (const passes::Binding& b : p.bindings) slots.insert(b.slot);
            EXPECT_EQ(slots.size(), p.bindings.size()) << p.label << ": a slot bound twice";
            auto [it, inserted] = used.emplace(p.shader, slots);
            EXPECT_EQ(it->second, slots)
                << p.label << ": bindings differ between passes of one shader";
          }
        }
  // The load plan of a saved atlas (render F.brk on a GPU), 8 and 16 bits.
  for (uint32_t bits : {8u, 16u}) {
    BrickAtlas atlas;
    atlas.quantBits = bits;
    atlas.coords = {{0, 0, 0}, {1, 0, 0}};
    atlas.samples.assign(atlas.coords.size() * 512 * (bits / 8), 0);
    auto plan = passes::planAtlasLoad(atlas, passes::PlanLimits{256, 1ull << 31});
    ASSERT_TRUE(plan.ok()) << plan.error();
    for (const passes::Pass& p : plan->passes) {
      std::set<uint32_t> slots;
      for (const passes::Binding& b : p.bindings) slots.insert(b.slot);
      auto [it, inserted] = used.emplace(p.shader, slots);
      EXPECT_EQ(it->second, slots) << p.label << ": bindings differ between passes of one shader";
    }
  }
  EXPECT_EQ(used.size(), passes::kShaderCount) << "every shader variant is used by some plan";

  for (auto& [shader, slots] : used) {
    const char* name = passes::shaderVariantName(shader);
    const passes::SpirvBlob* blob = passes::findSpirv(name);
    ASSERT_NE(blob, nullptr) << name;
    auto declared = declaredBindings(*blob);
    std::set<uint32_t> declaredSlots;
    for (auto& [b, d] : declared) {
      declaredSlots.insert(b);
      EXPECT_EQ(d.set, 0u) << name << " binding " << b;
      const passes::SlotInfo* slot = passes::findSlot(b);
      ASSERT_NE(slot, nullptr) << name << " declares binding " << b << ", which is no slot";
      EXPECT_EQ(d.image, slot->type == passes::SlotType::StorageImage3D) << name << " binding " << b;
      if (!d.image) {
        EXPECT_EQ(d.readOnlyBuffer, slot->slotClass() == passes::SlotClass::Srv)
            << name << " binding " << b << " (" << slot->role
            << "): SRV slots must be readonly buffers, UAV slots writable";
      }
    }
    EXPECT_EQ(declaredSlots, slots) << name << ": shader bindings differ from the pass list";
  }
}

// The render step's passes as core names them (render::traceShader, cellShader): each SPIR-V
// module declares exactly its slot family, its buffers readonly where the slot is an SRV; the
// ray-tracing pipeline's stages together declare the ray-tracing family.
TEST(Passes, RenderPassesDeclareTheirSlotFamily) {
  auto check = [](const std::vector<const char*>& modules, const render::TraceShader& pass) {
    std::set<uint32_t> declared, expected;
    for (const char* name : modules) {
      const passes::SpirvBlob* blob = passes::findSpirv(name);
      ASSERT_NE(blob, nullptr) << name;
      for (auto& [b, d] : declaredBindings(*blob)) {
        declared.insert(b);
        EXPECT_EQ(d.set, 0u) << name;
        const passes::SlotInfo* slot = passes::findSlot(b);
        ASSERT_NE(slot, nullptr) << name << " declares binding " << b << ", which is no slot";
        EXPECT_TRUE(slot->families & pass.family) << name << ": " << slot->role;
        if (slot->type == passes::SlotType::StorageBuffer) {
          EXPECT_EQ(d.readOnlyBuffer, slot->slotClass() == passes::SlotClass::Srv)
              << name << " binding " << b << " (" << slot->role << ")";
        }
      }
    }
    for (const passes::SlotInfo& s : passes::familySlots(pass.family)) expected.insert(s.binding);
    EXPECT_EQ(declared, expected) << pass.shader;
  };
  const render::TraceShader rq = render::traceShader(TracePath::RayQuery);
  const render::TraceShader compute = render::traceShader(TracePath::Compute);
  const render::TraceShader cells = render::cellShader();
  check({rq.shader}, rq);
  check({compute.shader}, compute);
  check({cells.shader}, cells);
  const std::string rt = render::traceShader(TracePath::Pipeline).shader;
  const std::string stages[] = {rt + "_rgen", rt + "_rint", rt + "_rchit", rt + "_rmiss",
                                rt + "_next_rint"};
  check({stages[0].c_str(), stages[1].c_str(), stages[2].c_str(), stages[3].c_str(),
         stages[4].c_str()},
        render::traceShader(TracePath::Pipeline));
}

TEST(Passes, EveryPassHasALabelAndBarriers) {
  Scene s;
  s.voxelSize = 0.05;
  s.edits.push_back(makeEdit(Shape::Sphere, {1, 0, 0, 0}, {0, 0, 0}));
  BuildOptions o;
  auto grid = makeGrid(s, o);
  ASSERT_TRUE(grid.ok());
  auto plan = passes::planConstruction(*grid, o, gpuEdits(s, *grid), {5000, 50000},
                                       passes::PlanLimits{256, 1ull << 31});
  ASSERT_TRUE(plan.ok());
  for (size_t i = 0; i < plan->passes.size(); ++i) {
    const passes::Pass& p = plan->passes[i];
    EXPECT_FALSE(p.label.empty());
    if (i > 0) {
      EXPECT_NE(p.barrier, passes::Barrier::None) << p.label;
    }
    if (p.dispatch.indirect()) {
      EXPECT_EQ(p.barrier, passes::Barrier::ComputeAndIndirect) << p.label;
      EXPECT_EQ(p.dispatch.argsOffset % sizeof(glsl::DispatchArgs), 0u);
      EXPECT_LT(p.dispatch.argsOffset, plan->resource(p.dispatch.argsBuffer).bytes);
    }
  }
}

TEST(Devices, ListsAtLeastOne) {
  auto devices = vk::listDevices();
  ASSERT_TRUE(devices.ok()) << devices.error();
  ASSERT_FALSE(devices->empty()) << "no Vulkan device; CI must have lavapipe";
  for (const vk::DeviceInfo& d : *devices) {
    EXPECT_FALSE(d.name.empty());
    EXPECT_GE(d.apiVersion, uint32_t(VK_API_VERSION_1_2)) << d.name;
  }
}

TEST(Devices, BadIndexIsAClearError) {
  ValidationScope v;
  ASSERT_TRUE(backend());
  auto bad = vk::makeVulkanBackend(vk::VulkanOptions{.deviceIndex = 99, .validation = true});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("--device 99"), std::string::npos) << bad.error();
  auto best = vk::defaultDeviceIndex();
  ASSERT_TRUE(best.ok()) << best.error();
  // The shared backend still works after a failed second one (volk pointers restored).
  Scene s;
  s.voxelSize = 0.05;
  s.edits.push_back(makeEdit(Shape::Sphere, {1, 0, 0, 0}, {0, 0, 0}));
  expectSameBuild(s, BuildOptions{}, "sphere after a failed device choice");
}

TEST(Report, TimingsAndMemory) {
  ValidationScope v;
  ASSERT_TRUE(backend());
  Scene s;
  s.voxelSize = 0.05;
  s.edits.push_back(makeEdit(Shape::Sphere, {1, 0, 0, 0}, {0, 0, 0}));
  auto out = backend()->build(s, BuildOptions{}, {});
  ASSERT_TRUE(out.ok()) << out.error();
  EXPECT_EQ(out->report.backend, "vulkan");
  std::set<std::string> names;
  for (auto& [name, ms] : out->report.timingsMs) {
    names.insert(name);
    EXPECT_GE(ms, 0.0) << name;
  }
  for (const char* want :
       {"count_children", "scan", "build_children", "cull_edits", "evaluate_bricks"})
    EXPECT_TRUE(names.count(want)) << "no timing for " << want;
  bool atlas = false;
  for (auto& [name, bytes] : out->report.memoryBytes) atlas |= name == "atlas" && bytes > 0;
  EXPECT_TRUE(atlas);
}

}  // namespace
}  // namespace bl::conformance
