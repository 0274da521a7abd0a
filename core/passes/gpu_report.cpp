// gpu_report.cpp — see gpu_report.h.
#include "gpu_report.h"

#include <algorithm>
#include <cstring>

namespace bl::passes {

void reportCounters(BuildReport& report, const Grid& grid, const BuildOptions& options,
                    uint32_t editCount, std::span<const uint32_t> counters,
                    const ConstructionPlan& plan) {
  for (uint32_t l = 0; l <= grid.leafLevel; ++l) {
    const uint64_t bricks = counters[BL_CTR_BRICKS + l];
    report.bricksPerLevel.push_back(bricks);
    report.listEntriesPerLevel.push_back(options.cull || l == 0
                                             ? uint64_t(counters[BL_CTR_LISTS + l])
                                             : uint64_t(editCount) * bricks);
  }
  for (const ResourceDesc& d : plan.resources)
    report.memoryBytes.emplace_back(d.name, d.sizeInBytes());

  // In use: the fullest level of each ping-pong pool, the leaf bricks' atlas slots and AABBs;
  // every other resource is used whole.
  const uint64_t leaves = report.bricksPerLevel[grid.leafLevel];
  for (size_t i = 0; i < plan.resources.size(); ++i) {
    const ResourceId id{uint32_t(i)};
    uint64_t used = plan.resources[i].sizeInBytes();
    for (uint32_t parity = 0; parity < 2; ++parity) {
      uint64_t bricks = 0, lists = 0;
      for (uint32_t l = parity; l <= grid.leafLevel; l += 2) {
        bricks = std::max(bricks, report.bricksPerLevel[l]);
        if (l > 0) lists = std::max<uint64_t>(lists, counters[BL_CTR_LISTS + l]);
      }
      if (id == plan.brickPools[parity]) used = bricks * sizeof(glsl::Brick);
      if (id == plan.listPools[parity]) used = lists * 4;
    }
    // With LOD the coarse bricks' slots follow the leaves'.
    const uint64_t coarse = plan.lod ? report.bricksPerLevel[grid.leafLevel - 1] : 0;
    if (id == plan.atlas) used = (leaves + coarse) * BL_BRICK_SAMPLE_COUNT * (grid.quantBits / 8);
    if (id == plan.aabbs) used = leaves * 6 * sizeof(float);
    report.memoryUsedBytes.emplace_back(plan.resources[i].name,
                                        std::min(used, plan.resources[i].sizeInBytes()));
  }
}

void setAtlasHeader(BrickAtlas& atlas, const Grid& grid) {
  atlas.voxelSize = grid.voxelSize;
  atlas.origin = grid.origin;
  atlas.leafLevel = grid.leafLevel;
  atlas.band = grid.band;
  atlas.quantBits = grid.quantBits;
}

EditsPerBrick editsPerBrick(std::span<const glsl::Brick> leaves) {
  EditsPerBrick s;
  if (leaves.empty()) return s;
  s.min = UINT32_MAX;
  for (const glsl::Brick& leaf : leaves) {
    s.min = std::min(s.min, leaf.list.y);
    s.max = std::max(s.max, leaf.list.y);
    s.total += leaf.list.y;
  }
  s.mean = double(s.total) / double(leaves.size());
  return s;
}

void reportProgress(const ProgressFn& progress, const BuildReport& report, const Grid& grid) {
  if (!progress) return;
  for (uint32_t l = 1; l <= grid.leafLevel; ++l)
    progress(l, grid.leafLevel, report.bricksPerLevel[l]);
}

Status readColors(const ConstructionPlan& plan, uint32_t bricks, BrickAtlas& atlas,
                  const ReadBufferFn& read, uint32_t firstSlot) {
  atlas.colors.clear();
  if (!plan.color || bricks == 0) return Ok{};
  const uint64_t slotBytes = BL_BRICK_SAMPLE_COUNT * sizeof(uint32_t);
  const uint64_t bytes = uint64_t(bricks) * slotBytes;
  auto data = read(plan.colors, uint64_t(firstSlot) * slotBytes, bytes);
  if (!data) return data.failure();
  atlas.colors.resize(size_t(bricks) * BL_BRICK_SAMPLE_COUNT);
  std::memcpy(atlas.colors.data(), data->data(), bytes);  // little-endian hosts and devices
  return Ok{};
}

Status readCoarseLevel(const ConstructionPlan& plan, const Grid& grid,
                       std::span<const uint32_t> counters, BrickAtlas& atlas, bool samples,
                       const ReadBufferFn& read) {
  atlas.coarser.clear();
  if (!plan.lod) return Ok{};
  const uint32_t level = grid.leafLevel - 1;
  const uint32_t leaves = counters[BL_CTR_BRICKS + grid.leafLevel];
  const uint32_t count = counters[BL_CTR_BRICKS + level];
  BrickAtlas& coarse = atlas.coarser.emplace_back();
  setAtlasHeader(coarse, grid);
  coarse.voxelSize = grid.voxelSize * BL_CHILDREN_PER_AXIS;
  coarse.leafLevel = level;
  coarse.band = grid.coarseBand;
  coarse.coords.resize(count);
  coarse.editCounts.resize(count);
  if (count == 0) return Ok{};
  auto bricks = read(plan.coarseBricks, 0, uint64_t(count) * sizeof(glsl::Brick));
  if (!bricks) return bricks.failure();
  for (uint32_t b = 0; b < count; ++b) {
    glsl::Brick brick;
    std::memcpy(&brick, bricks->data() + size_t(b) * sizeof brick, sizeof brick);
    coarse.coords[b] = {brick.coord.x, brick.coord.y, brick.coord.z};
    coarse.editCounts[b] = brick.list.y;
  }
  if (!samples) return Ok{};
  // atlas.samples: the leaf slots' samples, then the coarse slots'.
  const size_t brickBytes = size_t(BL_BRICK_SAMPLE_COUNT) * atlas.bytesPerSample();
  const size_t leafBytes = size_t(leaves) * brickBytes;
  if (atlas.samples.size() != leafBytes + size_t(count) * brickBytes)
    return Error{"internal: the coarse bricks' samples were not read back"};
  coarse.samples.assign(atlas.samples.begin() + ptrdiff_t(leafBytes), atlas.samples.end());
  atlas.samples.resize(leafBytes);
  return readColors(plan, count, coarse, read, leaves);  // the slots after the leaves'
}

void reportCoarse(BuildReport& report, const ConstructionPlan& plan, const Grid& grid,
                  std::span<const uint32_t> counters) {
  if (!plan.lod) return;
  const uint64_t count = counters[BL_CTR_BRICKS + grid.leafLevel - 1];
  report.coarseBricks = count;
  report.coarseMemoryBytes =
      count * BL_BRICK_SAMPLE_COUNT * (grid.quantBits / 8 + (plan.color ? sizeof(uint32_t) : 0));
}

Status readMesh(const ConstructionPlan& plan, const std::vector<uint32_t>& counters,
                uint32_t leafBricks, mesh::MeshSoup& soup, const ReadBufferFn& read) {
  soup = {};
  if (!plan.mesh) return Ok{};
  soup.colors = plan.color;
  const uint32_t vertices = counters[BL_CTR_MESH_VERTICES];
  const uint32_t triangles = counters[BL_CTR_MESH_TRIANGLES];
  auto copy = [&](ResourceId id, uint64_t bytes, void* to) -> Status {
    if (bytes == 0) return Ok{};
    auto data = read(id, 0, bytes);
    if (!data) return Error{data.error()};
    std::memcpy(to, data->data(), bytes);  // little-endian hosts and devices
    return Ok{};
  };
  soup.brickVertexOffsets.resize(leafBricks);
  soup.vertices.resize(vertices);
  soup.triangles.resize(size_t(triangles) * 3);
  if (auto s = copy(plan.meshVertexOffsets, uint64_t(leafBricks) * 4, soup.brickVertexOffsets.data()); !s)
    return s;
  if (auto s = copy(plan.meshVertices, uint64_t(vertices) * sizeof(glsl::MeshVertex), soup.vertices.data()); !s)
    return s;
  return copy(plan.meshTriangles, uint64_t(triangles) * 12, soup.triangles.data());
}

}  // namespace bl::passes
