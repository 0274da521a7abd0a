// LOD on the GPU (issue 14): a build with coarse bricks rendered by the compute path with
// --lod on (shaders/trace_compute.comp.glsl: a cell's coarse brick where the pixel is at least a
// coarse voxel wide) against the CPU renderer's LOD (CpuTracer::traceLod) on the same atlas,
// camera and size, with the validation layer on, by the render conformance rules
// (render_compare.h), depths within half a coarse voxel; on scenes/colonnade.json with its own
// camera (the far part coarse) and from far away (every hit coarse), shaded and in the level
// view; and with LOD on, where no pixel is wide enough, the same pixels as without.
#include <cstring>

#include "render_compare.h"

namespace bl::conformance {
namespace {

constexpr TracePath kLodPath = TracePath::Compute;

RenderCase lodCase(bool lod, int width, int height, std::optional<Camera> camera = {},
                   bool buildLod = false) {
  RenderCase c;
  c.lod = lod;
  c.width = width;
  c.height = height;
  c.camera = camera;
  c.buildLod = buildLod;
  return c;
}

Camera farCamera() {
  Camera c;
  c.eye = {0, 80, -80};
  c.target = {0, 0, 50};
  c.fovDegrees = 30;
  return c;
}

// The GPU's hit bricks: how many are coarse (brick index >= leaf bricks), and how many of the
// hits both images have name the same brick.
void expectSameBricks(const BothImages& r, size_t minCoarse, const std::string& what) {
  const uint32_t leaves = uint32_t(r.atlas.brickCount());
  size_t coarse = 0, common = 0, same = 0;
  for (size_t i = 0; i < r.gpu.pixels.size(); ++i) {
    const glsl::TracePixel& p = r.gpu.pixels[i];
    if (!(p.flags & 1u) || r.cpu.brick[i] == render::kNoBrick) continue;
    ++common;
    coarse += p.brick >= leaves;
    same += p.brick == r.cpu.brick[i];
  }
  EXPECT_GE(coarse, minCoarse) << what << ": coarse hits on the GPU";
  EXPECT_GE(double(same), 0.99 * double(common)) << what << ": the same brick on both sides";
}

}  // namespace

TEST(RenderLod, ComputeMatchesCpuWithLod) {
  ValidationScope validation;
  const Scene scene = bundledScene("colonnade.json");
  struct Case {
    const char* what;
    RenderCase rc;
    render::View view;
    size_t minCoarse;
    double minHits;
  };
  const Case cases[] = {
      {"colonnade, its camera, 320x180", lodCase(true, 320, 180), render::View::Shaded, 30, 0.05},
      {"colonnade, its camera, level view", lodCase(true, 320, 180), render::View::Level, 30, 0.05},
      // (110 units away the thin colonnade covers under 2% of the image.)
      {"colonnade from far away", lodCase(true, 320, 180, farCamera()), render::View::Shaded, 500,
       0.01},
  };
  for (const Case& c : cases) {
    BothImages r = renderBoth(scene, kLodPath, c.view, c.rc);
    ASSERT_TRUE(r.ok) << c.what;
    ASSERT_EQ(r.atlas.coarser.size(), 1u) << c.what;
    expectSameHits(r, c.what, 2.0, c.minHits);  // depths: half a coarse voxel
    EXPECT_GE(double(closeBytes(r, 2)), 0.99 * double(r.gpu.rgba.size())) << c.what;
    expectSameBricks(r, c.minCoarse, c.what);
  }
}

// The default scene at 256 x 192 has no pixel as wide as a coarse voxel: LOD on gives the
// pixels of LOD off on the same build (the compute path's own), bit for bit.
TEST(RenderLod, NoPixelWideEnoughChangesNoPixel) {
  ValidationScope validation;
  const Scene scene = bundledScene("default.json");
  BothImages on =
      renderBoth(scene, kLodPath, render::View::Shaded, lodCase(true, kRenderWidth, kRenderHeight));
  BothImages off = renderBoth(scene, kLodPath, render::View::Shaded,
                              lodCase(false, kRenderWidth, kRenderHeight, {}, true));
  ASSERT_TRUE(on.ok && off.ok);
  ASSERT_EQ(on.gpu.pixels.size(), off.gpu.pixels.size());
  size_t differ = 0;
  for (size_t i = 0; i < on.gpu.pixels.size(); ++i) {
    const glsl::TracePixel& a = on.gpu.pixels[i];
    const glsl::TracePixel& b = off.gpu.pixels[i];
    differ += a.flags != b.flags || a.brick != b.brick || a.steps != b.steps ||
              std::memcmp(&a.t, &b.t, sizeof a.t) != 0;
  }
  EXPECT_EQ(differ, 0u) << "pixels whose hit, brick, depth or steps differ";
}

}  // namespace bl::conformance
