// `render F.brk` on the Vulkan device (lavapipe in CI, validation layer on) and `render
// --legend`, through the real binary: a saved atlas is uploaded and traced on the GPU
// (GpuBackend::load; its exactness is tests/conformance/test_atlas_load.cpp), its image has the
// CPU render's hits, and the heatmap key is drawn only where asked and only for heatmaps.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.h"
#include "core/render/legend.h"
#include <stb/stb_image.h>  // declarations only; test_render_cpu.cpp compiles stb_image
#include "temp_path.h"

using bl::testing_files::tempPath;


using bl::testing_cli::expectUsageError;
using bl::testing_cli::runCli;

namespace {
const std::string kScene = BL_SOURCE_DIR "/scenes/default.json";

std::vector<uint8_t> readRgba(const std::string& png, int& w, int& h) {
  int n = 0;
  unsigned char* p = stbi_load(png.c_str(), &w, &h, &n, 4);
  if (!p) return {};
  std::vector<uint8_t> out(p, p + size_t(w) * h * 4);
  stbi_image_free(p);
  return out;
}

TEST(CliRenderAtlas, ABrkRendersOnTheGpuWithTheCpuHits) {
  const std::string brk = tempPath("default.brk");
  auto built = runCli("build " + kScene + " --backend cpu --out " + brk);
  ASSERT_EQ(built.code, 0) << built.output;
  const std::string size = " --width 240 --height 160";
  auto gpu = runCli("render " + brk + " --backend vulkan --validation --out " +
                        tempPath("gpu.png") + size + " --json",
                    true);
  ASSERT_EQ(gpu.code, 0) << gpu.output;
  auto cpu = runCli("render " + brk + " --backend cpu --out " + tempPath("cpu.png") + size +
                        " --json",
                    true);
  ASSERT_EQ(cpu.code, 0) << cpu.output;
  const auto g = nlohmann::json::parse(gpu.output), c = nlohmann::json::parse(cpu.output);
  EXPECT_EQ(g["backend"], "vulkan");
  EXPECT_EQ(g["bricks"], 4505);
  EXPECT_TRUE(g["build_ms"].is_null()) << "nothing was built";
  EXPECT_TRUE(g["read_ms"].is_number()) << "the atlas was read (and uploaded)";
  const double gh = g["hit_pixels"], ch = c["hit_pixels"];
  EXPECT_GT(ch, 240 * 160 / 10);
  EXPECT_NEAR(gh, ch, ch * 0.002) << "the same surface";

  // The text summary says what happened before the trace.
  auto text = runCli("render " + brk + " --backend vulkan --out " + tempPath("gpu2.png") + size);
  ASSERT_EQ(text.code, 0) << text.output;
  EXPECT_NE(text.output.find("read + upload"), std::string::npos) << text.output;
}

TEST(CliRenderAtlas, LegendOnlyOnHeatmaps) {
  expectUsageError("render " + kScene + " --backend cpu --legend --out " + tempPath("shaded.png"),
                   "--legend draws the key of a heatmap: use it with --view steps or edits");

  for (const char* backend : {"cpu", "vulkan"}) {
    SCOPED_TRACE(backend);
    const std::string plain = tempPath(std::string("steps_") + backend + ".png");
    const std::string keyed = tempPath(std::string("steps_key_") + backend + ".png");
    const std::string common =
        "render " + kScene + " --backend " + backend + " --view steps --width 320 --height 200";
    ASSERT_EQ(runCli(common + " --out " + plain).code, 0);
    ASSERT_EQ(runCli(common + " --legend --out " + keyed).code, 0);
    int w = 0, h = 0, w2 = 0, h2 = 0;
    const auto a = readRgba(plain, w, h), b = readRgba(keyed, w2, h2);
    ASSERT_EQ(w, 320);
    ASSERT_EQ(h, 200);
    ASSERT_EQ(a.size(), b.size());
    // The key's box is where heatmapLegendLayout puts it, and only there did anything change.
    const auto legend = bl::render::heatmapLegend(bl::render::View::Steps);
    ASSERT_TRUE(legend.has_value());
    const auto layout = bl::render::heatmapLegendLayout(w, h, *legend);
    ASSERT_TRUE(layout.has_value());
    std::vector<uint8_t> expect = a;
    bl::render::drawHeatmapLegend({w, h, expect.data()}, *legend);
    EXPECT_TRUE(expect == b) << "the PNG is the render with the key drawn in";
    EXPECT_FALSE(a == b) << "the key is visible";
  }
}

}  // namespace
