// LOD on the CPU renderer (issue 14): with BuildOptions::lod the build keeps a coarse brick per
// brick of the level above the leaves, and a ray whose pixel is at least a coarse voxel wide
// where it enters a cell samples that brick (CpuTracer::traceLod, the compute path's rule).
// Checked on scenes/colonnade.json (a floor and columns receding 100 units): the far part is
// coarse and the near part leaves; the LOD image is close to the leaf image; the far view takes
// fewer steps; where no pixel is wide enough, LOD changes no pixel. And the CLI's LOD errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli_run.h"
#include "core/reference/reference.h"
#include "core/render/cpu_tracer.h"
#include "core/render/render_image.h"
#include "core/scene_json.h"

using namespace bl;
using namespace bl::render;
using bl::testing_cli::expectUsageError;

namespace {

BrickAtlas buildWithLod(const std::string& name) {
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/" + name);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error());
  if (!scene.ok()) return {};
  BuildOptions options;
  options.lod = true;
  auto built = reference::construct(*scene, options);
  EXPECT_TRUE(built.ok()) << (built.ok() ? "" : built.error());
  if (!built.ok()) return {};
  EXPECT_EQ(built->atlas.coarser.size(), 1u) << "a build with LOD has the coarse level";
  return std::move(built->atlas);
}

Camera sceneCamera(const std::string& name) {
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/" + name);
  return scene.ok() && scene->camera ? *scene->camera : Camera{};
}

RenderResult renderLod(const CpuTracer& tracer, const Camera& camera, int w, int h, bool lod,
                       View view = View::Shaded) {
  RenderOptions ro;
  ro.width = w;
  ro.height = h;
  ro.camera = camera;
  ro.view = view;
  ro.lod = lod;
  return renderAtlas(tracer, ro);
}

// The colonnade at 320 x 180, its own camera: the LOD threshold (a pixel as wide as a coarse
// voxel, 4 x 0.05) falls at t = 0.2 / (2 tan 15 deg / 180) = 67, inside the 100 units of columns.
constexpr int kW = 320, kH = 180;

}  // namespace

TEST(RenderLod, FarPartSamplesCoarseBricksNearPartLeaves) {
  const BrickAtlas atlas = buildWithLod("colonnade.json");
  ASSERT_EQ(atlas.coarser.size(), 1u);
  const CpuTracer tracer(atlas);
  ASSERT_TRUE(tracer.hasLod());
  const RenderResult r = renderLod(tracer, sceneCamera("colonnade.json"), kW, kH, true);
  const uint32_t leaves = uint32_t(atlas.brickCount());
  size_t coarse = 0, leaf = 0;
  float nearestCoarse = INFINITY, farthestLeaf = 0;
  for (size_t i = 0; i < r.brick.size(); ++i) {
    if (r.brick[i] == kNoBrick) continue;
    if (r.brick[i] >= leaves) {
      ++coarse;
      EXPECT_LT(r.brick[i] - leaves, atlas.coarser[0].brickCount());
      nearestCoarse = std::min(nearestCoarse, r.depth[i]);
    } else {
      ++leaf;
      farthestLeaf = std::max(farthestLeaf, r.depth[i]);
    }
  }
  EXPECT_GT(coarse, 30u) << "the far columns and floor are coarse (a small part of the image)";
  EXPECT_GT(leaf, r.hitPixels / 2) << "the near ones are leaves";
  // A ray goes coarse at the cell it enters past t = 67 (a cell is 28 voxels = 1.4 units).
  const float threshold = 0.2f / (2.0f * std::tan(float(15.0 * M_PI / 180)) / kH);
  EXPECT_GT(nearestCoarse, threshold - 1.5f);
  EXPECT_LT(farthestLeaf, threshold + 1.5f * 1.5f);
}

