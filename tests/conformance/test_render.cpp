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

// A tilted box: no holes at brick seams (render_compare.h).
TEST(Render, NoHolesAtBrickSeams) { expectNoHolesAtBrickSeams(kPath); }

TEST(Render, PlanRejectsBadInput) {
  render::RenderStepInput in;
  in.width = 0;
  in.height = 10;
  EXPECT_FALSE(render::planRenderStep(in).ok());
}

}  // namespace
}  // namespace bl::conformance
