// test_render_pipeline.cpp — the Vulkan render step's ray-tracing-pipeline path
// (backends/vulkan/render_pipeline.h) against the CPU renderer (core/render), on the same atlas,
// camera and image size, with the validation layer on: hit masks agree on >= 99.9% of pixels,
// depths within half a voxel where both hit (the pipeline marches bricks independently, so this
// checks the PENDING fallback of trace_pipeline.rint.glsl at brick faces), shaded colours close.
#include "backends/vulkan/device.h"
#include "core/scene_json.h"
#include "render_compare.h"

namespace bl::conformance {
namespace {

constexpr vk::TracePath kPath = vk::TracePath::Pipeline;

TEST(RenderPipeline, DefaultSceneMatchesCpu) {
  ValidationScope validation;
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  ASSERT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error());
  BothImages r = renderBoth(*scene, kPath);
  expectSameHits(r, "pipeline, scenes/default.json");
  EXPECT_GE(double(closeBytes(r, 2)), 0.99 * double(r.gpu.rgba.size()));
}

TEST(RenderPipeline, AlbedoViewMatchesCpu) {
  ValidationScope validation;
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  ASSERT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error());
  BothImages r = renderBoth(*scene, kPath, render::View::Albedo);
  expectSameHits(r, "pipeline, scenes/default.json, albedo view");
  EXPECT_GE(double(closeBytes(r, 2)), 0.99 * double(r.gpu.rgba.size()));
}

TEST(RenderPipeline, SphereMatchesCpu) {
  ValidationScope validation;
  Scene scene;
  scene.voxelSize = 0.02;
  scene.edits.push_back(makeEdit(Shape::Sphere, {0.6, 0, 0, 0}, {0.1, -0.2, 0.3}));
  BothImages r = renderBoth(scene, kPath);
  expectSameHits(r, "pipeline, sphere");
  EXPECT_GE(double(closeBytes(r, 2)), 0.99 * double(r.gpu.rgba.size()));
}

// Grazing incidence at many brick faces: where a refinement runs past a brick's exit.
TEST(RenderPipeline, TorusDepthViewMatchesCpu) {
  ValidationScope validation;
  Scene scene;
  scene.voxelSize = 0.025;
  scene.edits.push_back(makeEdit(Shape::Torus, {0.5, 0.15, 0, 0}, {0, 0, 0}, Op::Union, 0, 1,
                                 quatFromEulerDegrees(30, 0, 20)));
  BothImages r = renderBoth(scene, kPath, render::View::Depth);
  expectSameHits(r, "pipeline, torus, depth view");
  EXPECT_GE(double(closeBytes(r, 1)), 0.999 * double(r.gpu.rgba.size()));
}

TEST(RenderPipeline, TracePathChoice) {
  vk::VulkanBackend* gpuBackend = backend();
  ASSERT_NE(gpuBackend, nullptr);
  const vk::Device& device = gpuBackend->device();
  auto autoPath = vk::chooseTracePath(device, vk::TracePath::Auto);
  ASSERT_TRUE(autoPath.ok()) << (autoPath.ok() ? "" : autoPath.error());
  EXPECT_EQ(*autoPath, vk::TracePath::RayQuery) << "ray queries first where the device has them";
  auto forced = vk::chooseTracePath(device, vk::TracePath::Pipeline);
  ASSERT_TRUE(forced.ok());
  EXPECT_EQ(*forced, vk::TracePath::Pipeline);
  EXPECT_FALSE(vk::parseTracePath("bogus").ok());
  EXPECT_EQ(*vk::parseTracePath("pipeline"), vk::TracePath::Pipeline);
}

}  // namespace
}  // namespace bl::conformance