// LOD is an approximation of the same surface: the hit masks agree almost everywhere, depths
// within two coarse voxels, and the shaded colours stay close; seen from far away (every hit
// coarse) it takes fewer steps than the leaves.
void expectCloseToTheLeafImage(const CpuTracer& tracer, const Camera& camera, double fewerSteps,
                               const std::string& what) {
  SCOPED_TRACE(what);
  const RenderResult on = renderLod(tracer, camera, kW, kH, true);
  const RenderResult off = renderLod(tracer, camera, kW, kH, false);
  size_t disagree = 0, farDepth = 0, close = 0, common = 0;
  uint64_t stepsOn = 0, stepsOff = 0;
  const float coarseVoxel = float(tracer.atlas().coarser[0].voxelSize);
  for (size_t i = 0; i < on.depth.size(); ++i) {
    const bool a = std::isfinite(on.depth[i]), b = std::isfinite(off.depth[i]);
    stepsOn += on.steps[i];
    stepsOff += off.steps[i];
    if (a != b) {
      ++disagree;
      continue;
    }
    common += a;
    if (a && !(std::fabs(on.depth[i] - off.depth[i]) <= 2 * coarseVoxel)) ++farDepth;
  }
  for (size_t k = 0; k < on.rgba.size(); ++k) close += std::abs(int(on.rgba[k]) - int(off.rgba[k])) <= 12;
  ASSERT_GT(common, 500u) << "the view shows the scene";
  // (Silhouettes move by up to a pixel: a coarse voxel is a pixel wide, and the far columns are
  // two coarse voxels across. Measured far away: 20 and 15 of 948 hits.)
  EXPECT_LE(double(disagree), 0.05 * double(common)) << disagree << " pixels hit on one side only";
  EXPECT_LE(double(farDepth), 0.03 * double(common)) << farDepth << " depths off by > 2 coarse voxels";
  EXPECT_GE(double(close), 0.97 * double(on.rgba.size()));
  EXPECT_LE(double(stepsOn), fewerSteps * double(stepsOff))
      << "LOD: " << stepsOn << " steps, leaves: " << stepsOff;
}

TEST(RenderLod, CloseToTheLeafImageAndFewerStepsFarAway) {
  const BrickAtlas atlas = buildWithLod("colonnade.json");
  ASSERT_EQ(atlas.coarser.size(), 1u);
  const CpuTracer tracer(atlas);
  // The scene's own camera: the far part coarse, the near part leaves (no more steps).
  expectCloseToTheLeafImage(tracer, sceneCamera("colonnade.json"), 1.0, "the scene's camera");
  // From 110 units away every hit is coarse: measured 7,122 steps against 10,149.
  Camera far;
  far.eye = {0, 80, -80};
  far.target = {0, 0, 50};
  far.fovDegrees = 30;
  expectCloseToTheLeafImage(tracer, far, 0.8, "far away");
}

// At 960 x 540 the default scene's pixels are far narrower than a coarse voxel everywhere: the
// LOD walk (over the level-above cells) must then give the leaf walk's image bit for bit.
TEST(RenderLod, NoPixelWideEnoughChangesNothing) {
  const BrickAtlas atlas = buildWithLod("default.json");
  ASSERT_EQ(atlas.coarser.size(), 1u);
  const CpuTracer tracer(atlas);
  const Camera camera = sceneCamera("default.json");
  for (View view : {View::Shaded, View::Steps, View::Level}) {
    const RenderResult on = renderLod(tracer, camera, 480, 270, true, view);
    const RenderResult off = renderLod(tracer, camera, 480, 270, false, view);
    EXPECT_EQ(on.rgba, off.rgba) << viewName(view);
    EXPECT_EQ(on.brick, off.brick) << viewName(view);
    EXPECT_EQ(on.steps, off.steps) << viewName(view);
  }
}

// The level view colours a coarse hit differently from a leaf hit.
TEST(RenderLod, LevelViewShowsTheCoarsePart) {
  const BrickAtlas atlas = buildWithLod("colonnade.json");
  ASSERT_EQ(atlas.coarser.size(), 1u);
  const CpuTracer tracer(atlas);
  const RenderResult r =
      renderLod(tracer, sceneCamera("colonnade.json"), kW, kH, true, View::Level);
  const uint32_t leaves = uint32_t(atlas.brickCount());
  size_t orange = 0, coarse = 0;
  for (size_t i = 0; i < r.brick.size(); ++i) {
    if (r.brick[i] == kNoBrick) continue;
    const uint8_t* p = &r.rgba[4 * i];
    const bool warm = p[0] > p[2];  // levelColor: blue leaves, orange coarse bricks
    coarse += r.brick[i] >= leaves;
    orange += warm;
    EXPECT_EQ(warm, r.brick[i] >= leaves) << "pixel " << i;
    if (warm != (r.brick[i] >= leaves)) break;
  }
  EXPECT_GT(coarse, 0u);
  EXPECT_EQ(orange, coarse);
}

TEST(RenderLod, CliRefusesWhatCannotBeDone) {
  const std::string colonnade = BL_SOURCE_DIR "/scenes/colonnade.json";
  expectUsageError("render " + colonnade + " --lod maybe --out /tmp/bl_lod_x.png",
                   "--lod must be on or off");
  expectUsageError(
      "render " + colonnade + " --lod on --trace rayquery --out /tmp/bl_lod_x.png",
      "--lod on needs --trace compute");
  expectUsageError("render " BL_SOURCE_DIR "/tests/no_such.brk --lod on --out /tmp/bl_lod_x.png",
                   "--lod on needs a SCENE.json");
}
