// test_render.cpp — the Vulkan ray-query render step against the CPU renderer (core/render), on
// the same atlas, camera and image size, with the validation layer on: hit masks agree on
// >= 99.9% of pixels, depths within half a voxel where both hit, no holes at brick seams.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/render/render_step.h"
#include "core/scene_json.h"
#include "render_compare.h"

namespace bl::conformance {
namespace {

constexpr int kWidth = kRenderWidth, kHeight = kRenderHeight;
constexpr vk::TracePath kPath = vk::TracePath::RayQuery;

TEST(Render, DefaultSceneMatchesCpu) {
  ValidationScope validation;
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  ASSERT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error());
  BothImages r = renderBoth(*scene, kPath);
  expectSameHits(r, "scenes/default.json");
  // The shaded images differ only where the sRGB curve (pow) or a shadow ray differs.
  EXPECT_GE(double(closeBytes(r, 2)), 0.99 * double(r.gpu.rgba.size()));
}

// The stored colours as albedo (unlit): the GPU's interpolation (shaders/lib/albedo.h) is the
// CPU's, so the images differ only where a hit lands in another cell; and the scene's colours
// are really there (red die, gold ring, blue drops).
TEST(Render, AlbedoViewMatchesCpu) {
  ValidationScope validation;
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  ASSERT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error());
  BothImages r = renderBoth(*scene, kPath, render::View::Albedo);
  expectSameHits(r, "scenes/default.json, albedo view");
  EXPECT_GE(double(closeBytes(r, 2)), 0.99 * double(r.gpu.rgba.size()));
  size_t reddish = 0, bluish = 0;
  for (size_t i = 0; i + 3 < r.gpu.rgba.size(); i += 4) {
    int red = r.gpu.rgba[i], green = r.gpu.rgba[i + 1], blue = r.gpu.rgba[i + 2];
    reddish += red > 200 && green < 150 && blue < 150;
    bluish += blue > 200 && red < 150;
  }
  EXPECT_GT(reddish, r.gpu.rgba.size() / 4 / 50) << "the die is red";
  EXPECT_GT(bluish, 20u) << "the drops are blue";
}

TEST(Render, SphereMatchesCpu) {
  ValidationScope validation;
  Scene scene;
  scene.voxelSize = 0.02;
  scene.edits.push_back(makeEdit(Shape::Sphere, {0.6, 0, 0, 0}, {0.1, -0.2, 0.3}));
  expectSameHits(renderBoth(scene, kPath), "sphere");
}

TEST(Render, DepthViewMatchesCpu) {
  ValidationScope validation;
  Scene scene;
  scene.voxelSize = 0.025;
  scene.edits.push_back(makeEdit(Shape::Torus, {0.5, 0.15, 0, 0}, {0, 0, 0}, Op::Union, 0, 1,
                                 quatFromEulerDegrees(30, 0, 20)));
  BothImages r = renderBoth(scene, kPath, render::View::Depth);
  expectSameHits(r, "torus, depth view");
  EXPECT_GE(double(closeBytes(r, 1)), 0.999 * double(r.gpu.rgba.size()));
}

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

// A tilted box: its faces cross brick faces along many lines. Every pixel whose ray hits the
// box shrunk by two voxels (an analytic silhouette, away from the edges) must be a hit.
TEST(Render, NoHolesAtBrickSeams) {
  ValidationScope validation;
  Scene scene;
  scene.voxelSize = 0.02;
  const dvec3 centre{0.03, 0.01, -0.02};
  const dquat rot = quatFromEulerDegrees(17, 33, 8);
  const double half = 0.55;
  scene.edits.push_back(makeEdit(Shape::Box, {half, half, half, 0}, centre, Op::Union, 0, 1, rot));
  BothImages r = renderBoth(scene, kPath);
  expectSameHits(r, "tilted box");
  ASSERT_TRUE(r.ok);
  const render::Pinhole pin = render::makePinhole(r.camera, kWidth, kHeight);
  const double inner = half - 2 * scene.voxelSize;
  size_t inside = 0, holes = 0;
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth; ++i) {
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
      holes += (r.gpu.pixels[size_t(j) * kWidth + size_t(i)].flags & 1u) == 0;
    }
  EXPECT_GT(inside, size_t(kWidth * kHeight / 10));
  EXPECT_EQ(holes, 0u) << "miss pixels inside the box's silhouette";
}

TEST(Render, PlanRejectsBadInput) {
  render::RenderStepInput in;
  in.width = 0;
  in.height = 10;
  EXPECT_FALSE(render::planRenderStep(in).ok());
}

}  // namespace
}  // namespace bl::conformance
