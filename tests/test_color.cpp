// The colour blend (shaders/lib/color.h) and its storage: the weight is exactly 0 or 1 wherever
// culling drops or restarts an edit, hard ops take the winner's colour, a smooth blend mixes
// halfway where the two terms meet, the rounding of stored colours, colours in .brk files
// (version 2) and in `diff`, and --no-color.
#include <gtest/gtest.h>

#include <cstdio>

#include "cli_run.h"
#include "core/atlas_diff.h"
#include "core/atlas_file.h"
#include "core/reference/reference.h"
#include "core/scene_json.h"
#include "shaders/lib/color.h"
#include "temp_path.h"

using bl::testing_files::tempPath;

using namespace bl;
using namespace bl::glsl;
using bl::testing_cli::runCli;

namespace {
}  // namespace

TEST(Color, WeightIsExactOutsideTheBlend) {
  const float r = 0.1f, inv4r = 1.0f / (4.0f * r);
  // Union: the edit loses by at least r -> 0, wins by at least r -> 1, exactly.
  for (float gap : {0.1f, 0.1000001f, 0.25f, 3.0f}) {
    EXPECT_EQ(editColorWeight(0.0f, gap, BL_OP_UNION, r, inv4r), 0.0f) << gap;
    EXPECT_EQ(editColorWeight(gap, 0.0f, BL_OP_UNION, r, inv4r), 1.0f) << gap;
    // Subtract: the term is -d; it wins where -d > f.
    EXPECT_EQ(editColorWeight(gap, 0.0f, BL_OP_SUBTRACT, r, inv4r), 0.0f) << gap;
    EXPECT_EQ(editColorWeight(0.0f, -gap, BL_OP_SUBTRACT, r, inv4r), 1.0f) << gap;
    // Intersect: max(f, d).
    EXPECT_EQ(editColorWeight(gap, 0.0f, BL_OP_INTERSECT, r, inv4r), 0.0f) << gap;
    EXPECT_EQ(editColorWeight(0.0f, gap, BL_OP_INTERSECT, r, inv4r), 1.0f) << gap;
  }
  // Halfway where the terms meet, and monotone in between.
  EXPECT_NEAR(editColorWeight(0.0f, 0.0f, BL_OP_UNION, r, inv4r), 0.5f, 1e-6f);
  EXPECT_NEAR(editColorWeight(0.05f, 0.0f, BL_OP_UNION, r, inv4r), 0.75f, 1e-6f);
  EXPECT_NEAR(editColorWeight(0.0f, 0.05f, BL_OP_UNION, r, inv4r), 0.25f, 1e-6f);
  // Hard ops: the winner's colour.
  EXPECT_EQ(editColorWeight(0.2f, 0.1f, BL_OP_UNION, 0.0f, 0.0f), 1.0f);
  EXPECT_EQ(editColorWeight(0.1f, 0.2f, BL_OP_UNION, 0.0f, 0.0f), 0.0f);
}

TEST(Color, BlendKeepsOrReplacesEveryBit) {
  // w = 0 keeps the running colour bit for bit, w = 1 gives the edit's colour bit for bit.
  for (float c : {0.0f, 1.0f, 17.3f, 254.99998f, 255.0f})
    for (float e : {0.0f, 128.0f, 255.0f}) {
      EXPECT_EQ(blendChannel(c, e, 0.0f), c);
      EXPECT_EQ(blendChannel(c, e, 1.0f), e);
    }
  EXPECT_EQ(packStoredColor(vec3(0.0f, 127.5f, 255.0f)), 0xff'ff'80'00u);   // 127.5 rounds up
  EXPECT_EQ(packStoredColor(vec3(-3.0f, 300.0f, 12.49f)), 0xff'0c'ff'00u);  // clamped, rounded
}

TEST(Color, HardUnionTakesTheWinnersColour) {
  auto s = parseScene(R"({"bricklayer": 1, "voxel_size": 0.05, "edits": [
      {"shape": "sphere", "radius": 0.5, "color": [1, 0, 0]},
      {"shape": "sphere", "radius": 0.5, "position": [0.6, 0, 0], "color": [0, 0, 1]}]})",
                      "two.json");
  ASSERT_TRUE(s.ok()) << s.error();
  auto out = reference::construct(*s, BuildOptions{});
  ASSERT_TRUE(out.ok()) << out.error();
  const BrickAtlas& a = out->atlas;
  ASSERT_TRUE(a.hasColors());
  // Every sample within the band is red (nearer the first sphere) or blue (the second); far
  // samples (distance beyond the saturation of both) keep the starting white.
  size_t red = 0, blue = 0, inBand = 0;
  for (size_t b = 0; b < a.brickCount(); ++b)
    for (uint32_t i = 0; i < 512; ++i) {
      int32_t q = a.sample(b, i % 8, i / 8 % 8, i / 64);
      if (q <= -127 || q >= 127) continue;
      ++inBand;
      uint32_t c = a.colors[b * 512 + i];
      red += c == 0xff0000ffu;
      blue += c == 0xffff0000u;
    }
  EXPECT_GT(red, 1000u);
  EXPECT_GT(blue, 1000u);
  EXPECT_EQ(red + blue, inBand) << "a hard union stores only the two colours";
}

