// pass_list.cpp — builds the ordered pass list of one construction (see pass_list.h).
#include "pass_list.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <numeric>

#include "dispatch_split.h"

// The push-constant structs (shaders/shared/bl_passes.h) are shared with GLSL, so they cannot
// carry default member initializers; the planner fills them with designated initializers that
// name every field that matters and leave the rest (padding; firstItem, which ranged() sets)
// zero. GCC's -Wextra would flag each omitted field.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace bl::passes {

using glsl::Brick;
using glsl::DispatchArgs;
using glsl::LevelConstants;
using glsl::uvec4;

namespace {

// Levels 1 .. kWideCullLevels cull with a workgroup per brick (cull_edits_*_wide): they hold at
// most 64 and 4096 bricks whose parents' lists are the longest (every edit at level 0).
constexpr uint32_t kWideCullLevels = 2;

struct VariantInfo {
  const char* variant;
  const char* pass;
};
constexpr VariantInfo kVariants[kShaderCount] = {
    {"count_children", "count_children"},
    {"scan_blocks", "scan"},
    {"scan_add", "scan"},
    {"check_budget", "check_budget"},
    {"write_args", "write_args"},
    {"build_children", "build_children"},
    {"build_children_no_cull", "build_children"},
    {"cull_edits_count", "cull_edits"},
    {"cull_edits_write", "cull_edits"},
    {"evaluate_bricks_8", "evaluate_bricks"},
    {"evaluate_bricks_16", "evaluate_bricks"},
    {"write_aabbs", "write_aabbs"},
    {"cull_edits_count_leaf", "cull_edits"},
    {"cull_edits_write_leaf", "cull_edits"},
    {"evaluate_bricks_8_column_shared", "evaluate_bricks"},
    {"evaluate_bricks_16_column_shared", "evaluate_bricks"},
    {"evaluate_bricks_8_half_shared", "evaluate_bricks"},
    {"evaluate_bricks_16_half_shared", "evaluate_bricks"},
    {"evaluate_bricks_8_sample_shared", "evaluate_bricks"},
    {"evaluate_bricks_16_sample_shared", "evaluate_bricks"},
    {"cull_edits_count_wide", "cull_edits"},
    {"cull_edits_write_wide", "cull_edits"},
    {"mesh_count_8", "mesh_count"},
    {"mesh_count_16", "mesh_count"},
    {"mesh_emit_8", "mesh_emit"},
    {"mesh_emit_16", "mesh_emit"},
    {"load_atlas_8", "load_atlas"},
    {"load_atlas_16", "load_atlas"},
};


template <class T>
std::vector<uint8_t> bytesOf(const T* data, size_t count) {
  std::vector<uint8_t> out(count * sizeof(T));
  if (count) std::memcpy(out.data(), data, out.size());
  return out;
}

std::string levelLabel(const char* name, uint32_t level) {
  return std::string(name) + " L" + std::to_string(level);
}

// Records passes and resources in order; the plan's small grammar.
class Planner {
 public:
  Planner(ConstructionPlan& plan, const PlanLimits& limits) : m_plan(plan), m_limits(limits) {}

