// render_compare.cpp — see render_compare.h.
#include "render_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "backends/vulkan/device.h"
#include "core/reference/reference.h"
#include "backends/vulkan/render.h"
#include "core/render/frame_jobs.h"
#include "core/render/render_step.h"
#include "core/scene_json.h"

namespace bl::conformance {

namespace {
// v rotated by the inverse of the unit quaternion q (x, y, z, w): world -> local.
dvec3 rotateInverse(const dquat& q, const dvec3& v) {
  const dvec3 u{-q[0], -q[1], -q[2]};
  const double w = q[3];
  auto cross = [](const dvec3& a, const dvec3& b) {
    return dvec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  const dvec3 t = cross(u, v);
  const dvec3 t2{2 * t[0], 2 * t[1], 2 * t[2]};
  const dvec3 c = cross(u, t2);
  return {v[0] + w * t2[0] + c[0], v[1] + w * t2[1] + c[1], v[2] + w * t2[2] + c[2]};
}

// `step` on `path` replayed over `build` by a fresh frame replayer (its pipelines made anew).
Result<GpuRenderResult> renderWith(const vk::Device& device, const vk::GpuBuild& build,
                                   const render::RenderStep& step, TracePath path) {
  auto frame = render::planFrame(step, path, build.plan);
  if (!frame) return frame.failure();
  auto replayer = vk::FrameReplayer::create(device);
  if (!replayer) return replayer.failure();
  return (*replayer)->render(build, *frame);
}
}  // namespace

BothImages renderBoth(const Scene& scene, TracePath path, render::View view,
                      const RenderCase& rc) {
  BothImages out;
  GpuBackend* gpuBackend = backend();
  if (!gpuBackend) return out;
  const bool rayQuery = path == TracePath::RayQuery;
  if (path != TracePath::Compute) {  // compute runs on every Vulkan device
    EXPECT_EQ(rayQuery ? vulkan().device().rayQueryMissing()
                       : vulkan().device().rayTracingPipelineMissing(),
              "")
        << "lavapipe has ray queries and the ray-tracing pipeline";
  }
  BuildOptions options;
  options.lod = rc.lod || rc.buildLod;
  auto built = gpuBackend->build(scene, options, {});
  EXPECT_TRUE(built.ok()) << (built.ok() ? "" : built.error());
  if (!built.ok()) return out;
  out.atlas = std::move(built->atlas);
  if (view == render::View::Edits) {
    // A GPU build's atlas has no per-brick edit counts (the GPU trace reads them from its
    // brick records); the CPU reference's atlas, the same bricks in the same order, has.
    auto reference = reference::construct(scene, options);
    EXPECT_TRUE(reference.ok()) << (reference.ok() ? "" : reference.error());
    if (!reference.ok()) return out;
    EXPECT_EQ(reference->atlas.coords, out.atlas.coords) << "the CPU and GPU bricks differ";
    out.atlas.editCounts = reference->atlas.editCounts;
    if (options.lod) out.atlas.coarser[0].editCounts = reference->atlas.coarser[0].editCounts;
  }
  const vk::GpuBuild* build = vulkan().lastBuild();
  EXPECT_NE(build, nullptr);
  if (!build) return out;

  out.camera = rc.camera  ? *rc.camera
               : scene.camera ? *scene.camera
                              : render::defaultCamera(out.atlas, rc.width, rc.height);
  render::RenderOptions ro;
  ro.width = rc.width;
  ro.height = rc.height;
  ro.camera = out.camera;
  ro.view = view;
  ro.lod = rc.lod;
  out.cpu = render::renderAtlas(out.atlas, ro);

  auto step = render::planRenderStep(render::renderStepInput(
      out.atlas, ro, build->plan, build->atlas.extent(), build->leafBrickCount));
  EXPECT_TRUE(step.ok()) << (step.ok() ? "" : step.error());
  if (!step.ok()) return out;
  auto gpu = renderWith(vulkan().device(), *build, *step, path);
  EXPECT_TRUE(gpu.ok()) << (gpu.ok() ? "" : gpu.error());
  if (!gpu.ok()) return out;
  out.gpu = std::move(*gpu);
  out.ok = true;
  return out;
}

Scene bundledScene(const std::string& name) {
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/" + name);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error());
  return scene.ok() ? *scene : Scene{};
}

Scene sphereTestScene() {
  Scene scene;
  scene.voxelSize = 0.02;
  scene.edits.push_back(makeEdit(Shape::Sphere, {0.6, 0, 0, 0}, {0.1, -0.2, 0.3}));
  return scene;
}

Scene torusTestScene() {
  Scene scene;
  scene.voxelSize = 0.025;
  scene.edits.push_back(makeEdit(Shape::Torus, {0.5, 0.15, 0, 0}, {0, 0, 0}, Op::Union, 0, 1,
                                 quatFromEulerDegrees(30, 0, 20)));
  return scene;
}

BothImages expectMatchesCpu(const Scene& scene, TracePath path, render::View view,
                            const std::string& what, int tolerance, double fraction) {
  BothImages r = renderBoth(scene, path, view);
  expectSameHits(r, what);
  EXPECT_GE(double(closeBytes(r, tolerance)), fraction * double(r.gpu.rgba.size())) << what;
  return r;
}

void expectSameHits(const BothImages& r, const std::string& what, double depthVoxels,
                    double minHits) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.gpu.pixels.size(), r.cpu.depth.size());
  const float tolerance = float(depthVoxels * r.atlas.voxelSize);
  size_t disagree = 0, cpuOnly = 0, common = 0, farDepth = 0;
  float worst = 0;
  for (size_t i = 0; i < r.cpu.depth.size(); ++i) {
    const bool gpuHit = r.gpu.pixels[i].flags & 1u;
    const bool cpuHit = std::isfinite(r.cpu.depth[i]);
    if (gpuHit != cpuHit) {
      ++disagree;
      cpuOnly += cpuHit;
      continue;
    }
    if (!gpuHit) continue;
    ++common;
    const float e = std::fabs(r.gpu.pixels[i].t - r.cpu.depth[i]);
    worst = std::max(worst, e);
    if (!(e <= tolerance)) ++farDepth;
  }
  const size_t n = r.cpu.depth.size();
  EXPECT_GT(double(common), minHits * double(n)) << "the view should show the surface";
  EXPECT_LE(double(disagree), 0.001 * double(n))
      << disagree << " of " << n << " pixels differ in hit/miss";
  EXPECT_EQ(farDepth, 0u) << "worst depth difference " << worst << " (tolerance: " << tolerance
                          << ")";
  EXPECT_EQ(r.gpu.hitPixels, uint64_t(common + (disagree - cpuOnly)));
  std::printf(
      "[ render ] %s: %zu bricks, %dx%d, %zu hit pixels, %zu hit/miss differences, worst "
      "depth %.3g voxel, AS build %.2f ms, trace %.2f ms, BLAS %llu bytes\n",
      what.c_str(), r.atlas.brickCount(), r.gpu.width, r.gpu.height, common, disagree,
      double(worst / float(r.atlas.voxelSize)), r.gpu.asBuildMs, r.gpu.traceMs,
      (unsigned long long)r.gpu.accelSizes.blasBytes);
}

