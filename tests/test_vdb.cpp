// OpenVDB export (core/vdb/): the written level set holds every sample of the atlas at its
// index, the grid is a level set with the atlas's voxel size, origin and band, the inside is
// negative beyond the narrow band, vdb_print lists the grid; without OpenVDB, one-line refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "core/atlas_file.h"
#include "core/reference/reference.h"
#include "core/scene_json.h"
#include "core/vdb/vdb_export.h"
#include "temp_path.h"

using bl::testing_files::tempPath;

using namespace bl;
using bl::testing_cli::runCli;

namespace {
BrickAtlas defaultAtlas() {
  auto s = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  EXPECT_TRUE(s.ok()) << s.error();
  auto out = reference::construct(*s, BuildOptions{});
  EXPECT_TRUE(out.ok()) << out.error();
  return std::move(out->atlas);
}
}  // namespace

#if BL_TEST_OPENVDB

TEST(Vdb, EverySampleReadsBackAtItsIndex) {
  BrickAtlas a = defaultAtlas();
  std::string path = tempPath("default.vdb");
  ASSERT_TRUE(vdb::writeLevelSet(path, a).ok());
  Status same = vdb::compareLevelSet(path, a);
  EXPECT_TRUE(same.ok()) << same.error();
  auto p = vdb::probeLevelSet(path);
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p->gridClass, "level set");
  EXPECT_DOUBLE_EQ(p->voxelSize, a.voxelSize);
  EXPECT_FLOAT_EQ(float(p->background), a.band);
  // Active: the samples strictly inside the band (the clamped ones are the background).
  EXPECT_GT(p->activeVoxels, a.brickCount() * 50);
  EXPECT_LT(p->activeVoxels, a.brickCount() * 512);
  std::remove(path.c_str());
}

TEST(Vdb, ComparisonCatchesAChangedSample) {
  BrickAtlas a = defaultAtlas();
  std::string path = tempPath("changed.vdb");
  ASSERT_TRUE(vdb::writeLevelSet(path, a).ok());
  // Change one in-band sample of the atlas: the file no longer matches it.
  for (uint32_t i = 0; i < 512; ++i) {
    int32_t q = a.sample(0, i % 8, i / 8 % 8, i / 64);
    if (q > -100 && q < 100) {
      a.setSample(0, i % 8, i / 8 % 8, i / 64, q + 1);
      break;
    }
  }
  Status same = vdb::compareLevelSet(path, a);
  ASSERT_FALSE(same.ok());
  EXPECT_NE(same.error().find("brick 0 sample"), std::string::npos) << same.error();
  std::remove(path.c_str());
}

TEST(CliVdb, WritesALevelSetThatVdbPrintLists) {
  std::string brk = tempPath("in.brk"), out = tempPath("cli.vdb");
  ASSERT_EQ(
      runCli("build " BL_SOURCE_DIR "/scenes/shapes.json --backend cpu --quiet --out " + brk).code,
      0);
  auto r = runCli("vdb " + brk + " --json --out " + out, true);
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["grid_class"], "level set");
  EXPECT_EQ(j["color_grid"], true) << "the .brk stores colours";
  EXPECT_EQ(j["backend"], "file");
  auto atlas = readAtlas(brk);
  ASSERT_TRUE(atlas.ok());
  Status same = vdb::compareLevelSet(out, *atlas);
  EXPECT_TRUE(same.ok()) << same.error();
#ifdef BL_VDB_PRINT
  std::FILE* p = popen((std::string(BL_VDB_PRINT) + " -l " + out + " 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string listing;
  char buf[512];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) listing.append(buf, n);
  EXPECT_EQ(pclose(p), 0) << listing;
  EXPECT_NE(listing.find("surface"), std::string::npos) << listing;
  EXPECT_NE(listing.find("level set"), std::string::npos) << listing;
  EXPECT_NE(listing.find("color"), std::string::npos) << listing;
#endif
  std::remove(brk.c_str());
  std::remove(out.c_str());
}

#else

TEST(Vdb, WithoutOpenVdbEveryCallSaysSo) {
  EXPECT_FALSE(vdb::available());
  Status w = vdb::writeLevelSet("x.vdb", BrickAtlas{});
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().find("libopenvdb-dev"), std::string::npos) << w.error();
}

#endif

TEST(CliVdb, BadArgumentsAreOneLineExitTwo) {
  const std::string scene = BL_SOURCE_DIR "/scenes/default.json";
  struct Case {
    std::string args, says;
  } cases[] = {
      {"vdb " + scene + " --out x.ply", "extension must be .vdb"},
      {"vdb " + scene, "--out F.vdb is required"},
      {"vdb /nonexistent.brk --out x.vdb", BL_TEST_OPENVDB ? "/nonexistent.brk" : "libopenvdb"},
      {"vdb " + scene + " --frobnicate --out x.vdb", "--frobnicate"},
  };
  for (const auto& c : cases) {
    auto r = runCli(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.args << "\n" << r.output;
  }
}