  ResourceId buffer(std::string name, uint64_t bytes) {
    ResourceDesc d;
    d.name = std::move(name);
    d.bytes = std::max<uint64_t>(bytes, 16);
    if (d.bytes > m_limits.maxBufferBytes && m_error.empty()) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "the %s buffer needs %llu bytes, more than the device allows in one storage "
                    "buffer (maxStorageBufferRange %llu); lower the budgets or use a larger "
                    "voxel size",
                    d.name.c_str(), (unsigned long long)d.bytes,
                    (unsigned long long)m_limits.maxBufferBytes);
      m_error = buf;
    }
    m_plan.resources.push_back(std::move(d));
    return ResourceId{uint32_t(m_plan.resources.size() - 1)};
  }
  ResourceDesc& desc(ResourceId id) { return m_plan.resources[id.index]; }

  template <class C>
  Pass& pass(ShaderId shader, std::string label, std::vector<Binding> bindings,
             const C& constants) {
    Pass p;
    p.shader = shader;
    p.label = std::move(label);
    p.bindings = std::move(bindings);
    p.setConstants(constants);
    p.barrier = m_plan.passes.empty() ? Barrier::None : Barrier::Compute;
    m_plan.passes.push_back(std::move(p));
    return m_plan.passes.back();
  }
  void indirect(Pass& p, uint32_t argsBlock, uint32_t entry) {
    p.dispatch.argsBuffer = m_args;
    p.dispatch.argsOffset = uint64_t(argsBlock * BL_ARGS_BLOCK + entry) * sizeof(DispatchArgs);
    if (p.barrier != Barrier::None) p.barrier = Barrier::ComputeAndIndirect;
  }

  // write_args: a new block of dispatch arguments from counters[counter].
  uint32_t writeArgs(uint32_t counter, const std::string& label) {
    uint32_t block = m_argsBlocks++;
    pass(ShaderId::WriteArgs, label, {{BL_SLOT_COUNTERS, m_counters}, {BL_SLOT_DISPATCH, m_args}},
         glsl::WriteArgsConstants{.countCounter = counter, .firstArgs = block * BL_ARGS_BLOCK});
    return block;
  }

  // Pass `shader` (indirect, over the items of counters[counter], covered by entry `entry` of
  // args block `argsBlock`) as one dispatch, or, when its items (at most maxItems) may cost more
  // than the dispatch bound, as one dispatch per range of items after a write_args of their
  // arguments (dispatch_split.h), each with its first item in constants.firstItem. Ranges
  // after the first need no barrier: they touch other items.
  template <class C>
  void ranged(ShaderId shader, const std::string& label, const std::vector<Binding>& bindings,
              C constants, uint32_t counter, uint32_t argsBlock, uint32_t entry,
              uint64_t maxItems) {
    const uint32_t align = entry == BL_ARGS_PER_THREAD ? BL_WG_LINEAR : 1;
    const uint32_t length = rangeLength(shader, m_editCount, maxItems, m_dispatchWork, align);
    constants.firstItem = 0;
    if (length >= maxItems) {
      indirect(pass(shader, label, bindings, constants), argsBlock, entry);
      return;
    }
    const uint32_t ranges = uint32_t((maxItems + length - 1) / length);
    const uint32_t first = m_argsBlocks;
    m_argsBlocks += ranges;
    Pass& args = pass(ShaderId::WriteArgs, label + " ranges",
                      {{BL_SLOT_COUNTERS, m_counters}, {BL_SLOT_DISPATCH, m_args}},
                      glsl::WriteArgsConstants{.countCounter = counter,
                                               .firstArgs = first * BL_ARGS_BLOCK,
                                               .rangeLength = length});
    args.dispatch.groups = {ranges, 1, 1};
    for (uint32_t r = 0; r < ranges; ++r) {
      constants.firstItem = r * length;
      Pass& p = pass(shader, label + " [" + std::to_string(r) + "]", bindings, constants);
      indirect(p, first + r, entry);
      if (r > 0) p.barrier = Barrier::None;
    }
  }

  void checkBudget(uint32_t counter, uint32_t capacity, uint32_t kind, uint32_t level,
                   const char* what) {
    pass(ShaderId::CheckBudget, levelLabel(what, level), {{BL_SLOT_COUNTERS, m_counters}},
         glsl::CheckBudgetConstants{
             .totalCounter = counter, .capacity = capacity, .overflowKind = kind, .level = level});
  }

  // Exclusive prefix sum of values[0 .. counters[countCounter]) in place (values: the scan
  // buffer unless given; the higher scan levels hold the block sums); the total goes to
  // counters[totalCounter]. Dispatched from `argsBlock`, the block made from countCounter.
  void scan(uint32_t countCounter, uint32_t totalCounter, uint32_t argsBlock, uint32_t level,
            ResourceId values = {}, const char* prefix = "") {
    const uint32_t levels = uint32_t(m_scan.size());
    auto at = [&](uint32_t k) { return k == 0 && values.valid() ? values : m_scan[k]; };
    for (uint32_t k = 0; k < levels; ++k) {
      ResourceId sums = k + 1 < levels ? at(k + 1) : at(k);  // top level: unused
      Pass& p = pass(
          ShaderId::ScanBlocks,
          prefix + levelLabel("scan_blocks", level) + "." + std::to_string(k),
          {{BL_SLOT_COUNTERS, m_counters}, {BL_SLOT_SCAN, at(k)}, {BL_SLOT_SCAN_SUMS, sums}},
          glsl::ScanConstants{.countCounter = countCounter,
                              .scanLevel = k,
                              .totalCounter = totalCounter,
                              .writeTotal = k + 1 == levels ? 1u : 0u});
      indirect(p, argsBlock, BL_ARGS_SCAN + k);
    }
    for (uint32_t k = levels - 1; k-- > 0;) {
      Pass& p = pass(ShaderId::ScanAdd,
                     prefix + levelLabel("scan_add", level) + "." + std::to_string(k),
                     {{BL_SLOT_COUNTERS, m_counters},
                      {BL_SLOT_SCAN, at(k)},
                      {BL_SLOT_SCAN_SUMS, at(k + 1)}},
                     glsl::ScanConstants{.countCounter = countCounter, .scanLevel = k});
      indirect(p, argsBlock, BL_ARGS_SCAN + k);
    }
  }

  ResourceId m_counters, m_args;
  std::vector<ResourceId> m_scan;  // scan level k values
  uint32_t m_argsBlocks = 0;
  uint32_t m_editCount = 0;
  uint64_t m_dispatchWork = 0;  // BuildOptions::dispatchWork
  std::string m_error;

 private:
  ConstructionPlan& m_plan;
  const PlanLimits& m_limits;
};

