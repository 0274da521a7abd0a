// test_render_pipeline.cpp — the Vulkan render step's ray-tracing-pipeline path
// (backends/vulkan/render_pipeline.h) against the CPU renderer (core/render), on the same atlas,
// camera and image size, with the validation layer on: hit masks agree on >= 99.9% of pixels,
// depths within half a voxel where both hit (the pipeline marches bricks independently, so this
// checks the PENDING fallback of trace_pipeline.rint.glsl at brick faces), shaded colours close.
#include "backends/vulkan/device.h"
#include "render_compare.h"

namespace bl::conformance {
namespace {

constexpr TracePath kPipelinePath = TracePath::Pipeline;

TEST(RenderPipeline, DefaultSceneMatchesCpu) {
  ValidationScope validation;
  expectMatchesCpu(bundledScene("default.json"), kPipelinePath, render::View::Shaded,
                   "pipeline, scenes/default.json");
}

TEST(RenderPipeline, AlbedoViewMatchesCpu) {
  ValidationScope validation;
  expectMatchesCpu(bundledScene("default.json"), kPipelinePath, render::View::Albedo,
                   "pipeline, scenes/default.json, albedo view");
}

TEST(RenderPipeline, SphereMatchesCpu) {
  ValidationScope validation;
  expectMatchesCpu(sphereTestScene(), kPipelinePath, render::View::Shaded, "pipeline, sphere");
}

// Grazing incidence at many brick faces: where a refinement runs past a brick's exit.
TEST(RenderPipeline, TorusDepthViewMatchesCpu) {
  ValidationScope validation;
  expectMatchesCpu(torusTestScene(), kPipelinePath, render::View::Depth,
                   "pipeline, torus, depth view", 1, 0.999);
}

TEST(RenderPipeline, TracePathChoice) {
  GpuBackend* gpuBackend = backend();
  ASSERT_NE(gpuBackend, nullptr);
  const vk::Device& device = vulkan().device();
  auto autoPath = vk::chooseTracePath(device, TracePath::Auto);
  ASSERT_TRUE(autoPath.ok()) << (autoPath.ok() ? "" : autoPath.error());
  EXPECT_EQ(*autoPath, device.info().type == "cpu" ? TracePath::Compute : TracePath::RayQuery)
      << "compute on a CPU device (lavapipe), else ray queries first where the device has them";
  auto forced = vk::chooseTracePath(device, TracePath::Pipeline);
  ASSERT_TRUE(forced.ok());
  EXPECT_EQ(*forced, TracePath::Pipeline);
  EXPECT_FALSE(parseTracePath("bogus").ok());
  EXPECT_EQ(*parseTracePath("pipeline"), TracePath::Pipeline);
}

}  // namespace
}  // namespace bl::conformance
