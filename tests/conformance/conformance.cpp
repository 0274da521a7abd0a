// conformance.cpp — see conformance.h.
#include "conformance.h"

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "backends/vulkan/construction.h"
#include "core/atlas_diff.h"
#include "core/passes/pass_list.h"
#include "core/scene_json.h"
#include "shaders/lib/aabb.h"

namespace bl::conformance {

GpuBackend* backend() {
  static std::unique_ptr<ConstructionBackend> instance;
  static std::string error;
  if (!instance && error.empty()) {
    auto b = vk::makeVulkanBackend(vk::VulkanOptions{.deviceIndex = -1, .validation = true});
    if (b)
      instance = std::move(*b);
    else
      error = b.error();
  }
  EXPECT_TRUE(instance) << "no Vulkan backend: " << error;
  return instance ? GpuBackend::of(*instance) : nullptr;
}

vk::VulkanReplayer& vulkan() {
  return *vk::vulkanReplayer(*backend());
}

Edit makeEdit(Shape shape, std::array<double, 4> params, dvec3 position, Op op, double blend,
              double scale, dquat rotation) {
  Edit e;
  e.shape = shape;
  e.op = op;
  e.params = params;
  e.position = position;
  e.rotation = rotation;
  e.scale = scale;
  e.blend = blend;
  return e;
}

namespace {

// First differing sample, for a readable failure.
std::string firstDifference(const BrickAtlas& a, const BrickAtlas& b) {
  if (a.coords.size() != b.coords.size())
    return "brick counts " + std::to_string(a.coords.size()) + " vs " + std::to_string(b.coords.size());
  for (size_t i = 0; i < a.coords.size(); ++i)
    if (a.coords[i] != b.coords[i]) return "coordinates differ at brick " + std::to_string(i);
  for (size_t i = 0; i < a.samples.size(); ++i)
    if (a.samples[i] != b.samples[i]) {
      size_t s = i / a.bytesPerSample(), brick = s / 512, j = s % 512;
      return "sample byte " + std::to_string(i) + " (brick " + std::to_string(brick) + ", x" +
             std::to_string(j % 8) + " y" + std::to_string(j / 8 % 8) + " z" + std::to_string(j / 64) +
             "): cpu " + std::to_string(int(a.samples[i])) + " gpu " + std::to_string(int(b.samples[i]));
    }
  if (a.colors.size() != b.colors.size())
    return "colours: " + std::to_string(a.colors.size()) + " on the cpu, " +
           std::to_string(b.colors.size()) + " on the gpu";
  for (size_t i = 0; i < a.colors.size(); ++i)
    if (a.colors[i] != b.colors[i]) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "cpu %08x gpu %08x", a.colors[i], b.colors[i]);
      return "colour of brick " + std::to_string(i / 512) + " sample " + std::to_string(i % 512) +
             ": " + buf;
    }
  return "";
}

}  // namespace

std::vector<BundledScene> bundledSceneFiles() {
  std::vector<BundledScene> out;
  for (const auto& entry : std::filesystem::directory_iterator(BL_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".json") continue;
    auto scene = loadScene(entry.path().string());
    EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error());
    if (scene.ok()) out.push_back({entry.path().filename().string(), std::move(*scene)});
  }
  EXPECT_GE(out.size(), 3u) << "scenes/ holds the bundled scenes";
  return out;
}