// The atlas image of `bricks` slots: as flat as the device allows (x first), 8 texels per
// brick per axis; sets plan.atlasSlots and plan.atlas.
Status addAtlas(ConstructionPlan& plan, uint32_t bricks, uint32_t quantBits,
                const PlanLimits& limits) {
  const uint32_t s = std::max(1u, limits.maxAtlasSlotsPerAxis);
  uint32_t nx = std::min(bricks, s);
  uint32_t ny = std::min((bricks + nx - 1) / nx, s);
  uint64_t nz = (uint64_t(bricks) + uint64_t(nx) * ny - 1) / (uint64_t(nx) * ny);
  if (nz > s) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "an atlas of %u bricks does not fit one 3D image of %u bricks per axis", bricks,
                  s);
    return Error{buf};
  }
  plan.atlasSlots = {nx, ny, uint32_t(nz)};
  ResourceDesc d;
  d.name = "atlas";
  d.kind = ResourceKind::Image3D;
  d.extent = {nx * BL_BRICK_SAMPLES, ny * BL_BRICK_SAMPLES, uint32_t(nz) * BL_BRICK_SAMPLES};
  d.format = quantBits == 16 ? ImageFormat::R16Snorm : ImageFormat::R8Snorm;
  d.readback = true;
  plan.resources.push_back(std::move(d));
  plan.atlas = ResourceId{uint32_t(plan.resources.size() - 1)};
  return Ok{};
}

// The mesh export after the leaf level (core/mesh/extract_mesh.cpp runs the same steps):
// mesh_count, a scan of the vertex counts and one of the triangle counts, the two capacity
// checks, and mesh_emit from arguments written after them.
void planMesh(Planner& pl, ConstructionPlan& plan, const Grid& grid, uint32_t argsOfLeaves) {
  const uint32_t leaf = grid.leafLevel;
  const bool wide = grid.quantBits == 16;
  const glsl::MeshConstants mc{.level = grid.levelConstants(leaf),
                               .atlasSlotsX = plan.atlasSlots[0],
                               .atlasSlotsY = plan.atlasSlots[1],
                               .color = plan.color ? 1u : 0u,
                               .originX = float(grid.origin[0]),
                               .originY = float(grid.origin[1]),
                               .originZ = float(grid.origin[2]),
                               .voxelSize = float(grid.voxelSize)};
  Pass& count = pl.pass(wide ? ShaderId::MeshCount16 : ShaderId::MeshCount8,
                        levelLabel("mesh_count", leaf),
                        {{BL_SLOT_COUNTERS, plan.counters},
                         {BL_SLOT_ATLAS, plan.atlas},
                         {BL_SLOT_MESH_VERTEX_OFFSETS, plan.meshVertexOffsets},
                         {BL_SLOT_MESH_TRIANGLE_OFFSETS, plan.meshTriangleOffsets}},
                        mc);
  pl.indirect(count, argsOfLeaves, BL_ARGS_PER_ITEM);
  pl.scan(BL_CTR_BRICKS + leaf, BL_CTR_MESH_VERTICES, argsOfLeaves, leaf, plan.meshVertexOffsets,
          "mesh_vertices ");
  pl.scan(BL_CTR_BRICKS + leaf, BL_CTR_MESH_TRIANGLES, argsOfLeaves, leaf,
          plan.meshTriangleOffsets, "mesh_triangles ");
  pl.checkBudget(BL_CTR_MESH_VERTICES, plan.capacities.meshVertices, BL_OVERFLOW_MESH_VERTICES,
                 leaf, "check_mesh_vertices");
  pl.checkBudget(BL_CTR_MESH_TRIANGLES, plan.capacities.meshTriangles, BL_OVERFLOW_MESH_TRIANGLES,
                 leaf, "check_mesh_triangles");
  const uint32_t argsOfEmit = pl.writeArgs(BL_CTR_BRICKS + leaf, levelLabel("write_args mesh", leaf));
  Pass& emit = pl.pass(wide ? ShaderId::MeshEmit16 : ShaderId::MeshEmit8,
                       levelLabel("mesh_emit", leaf),
                       {{BL_SLOT_SRC_BRICKS, plan.leafBricks},
                        {BL_SLOT_COUNTERS, plan.counters},
                        {BL_SLOT_ATLAS, plan.atlas},
                        {BL_SLOT_COLORS, plan.colors},
                        {BL_SLOT_MESH_VERTEX_OFFSETS, plan.meshVertexOffsets},
                        {BL_SLOT_MESH_TRIANGLE_OFFSETS, plan.meshTriangleOffsets},
                        {BL_SLOT_MESH_VERTICES, plan.meshVertices},
                        {BL_SLOT_MESH_TRIANGLES, plan.meshTriangles}},
                       mc);
  pl.indirect(emit, argsOfEmit, BL_ARGS_PER_ITEM);
}

}  // namespace