TEST(Color, NoColorBuildsDistancesOnlyAndVersionOneFiles) {
  auto s = loadScene(BL_SOURCE_DIR "/scenes/shapes.json");
  ASSERT_TRUE(s.ok());
  BuildOptions o;
  auto with = reference::construct(*s, o);
  o.color = false;
  auto without = reference::construct(*s, o);
  ASSERT_TRUE(with.ok() && without.ok());
  EXPECT_TRUE(with->atlas.hasColors());
  EXPECT_TRUE(without->atlas.colors.empty());
  EXPECT_EQ(with->atlas.samples, without->atlas.samples) << "colour never changes a distance";
  EXPECT_EQ(atlasFileVersion(with->atlas), 2u);
  EXPECT_EQ(atlasFileVersion(without->atlas), 1u);
  EXPECT_EQ(atlasFileBytes(with->atlas) - atlasFileBytes(without->atlas),
            with->atlas.brickCount() * 512 * 4);
  // Both read back; the version-1 file has no colours.
  std::string p1 = tempPath("v1.brk"), p2 = tempPath("v2.brk");
  ASSERT_TRUE(writeAtlas(p1, without->atlas).ok());
  ASSERT_TRUE(writeAtlas(p2, with->atlas).ok());
  auto r1 = readAtlas(p1), r2 = readAtlas(p2);
  ASSERT_TRUE(r1.ok() && r2.ok()) << r1.error() << r2.error();
  EXPECT_TRUE(r1->colors.empty());
  EXPECT_EQ(r2->colors, with->atlas.colors);
  EXPECT_EQ(r2->samples, with->atlas.samples);
  // diff: colour in one only is named; a changed colour is counted per channel.
  AtlasDiff d = diffAtlases(*r1, *r2);
  EXPECT_FALSE(d.identical());
  ASSERT_FALSE(d.headerDifferences.empty());
  EXPECT_EQ(d.headerDifferences.back(), "color: none vs stored");
  EXPECT_EQ(d.differingSamples, 0u) << "the distances are still compared";
  BrickAtlas changed = *r2;
  changed.colors[5] ^= 0x00000300u;  // green channel
  d = diffAtlases(*r2, changed);
  EXPECT_EQ(d.differingColors, 1u);
  EXPECT_EQ(d.differingChannel[1], 1u);
  EXPECT_EQ(d.differingChannel[0] + d.differingChannel[2] + d.differingChannel[3], 0u);
  EXPECT_NE(diffToText(d).find("g: 1"), std::string::npos) << diffToText(d);
  std::remove(p1.c_str());
  std::remove(p2.c_str());
}

TEST(Color, CorruptVersionTwoFilesAreRejected) {
  auto s = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  ASSERT_TRUE(s.ok());
  BuildOptions o;
  o.voxelSize = 0.05;
  auto out = reference::construct(*s, o);
  ASSERT_TRUE(out.ok());
  std::string bytes = encodeAtlas(out->atlas);
  auto truncated = decodeAtlas(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size() - 4);
  ASSERT_FALSE(truncated.ok());
  EXPECT_NE(truncated.error().find("truncated"), std::string::npos) << truncated.error();
  // Version 2 without bricks: never written (an empty atlas is version 1), so refused; found by
  // fuzz_atlas_file (its read-write round trip).
  std::string empty = bytes.substr(0, 64) + std::string(8, '\0');
  auto noBricks = decodeAtlas(reinterpret_cast<const uint8_t*>(empty.data()), empty.size());
  ASSERT_FALSE(noBricks.ok());
  EXPECT_NE(noBricks.error().find("version 2 with no bricks"), std::string::npos)
      << noBricks.error();
  bytes[60] = 1;  // channels (header offset 60): 1 in a version-2 file
  auto channels = decodeAtlas(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  ASSERT_FALSE(channels.ok());
  EXPECT_NE(channels.error().find("channel count 1"), std::string::npos) << channels.error();
}

TEST(CliColor, InfoAndRenderSeeTheColours) {
  std::string brk = tempPath("cli.brk"), png = tempPath("albedo.png");
  ASSERT_EQ(
      runCli("build " BL_SOURCE_DIR "/scenes/default.json --backend cpu --quiet --out " + brk).code,
      0);
  auto info = runCli("info " + brk + " --json", true);
  ASSERT_EQ(info.code, 0) << info.output;
  EXPECT_NE(info.output.find("\"channels\":2"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("\"version\":2"), std::string::npos) << info.output;
  auto r = runCli("render " + brk + " --view albedo --width 64 --height 48 --out " + png);
  EXPECT_EQ(r.code, 0) << r.output;
  std::remove(brk.c_str());
  std::remove(png.c_str());
}