size_t closeBytes(const BothImages& r, int tolerance) {
  size_t close = 0;
  for (size_t i = 0; i < r.gpu.rgba.size(); ++i)
    close += std::abs(int(r.gpu.rgba[i]) - int(r.cpu.rgba[i])) <= tolerance;
  return close;
}

void expectNoHolesAtBrickSeams(TracePath path) {
  ValidationScope validation;
  Scene scene;
  scene.voxelSize = 0.02;
  const dvec3 centre{0.03, 0.01, -0.02};
  const dquat rot = quatFromEulerDegrees(17, 33, 8);
  const double half = 0.55;
  scene.edits.push_back(makeEdit(Shape::Box, {half, half, half, 0}, centre, Op::Union, 0, 1, rot));
  BothImages r = renderBoth(scene, path);
  expectSameHits(r, "tilted box");
  ASSERT_TRUE(r.ok);
  const render::Pinhole pin = render::makePinhole(r.camera, kRenderWidth, kRenderHeight);
  const double inner = half - 2 * scene.voxelSize;
  size_t inside = 0, holes = 0;
  for (int j = 0; j < kRenderHeight; ++j)
    for (int i = 0; i < kRenderWidth; ++i) {
      const dvec3 d = rotateInverse(rot, render::pixelDirection(pin, i, j));
      const dvec3 o = rotateInverse(
          rot, {pin.eye[0] - centre[0], pin.eye[1] - centre[1], pin.eye[2] - centre[2]});
      double t0 = 0, t1 = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        const double ta = (-inner - o[a]) / d[a], tb = (inner - o[a]) / d[a];
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
      }
      if (!(t0 <= t1)) continue;
      ++inside;
      holes += (r.gpu.pixels[size_t(j) * kRenderWidth + size_t(i)].flags & 1u) == 0;
    }
  EXPECT_GT(inside, size_t(kRenderWidth * kRenderHeight / 10));
  EXPECT_EQ(holes, 0u) << "miss pixels inside the box's silhouette";
}

}  // namespace bl::conformance