const char* shaderVariantName(ShaderId id) {
  return kVariants[uint32_t(id)].variant;
}

ShaderId evaluateBricksShader(EvalKernel kernel, uint32_t quantBits) {
  const bool wide = quantBits == 16;
  switch (kernel) {
    case EvalKernel::ColumnShared:
      return wide ? ShaderId::EvaluateBricks16ColumnShared : ShaderId::EvaluateBricks8ColumnShared;
    case EvalKernel::HalfShared:
      return wide ? ShaderId::EvaluateBricks16HalfShared : ShaderId::EvaluateBricks8HalfShared;
    case EvalKernel::SampleShared:
      return wide ? ShaderId::EvaluateBricks16SampleShared : ShaderId::EvaluateBricks8SampleShared;
    case EvalKernel::Column:
      break;
  }
  return wide ? ShaderId::EvaluateBricks16 : ShaderId::EvaluateBricks8;
}
const char* passName(ShaderId id) {
  return kVariants[uint32_t(id)].pass;
}

Result<ConstructionPlan> planConstruction(const Grid& grid, const BuildOptions& options,
                                          const std::vector<glsl::Edit>& edits,
                                          const Capacities& caps, const PlanLimits& limits) {
  ConstructionPlan plan;
  plan.capacities = caps;
  plan.leafLevel = grid.leafLevel;
  plan.editCount = uint32_t(edits.size());
  plan.cull = options.cull;
  const uint32_t n = plan.editCount;
  const uint32_t leaf = grid.leafLevel;
  if (caps.bricks == 0 || (options.cull && caps.listEntries == 0) ||
      (options.mesh && (caps.meshVertices == 0 || caps.meshTriangles == 0)) ||
      (options.lod && caps.coarseSlots == 0))
    return Error{"GPU pool capacities must be at least 1"};
  plan.lod = options.lod;
  plan.coarseCapacity = options.lod ? caps.coarseSlots : 0;
  // Atlas slots and colour bricks: the leaves', then with LOD the coarse bricks'.
  const uint64_t slots = uint64_t(caps.bricks) + plan.coarseCapacity;
  if (slots > UINT32_MAX) return Error{"GPU pool capacities too large for one atlas"};
  Planner pl(plan, limits);
  pl.m_editCount = n;
  pl.m_dispatchWork = options.dispatchWork;
  // Bricks of level l: at most 64^l, and the pool's capacity.
  auto levelItems = [&](uint32_t level) {
    uint64_t most = 1;
    for (uint32_t k = 0; k < level && most < caps.bricks; ++k) most *= BL_CHILDREN;
    return std::min<uint64_t>(most, caps.bricks);
  };

  // ---- Resources ----
  plan.edits = pl.buffer("edits", uint64_t(n) * sizeof(glsl::Edit));
  pl.desc(plan.edits).initial = InitialData::Upload;
  pl.desc(plan.edits).data = bytesOf(edits.data(), edits.size());

  ResourceId identity = pl.buffer("identity_list", uint64_t(n) * 4);
  {
    std::vector<uint32_t> iota(n);
    std::iota(iota.begin(), iota.end(), 0u);
    pl.desc(identity).initial = InitialData::Upload;
    pl.desc(identity).data = bytesOf(iota.data(), iota.size());
  }

  plan.counters = pl.buffer("counters", BL_CTR_COUNT * 4);
  {
    std::vector<uint32_t> c(BL_CTR_COUNT, 0);
    c[BL_CTR_BRICKS + 0] = 1;
    c[BL_CTR_LISTS + 0] = n;
    pl.desc(plan.counters).initial = InitialData::Upload;
    pl.desc(plan.counters).data = bytesOf(c.data(), c.size());
    pl.desc(plan.counters).readback = true;
  }
  pl.m_counters = plan.counters;

  // Ping-pong pools: level l lives in [l % 2].
  ResourceId bricks[2] = {pl.buffer("bricks_even", uint64_t(caps.bricks) * sizeof(Brick)),
                          pl.buffer("bricks_odd", uint64_t(caps.bricks) * sizeof(Brick))};
  {
    Brick top{uvec4(0, 0, 0, 0), uvec4(0, n, 0, 0)};  // level 0: one brick, every edit
    pl.desc(bricks[0]).initial = InitialData::Upload;
    pl.desc(bricks[0]).data = bytesOf(&top, 1);
  }
  plan.brickPools = {bricks[0], bricks[1]};
  ResourceId lists[2];
  if (options.cull) {
    lists[0] = pl.buffer("lists_even", uint64_t(caps.listEntries) * 4);
    lists[1] = pl.buffer("lists_odd", uint64_t(caps.listEntries) * 4);
    plan.listPools = {lists[0], lists[1]};
  }
  // Scan levels: level k holds ceil(capacity / 1024^k) values; the top one fits one block.
  {
    uint64_t items = caps.bricks;
    for (uint32_t k = 0;; ++k) {
      pl.m_scan.push_back(pl.buffer(k == 0 ? "scan" : "scan_sums_" + std::to_string(k), items * 4));
      if (items <= BL_SCAN_BLOCK) break;
      items = (items + BL_SCAN_BLOCK - 1) / BL_SCAN_BLOCK;
    }
    if (pl.m_scan.size() > BL_SCAN_MAX_LEVELS)
      return Error{"brick capacity too large for the scan"};
  }
  pl.m_args = pl.buffer("dispatch_args", 16);  // sized below, once the blocks are counted
  pl.desc(pl.m_args).indirectArgs = true;

  if (auto a = addAtlas(plan, uint32_t(slots), grid.quantBits, limits); !a) return a.failure();
  plan.aabbs = pl.buffer("aabbs", uint64_t(caps.bricks) * 6 * sizeof(float));
  plan.color = options.color;
  plan.colors =
      pl.buffer("colors", options.color ? slots * BL_BRICK_SAMPLE_COUNT * sizeof(uint32_t) : 4);
  plan.mesh = options.mesh;
  if (options.mesh) {
    plan.meshVertexOffsets = pl.buffer("mesh_vertex_offsets", uint64_t(caps.bricks) * 4);
    plan.meshTriangleOffsets = pl.buffer("mesh_triangle_offsets", uint64_t(caps.bricks) * 4);
    plan.meshVertices =
        pl.buffer("mesh_vertices", uint64_t(caps.meshVertices) * sizeof(glsl::MeshVertex));
    plan.meshTriangles = pl.buffer("mesh_triangles", uint64_t(caps.meshTriangles) * 12);
  }
  if (!pl.m_error.empty()) return Error{pl.m_error};

  // ---- Passes, level by level (the CPU reference replays them: core/reference/replay.h) ----
  auto srcLists = [&](uint32_t level) {
    return level == 0 || !options.cull ? identity : lists[level % 2];
  };
  uint32_t argsOfLevel = pl.writeArgs(BL_CTR_BRICKS + 0, "write_args L0");
  for (uint32_t l = 0; l < leaf; ++l) {
    const LevelConstants pc = grid.levelConstants(l);
    const LevelConstants cc = grid.levelConstants(l + 1);
    const ResourceId parents = bricks[l % 2], children = bricks[(l + 1) % 2];

    pl.ranged(ShaderId::CountChildren, levelLabel("count_children", l),
              {{BL_SLOT_EDITS, plan.edits},
               {BL_SLOT_SRC_LISTS, srcLists(l)},
               {BL_SLOT_COUNTERS, plan.counters},
               {BL_SLOT_BRICKS, parents},
               {BL_SLOT_SCAN, pl.m_scan[0]}},
              glsl::ChildrenConstants{.level = pc}, BL_CTR_BRICKS + l, argsOfLevel,
              BL_ARGS_PER_ITEM, levelItems(l));
    pl.scan(BL_CTR_BRICKS + l, BL_CTR_BRICKS + l + 1, argsOfLevel, l);
    pl.checkBudget(BL_CTR_BRICKS + l + 1, caps.bricks, BL_OVERFLOW_BRICKS, l + 1, "check_bricks");
    uint32_t argsOfChildren = pl.writeArgs(BL_CTR_BRICKS + l + 1, levelLabel("write_args", l + 1));

    Pass& build = pl.pass(options.cull ? ShaderId::BuildChildren : ShaderId::BuildChildrenNoCull,
                          levelLabel("build_children", l),
                          {{BL_SLOT_SRC_BRICKS, parents},
                           {BL_SLOT_COUNTERS, plan.counters},
                           {BL_SLOT_BRICKS, children},
                           {BL_SLOT_SCAN, pl.m_scan[0]}},
                          glsl::ChildrenConstants{.level = pc, .brickCapacity = caps.bricks});
    pl.indirect(build, argsOfLevel, BL_ARGS_PER_ITEM);

    if (options.cull) {
      std::vector<Binding> cullBindings = {
          {BL_SLOT_EDITS, plan.edits},      {BL_SLOT_SRC_BRICKS, parents},
          {BL_SLOT_SRC_LISTS, srcLists(l)}, {BL_SLOT_COUNTERS, plan.counters},
          {BL_SLOT_BRICKS, children},       {BL_SLOT_SCAN, pl.m_scan[0]}};
      // Leaves: octant tests; levels 1 and 2 (at most 64 and 4096 bricks, long parent lists):
      // a workgroup per brick; below: a thread per brick (shaders/cull_edits.comp.glsl).
      const bool leafCull = l + 1 == leaf;
      const bool wideCull = !leafCull && l + 1 <= kWideCullLevels;
      const uint32_t cullArgs = wideCull ? BL_ARGS_PER_ITEM : BL_ARGS_PER_THREAD;
      pl.ranged(leafCull   ? ShaderId::CullEditsCountLeaf
                : wideCull ? ShaderId::CullEditsCountWide
                           : ShaderId::CullEditsCount,
                levelLabel("cull_edits_count", l + 1), cullBindings,
                glsl::CullEditsConstants{.level = cc}, BL_CTR_BRICKS + l + 1, argsOfChildren,
                cullArgs, levelItems(l + 1));
      pl.scan(BL_CTR_BRICKS + l + 1, BL_CTR_LISTS + l + 1, argsOfChildren, l + 1);
      pl.checkBudget(BL_CTR_LISTS + l + 1, caps.listEntries, BL_OVERFLOW_LISTS, l + 1,
                     "check_lists");
      // Written after the list check, so that an overflow stops everything that follows.
      argsOfChildren = pl.writeArgs(BL_CTR_BRICKS + l + 1, levelLabel("write_args", l + 1));
      cullBindings.push_back({BL_SLOT_LISTS, lists[(l + 1) % 2]});
      pl.ranged(leafCull   ? ShaderId::CullEditsWriteLeaf
                : wideCull ? ShaderId::CullEditsWriteWide
                           : ShaderId::CullEditsWrite,
                levelLabel("cull_edits_write", l + 1), cullBindings,
                glsl::CullEditsConstants{.level = cc, .listCapacity = caps.listEntries},
                BL_CTR_BRICKS + l + 1, argsOfChildren, cullArgs, levelItems(l + 1));
    }
    argsOfLevel = argsOfChildren;
  }

  const LevelConstants lc = grid.levelConstants(leaf);
  plan.leafBricks = bricks[leaf % 2];
  pl.ranged(evaluateBricksShader(options.evalKernel, grid.quantBits),
            levelLabel("evaluate_bricks", leaf),
            {{BL_SLOT_EDITS, plan.edits},
             {BL_SLOT_SRC_BRICKS, plan.leafBricks},
             {BL_SLOT_SRC_LISTS, srcLists(leaf)},
             {BL_SLOT_COUNTERS, plan.counters},
             {BL_SLOT_ATLAS, plan.atlas},
             {BL_SLOT_COLORS, plan.colors}},
            glsl::EvaluateBricksConstants{.level = lc,
                                          .atlasSlotsX = plan.atlasSlots[0],
                                          .atlasSlotsY = plan.atlasSlots[1],
                                          .color = options.color ? 1u : 0u},
            BL_CTR_BRICKS + leaf, argsOfLevel, BL_ARGS_PER_ITEM, levelItems(leaf));
  if (options.lod) {
    // LOD: the bricks of level leaf - 1, still in their pool with their lists (the leaf level
    // used the other pools), evaluated by the same kernel from their own lists (exact on their
    // balls, which hold their samples: docs/DESIGN.md, "LOD: coarse bricks") into the slots
    // after the leaves. Their count is checked against the coarse slots first, and the
    // arguments written after the check, so that an overflow dispatches nothing.
    const uint32_t coarse = leaf - 1;
    plan.coarseBricks = bricks[coarse % 2];
    pl.checkBudget(BL_CTR_BRICKS + coarse, plan.coarseCapacity, BL_OVERFLOW_COARSE_SLOTS, coarse,
                   "check_coarse_slots");
    const uint32_t argsOfCoarse =
        pl.writeArgs(BL_CTR_BRICKS + coarse, levelLabel("write_args coarse", coarse));
    pl.ranged(evaluateBricksShader(options.evalKernel, grid.quantBits),
              levelLabel("evaluate_bricks coarse", coarse),
              {{BL_SLOT_EDITS, plan.edits},
               {BL_SLOT_SRC_BRICKS, plan.coarseBricks},
               {BL_SLOT_SRC_LISTS, srcLists(coarse)},
               {BL_SLOT_COUNTERS, plan.counters},
               {BL_SLOT_ATLAS, plan.atlas},
               {BL_SLOT_COLORS, plan.colors}},
              glsl::EvaluateBricksConstants{.level = grid.coarseLevelConstants(),
                                            .atlasSlotsX = plan.atlasSlots[0],
                                            .atlasSlotsY = plan.atlasSlots[1],
                                            .color = options.color ? 1u : 0u,
                                            .slotBaseCounter = BL_CTR_BRICKS + leaf},
              BL_CTR_BRICKS + coarse, argsOfCoarse, BL_ARGS_PER_ITEM,
              std::min<uint64_t>(levelItems(coarse), plan.coarseCapacity));
  }
  Pass& aabb = pl.pass(ShaderId::WriteAabbs, levelLabel("write_aabbs", leaf),
                       {{BL_SLOT_SRC_BRICKS, plan.leafBricks},
                        {BL_SLOT_COUNTERS, plan.counters},
                        {BL_SLOT_AABBS, plan.aabbs}},
                       glsl::WriteAabbsConstants{.level = lc,
                                                 .originX = float(grid.origin[0]),
                                                 .originY = float(grid.origin[1]),
                                                 .originZ = float(grid.origin[2]),
                                                 .voxelSize = float(grid.voxelSize)});
  pl.indirect(aabb, argsOfLevel, BL_ARGS_PER_THREAD);
  if (options.mesh) planMesh(pl, plan, grid, argsOfLevel);

  pl.desc(pl.m_args).bytes = uint64_t(pl.m_argsBlocks) * BL_ARGS_BLOCK * sizeof(DispatchArgs);
  return plan;
}

