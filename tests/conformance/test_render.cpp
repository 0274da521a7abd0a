// test_render.cpp — the Vulkan ray-query render step against the CPU renderer (core/render), on
// the same atlas, camera and image size, with the validation layer on: hit masks agree on
// >= 99.9% of pixels, depths within half a voxel where both hit, no holes at brick seams.
#include "core/render/render_step.h"
#include "render_compare.h"

namespace bl::conformance {
namespace {

constexpr TracePath kRayQueryPath = TracePath::RayQuery;

TEST(Render, DefaultSceneMatchesCpu) {
  ValidationScope validation;
  // The shaded images differ only where the sRGB curve (pow) or a shadow ray differs.
  expectMatchesCpu(bundledScene("default.json"), kRayQueryPath, render::View::Shaded,
                   "scenes/default.json");
}

// The stored colours as albedo (unlit): the GPU's interpolation (shaders/lib/albedo.h) is the
// CPU's, so the images differ only where a hit lands in another cell; and the scene's colours
// are really there (red die, gold ring, blue drops).
TEST(Render, AlbedoViewMatchesCpu) {
  ValidationScope validation;
  BothImages r = expectMatchesCpu(bundledScene("default.json"), kRayQueryPath, render::View::Albedo,
                                  "scenes/default.json, albedo view");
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
  expectSameHits(renderBoth(sphereTestScene(), kRayQueryPath), "sphere");
}

TEST(Render, DepthViewMatchesCpu) {
  ValidationScope validation;
  expectMatchesCpu(torusTestScene(), kRayQueryPath, render::View::Depth, "torus, depth view", 1,
                   0.999);
}

// A tilted box: no holes at brick seams (render_compare.h).
TEST(Render, NoHolesAtBrickSeams) {
  expectNoHolesAtBrickSeams(kRayQueryPath);
}

TEST(Render, PlanRejectsBadInput) {
  render::RenderStepInput in;
  in.width = 0;
  in.height = 10;
  EXPECT_FALSE(render::planRenderStep(in).ok());
}

}  // namespace
}  // namespace bl::conformance