size_t expectSameBuild(const Scene& scene, const BuildOptions& options, const std::string& what) {
  SCOPED_TRACE(what);
  GpuBackend* gpuBackend = backend();
  if (!gpuBackend) return 0;
  auto cpu = reference::construct(scene, options);
  auto gpu = gpuBackend->build(scene, options, {});
  EXPECT_EQ(cpu.ok(), gpu.ok()) << (cpu.ok() ? "" : cpu.error()) << " / " << (gpu.ok() ? "" : gpu.error());
  if (!cpu.ok() || !gpu.ok()) {
    if (!cpu.ok() && !gpu.ok()) {
      EXPECT_EQ(cpu.error(), gpu.error());
    }
    return 0;
  }
  const BuildOutput& c = *cpu;
  const BuildOutput& g = *gpu;
  EXPECT_EQ(c.report.bricksPerLevel, g.report.bricksPerLevel);
  EXPECT_EQ(c.report.listEntriesPerLevel, g.report.listEntriesPerLevel);
  EXPECT_EQ(c.report.editsPerBrick.min, g.report.editsPerBrick.min);
  EXPECT_EQ(c.report.editsPerBrick.max, g.report.editsPerBrick.max);
  EXPECT_EQ(c.report.editsPerBrick.total, g.report.editsPerBrick.total);
  EXPECT_EQ(c.atlas.quantBits, g.atlas.quantBits);
  EXPECT_EQ(c.atlas.leafLevel, g.atlas.leafLevel);
  EXPECT_EQ(c.atlas.band, g.atlas.band);
  EXPECT_EQ(c.atlas.origin, g.atlas.origin);
  EXPECT_TRUE(c.atlas.coords == g.atlas.coords && c.atlas.samples == g.atlas.samples &&
              c.atlas.colors == g.atlas.colors)
      << firstDifference(c.atlas, g.atlas);
  EXPECT_EQ(g.atlas.hasColors(), options.color && g.atlas.brickCount() > 0)
      << "colours stored exactly when asked for";
  // LOD: the coarse level, byte for byte (header, coordinates, samples, colours), its edit
  // counts, and the report's figures.
  EXPECT_EQ(g.atlas.coarser.size(), options.lod ? 1u : 0u);
  const CoarseDiff coarse = diffCoarseLevels(c.atlas, g.atlas);
  EXPECT_TRUE(coarse.identical()) << coarseDiffToText(coarse);
  for (size_t k = 0; k < std::min(c.atlas.coarser.size(), g.atlas.coarser.size()); ++k) {
    EXPECT_EQ(c.atlas.coarser[k].editCounts, g.atlas.coarser[k].editCounts);
    EXPECT_TRUE(g.atlas.coarser[k].hasSamples());
    EXPECT_EQ(g.atlas.coarser[k].hasColors(), options.color && g.atlas.coarser[k].brickCount() > 0);
  }
  EXPECT_EQ(c.report.coarseBricks, g.report.coarseBricks);
  EXPECT_EQ(c.report.coarseMemoryBytes, g.report.coarseMemoryBytes);

  // AABBs: written on the GPU, compared with the shared formula evaluated in C++.
  const vk::GpuBuild* build = vulkan().lastBuild();
  EXPECT_NE(build, nullptr);
  if (build && build->leafBrickCount) {
    const size_t n = build->leafBrickCount;
    auto bytes = gpuBackend->readBuildBuffer(build->plan.aabbs, 0, n * 6 * sizeof(float));
    EXPECT_TRUE(bytes.ok()) << bytes.error();
    if (bytes.ok()) {
      std::vector<float> boxes(n * 6);
      std::memcpy(boxes.data(), bytes->data(), bytes->size());
      glsl::vec3 origin(float(c.grid.origin[0]), float(c.grid.origin[1]), float(c.grid.origin[2]));
      float voxel = float(c.grid.voxelSize);
      size_t mismatches = 0;
      for (size_t b = 0; b < n; ++b) {
        glsl::uvec3 cc(c.atlas.coords[b][0], c.atlas.coords[b][1], c.atlas.coords[b][2]);
        glsl::vec3 lo = glsl::leafBrickCorner(cc, 0, origin, voxel);
        glsl::vec3 hi = glsl::leafBrickCorner(cc, 1, origin, voxel);
        const float want[6] = {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z};
        if (std::memcmp(want, &boxes[6 * b], sizeof want) != 0) ++mismatches;
      }
      EXPECT_EQ(mismatches, 0u) << "leaf AABBs differ from shaders/lib/aabb.h";
    }
  }
  return c.atlas.brickCount();
}

}  // namespace bl::conformance