Result<ConstructionPlan> planAtlasLoad(const BrickAtlas& atlas, const PlanLimits& limits,
                                       uint32_t slotCapacity) {
  const uint32_t count = uint32_t(atlas.brickCount());
  if (atlas.brickCount() == 0) return Error{"the atlas has no bricks: nothing to render"};
  if (atlas.brickCount() > UINT32_MAX / BL_BRICK_SAMPLE_COUNT)
    return Error{"the atlas has more bricks than a GPU build can hold"};
  if (!atlas.hasSamples()) return Error{"the atlas holds no samples (they stayed on a GPU)"};
  if (atlas.leafLevel > BL_MAX_LEVELS) return Error{"the atlas's leaf level is out of range"};
  ConstructionPlan plan;
  plan.capacities.bricks = count;
  plan.leafLevel = atlas.leafLevel;
  Planner pl(plan, limits);

  // The leaf bricks as a construction leaves them: coordinates, and the edit count the edits
  // heatmap shows (0 for an atlas read from a file, which stores none).
  plan.leafBricks = pl.buffer("leaf_bricks", uint64_t(count) * sizeof(Brick));
  {
    std::vector<Brick> leaves(count);
    for (uint32_t b = 0; b < count; ++b) {
      const auto& c = atlas.coords[b];
      const uint32_t edits = b < atlas.editCounts.size() ? atlas.editCounts[b] : 0;
      leaves[b] = Brick{uvec4(c[0], c[1], c[2], 0), uvec4(0, edits, 0, 0)};
    }
    pl.desc(plan.leafBricks).initial = InitialData::Upload;
    pl.desc(plan.leafBricks).data = bytesOf(leaves.data(), leaves.size());
  }
  plan.counters = pl.buffer("counters", BL_CTR_COUNT * 4);
  {
    std::vector<uint32_t> c(BL_CTR_COUNT, 0);
    c[BL_CTR_BRICKS + plan.leafLevel] = count;
    pl.desc(plan.counters).initial = InitialData::Upload;
    pl.desc(plan.counters).data = bytesOf(c.data(), c.size());
    pl.desc(plan.counters).readback = true;
  }
  pl.m_counters = plan.counters;
  // The samples as the file holds them (brick order), whole words.
  const ResourceId samples = pl.buffer("samples", atlas.samples.size());
  pl.desc(samples).initial = InitialData::Upload;
  pl.desc(samples).data.assign(atlas.samples.begin(), atlas.samples.end());
  if (auto a = addAtlas(plan, std::max(count, slotCapacity), atlas.quantBits, limits); !a)
    return a.failure();
  plan.aabbs = pl.buffer("aabbs", uint64_t(count) * 6 * sizeof(float));
  plan.color = atlas.hasColors();
  plan.colors = pl.buffer("colors", plan.color ? uint64_t(count) * BL_BRICK_SAMPLE_COUNT * 4 : 4);
  if (plan.color) {
    pl.desc(plan.colors).initial = InitialData::Upload;
    pl.desc(plan.colors).data = bytesOf(atlas.colors.data(), atlas.colors.size());
  }
  plan.edits = pl.buffer("edits", 16);  // bound by no pass; a plan always names one
  pl.m_args = pl.buffer("dispatch_args", 16);
  pl.desc(pl.m_args).indirectArgs = true;
  if (!pl.m_error.empty()) return Error{pl.m_error};

  // Direct dispatches: the counts are known here. Group counts past BL_DISPATCH_WIDTH continue
  // along y, as write_args lays them out (the shaders rebuild the linear index).
  auto groupsOf = [](uint64_t threads) {
    const uint64_t groups = (threads + BL_WG_LINEAR - 1) / BL_WG_LINEAR;
    const uint64_t x = std::min<uint64_t>(groups, BL_DISPATCH_WIDTH);
    return std::array<uint32_t, 3>{uint32_t(x), uint32_t((groups + x - 1) / x), 1};
  };
  const bool wide = atlas.quantBits == 16;
  Pass& load = pl.pass(wide ? ShaderId::LoadAtlas16 : ShaderId::LoadAtlas8, "load_atlas",
                       {{BL_SLOT_SAMPLES, samples}, {BL_SLOT_ATLAS, plan.atlas}},
                       glsl::LoadAtlasConstants{.brickCount = count,
                                                .atlasSlotsX = plan.atlasSlots[0],
                                                .atlasSlotsY = plan.atlasSlots[1]});
  load.dispatch.groups = groupsOf(uint64_t(count) * BL_BRICK_SAMPLE_COUNT / (wide ? 2 : 4));
  // write_aabbs reads only the level's index of its LevelConstants (the leaf brick count).
  Pass& aabb = pl.pass(ShaderId::WriteAabbs, levelLabel("write_aabbs", plan.leafLevel),
                       {{BL_SLOT_SRC_BRICKS, plan.leafBricks},
                        {BL_SLOT_COUNTERS, plan.counters},
                        {BL_SLOT_AABBS, plan.aabbs}},
                       glsl::WriteAabbsConstants{.level = {.index = plan.leafLevel},
                                                 .originX = float(atlas.origin[0]),
                                                 .originY = float(atlas.origin[1]),
                                                 .originZ = float(atlas.origin[2]),
                                                 .voxelSize = float(atlas.voxelSize)});
  aabb.dispatch.groups = groupsOf(count);
  return plan;
}

}  // namespace bl::passes
