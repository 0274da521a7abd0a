// test_render_compute.cpp — the Vulkan render step's compute path
// (core/render/frame_jobs.h's compute frame replayed by backends/vulkan/render.h: no ray tracing,
// a DDA over the cell table built on the GPU)
// against the CPU renderer (core/render), on the same atlas, camera and image size, with the
// validation layer on, by the rules of the other paths (render_compare.h: hit masks agree on
// >= 99.9% of pixels, depths within half a voxel where both hit, colours close, no holes at brick
// seams), on every bundled scene; and its pixels against the ray-query path's (the same bricks in
// the same order, the same march: the same pixels, bit for bit, near the origin).
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "backends/vulkan/device.h"
#include "core/render/cell_table.h"
#include "render_compare.h"

namespace bl::conformance {
namespace {

constexpr TracePath kComputePath = TracePath::Compute;

// Spheres of radius 0.5 at `centres`, at voxel size `voxel`.
Scene spheres(double voxel, std::initializer_list<dvec3> centres) {
  Scene scene;
  scene.voxelSize = voxel;
  for (const dvec3& c : centres) scene.edits.push_back(makeEdit(Shape::Sphere, {0.5, 0, 0, 0}, c));
  return scene;
}

// A small image of the spheres near the origin.
render::RenderOptions smallView(int width, int height, dvec3 target) {
  render::RenderOptions ro;
  ro.width = width;
  ro.height = height;
  ro.camera = Camera{{-1.6, -1.2, -1.4}, target, 50.0};
  return ro;
}

TEST(RenderCompute, BundledScenesMatchCpu) {
  ValidationScope validation;
  for (const char* name : {"default.json", "shapes.json", "far_away.json"}) {
    BothImages r = expectMatchesCpu(bundledScene(name), kComputePath, render::View::Shaded,
                                    std::string("compute, scenes/") + name);
    EXPECT_GT(r.gpu.cellBytes, 0u);
    EXPECT_EQ(r.gpu.accelSizes.blasBytes, 0u) << "no acceleration structure";
  }
}

TEST(RenderCompute, AlbedoViewMatchesCpu) {
  ValidationScope validation;
  expectMatchesCpu(bundledScene("default.json"), kComputePath, render::View::Albedo,
                   "compute, scenes/default.json, albedo view");
}

// The edit-count heatmap: a data view stored without the sRGB curve on both sides (the GPU
// trace wrote it linear and the CPU sRGB-encoded until issue 12), misses the sky in sRGB.
TEST(RenderCompute, EditsViewMatchesCpu) {
  ValidationScope validation;
  expectMatchesCpu(bundledScene("default.json"), kComputePath, render::View::Edits,
                   "compute, scenes/default.json, edits view");
}

TEST(RenderCompute, SphereMatchesCpu) {
  ValidationScope validation;
  expectMatchesCpu(sphereTestScene(), kComputePath, render::View::Shaded, "compute, sphere");
}

// Grazing incidence at many brick faces: where a refinement runs past a brick's exit.
TEST(RenderCompute, TorusDepthViewMatchesCpu) {
  ValidationScope validation;
  expectMatchesCpu(torusTestScene(), kComputePath, render::View::Depth,
                   "compute, torus, depth view", 1, 0.999);
}

TEST(RenderCompute, NoHolesAtBrickSeams) {
  expectNoHolesAtBrickSeams(kComputePath);
}

// The same pixels as the ray-query path: hit or miss, hit brick and depth bit for bit, steps
// (the step view) — on the bundled scenes and in the depth view of the torus.
TEST(RenderCompute, HitsIdenticalToRayQuery) {
  ValidationScope validation;
  for (const char* name : {"default.json", "shapes.json", "far_away.json"}) {
    const Scene scene = bundledScene(name);
    BothImages c = renderBoth(scene, kComputePath);
    BothImages q = renderBoth(scene, TracePath::RayQuery);
    ASSERT_TRUE(c.ok && q.ok);
    ASSERT_EQ(c.gpu.pixels.size(), q.gpu.pixels.size());
    size_t differ = 0, hits = 0, hitDiffer = 0, depthDiffer = 0;
    for (size_t i = 0; i < c.gpu.pixels.size(); ++i) {
      const glsl::TracePixel& a = c.gpu.pixels[i];
      const glsl::TracePixel& b = q.gpu.pixels[i];
      hits += a.flags & 1u;
      hitDiffer += (a.flags & 1u) != (b.flags & 1u);
      depthDiffer += (a.flags & 1u) == (b.flags & 1u) && std::memcmp(&a.t, &b.t, sizeof a.t) != 0;
      differ += (a.flags & 1u) != (b.flags & 1u) || a.brick != b.brick ||
                std::memcmp(&a.t, &b.t, sizeof a.t) != 0 || a.steps != b.steps;
    }
    EXPECT_GT(hits, c.gpu.pixels.size() / 20) << name;
    std::printf(
        "[ render ] compute vs rayquery, %s: %zu of %zu pixels differ (%zu hit/miss, %zu "
        "depth)\n",
        name, differ, c.gpu.pixels.size(), hitDiffer, depthDiffer);
    if (std::strcmp(name, "far_away.json") == 0) {
      // 10,000 units from the origin the ray-query path's BLAS holds world-space float boxes
      // (shaders/lib/aabb.h: float ulp there ~ 1/12 voxel), so a brick a ray only grazes may be
      // a candidate on one path and not the other; measured: 0 hit/miss, 1 depth, 170 of 49,152
      // pixels with other step counts. The cell table is grid-relative and exact.
      EXPECT_EQ(hitDiffer, 0u) << name;
      EXPECT_LE(depthDiffer, c.gpu.pixels.size() / 1000) << name;
      continue;
    }
    EXPECT_EQ(differ, 0u) << name << ": pixels whose hit, brick, depth or steps differ ("
                          << hitDiffer << " hit/miss, " << depthDiffer << " depth)";
    EXPECT_EQ(c.gpu.rgba, q.gpu.rgba) << name << ": the images (shadow rays included)";
  }
}

// Two spheres 100 units apart on the diagonal at voxel 0.01: a leaf box of ~1,440 leaf positions
// per axis. A dense grid of cells would need ~4.6e7 of them (over 2^22); the top grid has ~7e5
// blocks (3 MB), a few with a page. From beside one sphere, looking past it towards the other,
// most rays cross the whole empty box: the same pixels as the ray-query path.
TEST(RenderCompute, HugeEmptyBoxHitsIdenticalToRayQuery) {
  ValidationScope validation;
  const Scene scene = spheres(0.01, {{0, 0, 0}, {100, 100, 100}});
  RenderCase rc;
  rc.camera = Camera{{-1.6, -1.2, -1.4}, {0.2, 0.1, 0.15}, 50.0};
  rc.width = 160;
  rc.height = 120;
  BothImages c = renderBoth(scene, kComputePath, render::View::Shaded, rc);
  BothImages q = renderBoth(scene, TracePath::RayQuery, render::View::Shaded, rc);
  ASSERT_TRUE(c.ok && q.ok);
  uint64_t cellsDense = 1;
  for (size_t a = 0; a < 3; ++a) {
    uint32_t lo = UINT32_MAX, hi = 0;
    for (const auto& k : c.atlas.coords) {
      lo = std::min(lo, k[a] / 4);
      hi = std::max(hi, k[a] / 4);
    }
    cellsDense *= hi - lo + 1;
  }
  EXPECT_GT(cellsDense, uint64_t(1) << 22) << "the box a dense cell grid could not hold";
  EXPECT_LT(c.gpu.cellBytes, 8u << 20);
  // Against the CPU renderer: one silhouette pixel (grazing incidence, t = 2.39) is 2.05 voxels
  // nearer on both GPU paths than on the CPU (measured on lavapipe), hence 2.5 voxels here; the
  // half-voxel rule holds on the other scenes. The point of this test is the line after it.
  expectSameHits(c, "compute, two spheres 100 units apart", 2.5, 0.05);
  ASSERT_EQ(c.gpu.pixels.size(), q.gpu.pixels.size());
  size_t differ = 0;
  for (size_t i = 0; i < c.gpu.pixels.size(); ++i) {
    const glsl::TracePixel& a = c.gpu.pixels[i];
    const glsl::TracePixel& b = q.gpu.pixels[i];
    differ += a.flags != b.flags || a.brick != b.brick ||
              std::memcmp(&a.t, &b.t, sizeof a.t) != 0 || a.steps != b.steps;
  }
  std::printf("[ render ] compute vs rayquery, two spheres 100 units apart: %zu of %zu pixels "
              "differ; cell table %llu bytes\n",
              differ, c.gpu.pixels.size(), (unsigned long long)c.gpu.cellBytes);
  EXPECT_EQ(differ, 0u);
}

// --trace auto is compute on lavapipe (a CPU device), but past the compute path's top grid it
// traces with ray queries instead of refusing: two spheres 4,500 units apart (on each axis) at
// voxel 0.05 span 201^3 = 8.1e6 superblocks (over 2^22), which --trace compute refuses in one
// line. Over a box that fits but is sparser than kAutoComputeMaxBlocks (two spheres 200 units
// apart at voxel 0.01: 179^3 = 5.7e6 blocks) auto takes ray queries too, and compute, asked
// for, traces it.
TEST(RenderCompute, AutoTakesRayQueryPastTheTopGridLimit) {
  ValidationScope validation;
  GpuBackend* gpuBackend = backend();
  ASSERT_NE(gpuBackend, nullptr);
  const render::RenderOptions ro = smallView(64, 48, {0.2, 0.1, 0.15});
  {
    auto built = gpuBackend->build(spheres(0.05, {{0, 0, 0}, {4500, 4500, 4500}}),
                                   BuildOptions{}, {});
    ASSERT_TRUE(built.ok()) << built.error();
    auto step = gpuBackend->planRender(built->atlas, ro);
    ASSERT_TRUE(step.ok()) << step.error();
    EXPECT_GT(step->cells.superCount, uint64_t(BL_TRACE_MAX_SUPERS));
    auto forced = gpuBackend->render(built->atlas, ro, TracePath::Compute);
    ASSERT_FALSE(forced.ok());
    EXPECT_NE(forced.error().find("top grid of"), std::string::npos) << forced.error();
    EXPECT_NE(forced.error().find("--trace rayquery|pipeline"), std::string::npos);
    auto chosen = gpuBackend->render(built->atlas, ro, TracePath::Auto);
    ASSERT_TRUE(chosen.ok()) << chosen.error();
    EXPECT_EQ(chosen->path, TracePath::RayQuery);
    ASSERT_EQ(chosen->runs.size(), 1u);
    EXPECT_GT(chosen->runs[0].hitPixels, uint64_t(64 * 48 / 20)) << "the near sphere";
  }
  Scene scene = spheres(0.01, {{0, 0, 0}, {200, 200, 200}});
  auto sparse = gpuBackend->build(scene, BuildOptions{}, {});
  ASSERT_TRUE(sparse.ok()) << sparse.error();
  auto step = gpuBackend->planRender(sparse->atlas, ro);
  ASSERT_TRUE(step.ok()) << step.error();
  EXPECT_GT(step->cells.blockCount, render::kAutoComputeMaxBlocks);
  EXPECT_LE(step->cells.superCount, uint64_t(BL_TRACE_MAX_SUPERS));
  auto chosen = gpuBackend->render(sparse->atlas, ro, TracePath::Auto);
  ASSERT_TRUE(chosen.ok()) << chosen.error();
  EXPECT_EQ(chosen->path, TracePath::RayQuery);
  auto forced = gpuBackend->render(sparse->atlas, ro, TracePath::Compute);
  ASSERT_TRUE(forced.ok()) << forced.error();
  ASSERT_EQ(forced->runs.size(), 1u);
  EXPECT_EQ(forced->runs[0].hitPixels, chosen->runs[0].hitPixels);
  EXPECT_LT(forced->runs[0].cellBytes, uint64_t(4) << 20) << "a word per empty superblock";
  // Within the limit auto stays compute on this device.
  scene.edits.pop_back();
  auto near = gpuBackend->build(scene, BuildOptions{}, {});
  ASSERT_TRUE(near.ok()) << near.error();
  auto small = gpuBackend->render(near->atlas, ro, TracePath::Auto);
  ASSERT_TRUE(small.ok()) << small.error();
  EXPECT_EQ(small->path, TracePath::Compute);
}

// The cell table head is planned once per build: the frames after share it (the same words, not
// a copy), a ray-tracing frame plans none, and the next build gets its own.
TEST(RenderCompute, CellTablePlannedOncePerBuild) {
  ValidationScope validation;
  GpuBackend* gpuBackend = backend();
  ASSERT_NE(gpuBackend, nullptr);
  auto first = gpuBackend->build(spheres(0.02, {{0, 0, 0}}), BuildOptions{}, {});
  ASSERT_TRUE(first.ok()) << first.error();
  const render::RenderOptions ro = smallView(32, 24, {0, 0, 0});
  auto a = gpuBackend->planRender(first->atlas, ro, TracePath::Compute);
  auto b = gpuBackend->planRender(first->atlas, ro, TracePath::Compute);
  auto rays = gpuBackend->planRender(first->atlas, ro, TracePath::RayQuery);
  ASSERT_TRUE(a.ok() && b.ok() && rays.ok());
  ASSERT_NE(a->cells.head, nullptr);
  EXPECT_EQ(a->cells.head, b->cells.head) << "the second frame reuses the first frame's head";
  EXPECT_EQ(rays->cells.head, nullptr);
  EXPECT_EQ(*a->cells.head, render::cellTableHead(first->atlas.coords, a->cells.grid).words);
  auto imageA = gpuBackend->render(first->atlas, ro, TracePath::Compute);
  ASSERT_TRUE(imageA.ok()) << imageA.error();

  auto second = gpuBackend->build(spheres(0.02, {{0, 0, 0}, {4, 0, 0}}), BuildOptions{}, {});
  ASSERT_TRUE(second.ok()) << second.error();
  auto c = gpuBackend->planRender(second->atlas, ro, TracePath::Compute);
  ASSERT_TRUE(c.ok());
  ASSERT_NE(c->cells.head, nullptr);
  EXPECT_NE(c->cells.head, a->cells.head);
  EXPECT_EQ(*c->cells.head, render::cellTableHead(second->atlas.coords, c->cells.grid).words);
  EXPECT_GT(c->cells.grid.dims.x, a->cells.grid.dims.x);
}

TEST(RenderCompute, TracePathChoice) {
  EXPECT_EQ(*parseTracePath("compute"), TracePath::Compute);
  EXPECT_STREQ(tracePathName(TracePath::Compute), "compute");
  GpuBackend* gpuBackend = backend();
  ASSERT_NE(gpuBackend, nullptr);
  auto forced = vk::chooseTracePath(vulkan().device(), TracePath::Compute);
  ASSERT_TRUE(forced.ok());
  EXPECT_EQ(*forced, TracePath::Compute) << "compute needs nothing beyond Vulkan 1.2";
}

}  // namespace
}  // namespace bl::conformance
