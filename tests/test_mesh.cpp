// Mesh export (core/mesh/): the marching-tetrahedra mesh of every closed test scene is
// watertight and 2-manifold with no degenerate triangle, a sphere's area and volume match the
// analytic values, the result does not depend on the thread count, PLY and OBJ read back to the
// same mesh, and the `mesh` command's errors are one line with exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_run.h"
#include "core/generate.h"
#include "core/mesh/mesh_file.h"
#include "core/reference/reference.h"
#include "core/scene_json.h"

using namespace bl;
using bl::testing_cli::runCli;

namespace {

BrickAtlas build(const Scene& s, double voxel = 0) {
  BuildOptions o;
  if (voxel > 0) o.voxelSize = voxel;
  auto out = reference::construct(s, o);
  EXPECT_TRUE(out.ok()) << out.error();
  return out.ok() ? std::move(out->atlas) : BrickAtlas{};
}

Scene sphere(double radius) {
  Scene s;
  Edit e;
  e.params = {radius, 0, 0, 0};
  e.position = {0.013, -0.021, 0.007};  // off the lattice's symmetry
  s.edits.push_back(e);
  return s;
}

// Closed surface: every edge in exactly two triangles, and the checks that come with it.
void expectClosed(const mesh::Mesh& m, const std::string& what, bool checkArea = true) {
  ASSERT_GT(m.triangles.size(), 0u) << what;
  mesh::EdgeCounts e = mesh::countEdges(m);
  EXPECT_EQ(e.boundary, 0u) << what << ": edges used by one triangle";
  EXPECT_EQ(e.nonManifold, 0u) << what << ": edges used by three or more triangles";
  EXPECT_EQ(e.edges * 2, m.triangles.size() * 3) << what;
  if (checkArea) {
    EXPECT_EQ(mesh::degenerateTriangles(m), 0u) << what;
  }
  EXPECT_GT(mesh::enclosedVolume(m), 0) << what << ": outward winding encloses positive volume";
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const auto& n : m.normals)
    ASSERT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-5) << what;
}

bool sameMesh(const mesh::Mesh& a, const mesh::Mesh& b) {
  return a.positions == b.positions && a.normals == b.normals && a.triangles == b.triangles &&
         a.colors == b.colors;
}

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "bl_mesh_" + name;
}

}  // namespace

TEST(Mesh, SphereAreaAndVolumeWithinOnePercent) {
  const double r = 0.8;
  mesh::Mesh m = mesh::extractMesh(build(sphere(r), 0.01));
  expectClosed(m, "sphere");
  const double area = 4 * std::numbers::pi * r * r,
               volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(mesh::surfaceArea(m) / area, 1.0, 0.01);
  EXPECT_NEAR(mesh::enclosedVolume(m) / volume, 1.0, 0.01);
  // Every vertex lies on the sphere within the quantization and interpolation error.
  for (const auto& p : m.positions) {
    double d = std::sqrt((p[0] - 0.013) * (p[0] - 0.013) + (p[1] + 0.021) * (p[1] + 0.021) +
                         (p[2] - 0.007) * (p[2] - 0.007));
    ASSERT_NEAR(d, r, 0.01) << "a vertex a voxel off the surface";
  }
}

TEST(Mesh, BundledScenesAreWatertightAndManifold) {
  for (const char* name : {"default", "shapes", "far_away"}) {
    auto s = loadScene(std::string(BL_SOURCE_DIR) + "/scenes/" + name + ".json");
    ASSERT_TRUE(s.ok()) << s.error();
    // far_away sits 10,000 units out, where float positions are 1/12 voxel apart: vertices a
    // fraction of a voxel apart may round to one point, so only its topology is checked.
    expectClosed(mesh::extractMesh(build(*s)), name, std::string(name) != "far_away");
  }
}

TEST(Mesh, RandomScenesAreWatertightAndManifold) {
  int meshed = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    Scene s = randomScene(seed, RandomSceneOptions{});
    BrickAtlas a = build(s);
    mesh::Mesh m = mesh::extractMesh(a);
    bool negative = false;  // a brick may hold surface yet no sample is inside (a thin sliver)
    for (size_t b = 0; b < a.brickCount() && !negative; ++b)
      for (uint32_t i = 0; i < 512 && !negative; ++i)
        negative = a.sample(b, i % 8, i / 8 % 8, i / 64) < 0;
    if (!negative) {
      EXPECT_EQ(m.triangles.size(), 0u) << "random scene " << seed;
      continue;
    }
    expectClosed(m, "random scene " + std::to_string(seed));
    ++meshed;
  }
  EXPECT_GE(meshed, 30) << "most random scenes have an inside";
}

TEST(Mesh, VerticesCarryTheStoredColours) {
  auto s = parseScene(R"({"bricklayer": 1, "voxel_size": 0.04, "edits": [
      {"shape": "sphere", "radius": 0.5, "color": [1, 0, 0]},
      {"shape": "box", "half_extents": [0.3, 0.3, 0.3], "position": [0.9, 0, 0], "color": [0, 0, 1]}]})",
                      "two.json");
  ASSERT_TRUE(s.ok()) << s.error();
  mesh::Mesh m = mesh::extractMesh(build(*s));
  ASSERT_EQ(m.colors.size(), m.positions.size());
  size_t red = 0, blue = 0;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    red += m.colors[i] == std::array<uint8_t, 3>{255, 0, 0};
    blue += m.colors[i] == std::array<uint8_t, 3>{0, 0, 255};
    if (m.positions[i][0] < 0.2f) {
      ASSERT_EQ(m.colors[i][0], 255) << "the sphere's side is red";
    }
  }
  EXPECT_GT(red, 100u);
  EXPECT_GT(blue, 100u);
  BuildOptions o;
  o.color = false;
  auto plain = reference::construct(*s, o);
  ASSERT_TRUE(plain.ok());
  EXPECT_TRUE(mesh::extractMesh(plain->atlas).colors.empty());
}

TEST(Mesh, SameMeshOnAnyThreadCount) {
  BrickAtlas a = build(dropsScene({.edits = 60, .seed = 4, .voxelSize = 0.03}));
  mesh::Mesh one = mesh::extractMesh(a, 1);
  EXPECT_TRUE(sameMesh(one, mesh::extractMesh(a, 2)));
  EXPECT_TRUE(sameMesh(one, mesh::extractMesh(a, 5)));
}

TEST(Mesh, SixteenBitAtlasMeshesToo) {
  Scene s = sphere(0.5);
  BuildOptions o;
  o.voxelSize = 0.02;
  o.quantBits = 16;
  auto out = reference::construct(s, o);
  ASSERT_TRUE(out.ok()) << out.error();
  mesh::Mesh m = mesh::extractMesh(out->atlas);
  expectClosed(m, "16-bit sphere");
  EXPECT_NEAR(mesh::enclosedVolume(m) / (4.0 / 3.0 * std::numbers::pi * 0.125), 1.0, 0.01);
}

TEST(MeshFile, PlyAndObjReadBackToTheSameMesh) {
  mesh::Mesh coloured = mesh::extractMesh(build(sphere(0.4), 0.03));
  ASSERT_EQ(coloured.colors.size(), coloured.positions.size());
  mesh::Mesh plain = coloured;
  plain.colors.clear();
  for (const mesh::Mesh& m : {coloured, plain})
    for (const char* ext : {".ply", ".obj"}) {
      std::string path = tempPath(std::string("roundtrip") + ext);
      ASSERT_TRUE(mesh::writeMesh(path, m).ok());
      auto back = mesh::readMesh(path);
      ASSERT_TRUE(back.ok()) << back.error();
      // %.9g prints a float exactly, so OBJ round trips bit for bit as PLY does.
      EXPECT_TRUE(sameMesh(m, *back)) << ext;
      std::remove(path.c_str());
    }
}

TEST(MeshFile, CorruptFilesAreOneLineErrors) {
  std::string ply = tempPath("bad.ply"), obj = tempPath("bad.obj");
  mesh::Mesh m = mesh::extractMesh(build(sphere(0.4), 0.05));
  ASSERT_TRUE(mesh::writeMesh(ply, m).ok());
  std::FILE* f = std::fopen(ply.c_str(), "r+b");
  ASSERT_NE(f, nullptr);
  std::fseek(f, -5, SEEK_END);
  std::fputc(0x7f, f);  // the last face's last index now names a vertex far past the end
  std::fclose(f);
  auto r = mesh::readMesh(ply);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("missing vertex"), std::string::npos) << r.error();
  f = std::fopen(obj.c_str(), "w");
  std::fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n", f);
  std::fclose(f);
  r = mesh::readMesh(obj);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("line 4"), std::string::npos) << r.error();
  EXPECT_FALSE(mesh::readMesh(tempPath("bad.stl")).ok());
  std::remove(ply.c_str());
  std::remove(obj.c_str());
}

TEST(CliMesh, WritesAWatertightMeshAndReportsIt) {
  std::string out = tempPath("cli.ply");
  auto r =
      runCli("mesh " BL_SOURCE_DIR "/scenes/default.json --backend cpu --json --out " + out, true);
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["boundary_edges"], 0);
  EXPECT_EQ(j["non_manifold_edges"], 0);
  auto back = mesh::readMesh(out);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(j["triangles"], back->triangles.size());
  EXPECT_EQ(j["vertices"], back->positions.size());
  std::remove(out.c_str());
}

TEST(CliMesh, FromABrkFileEqualsFromTheScene) {
  std::string brk = tempPath("in.brk"), a = tempPath("a.ply"), b = tempPath("b.ply");
  std::string scene = BL_SOURCE_DIR "/scenes/shapes.json";
  ASSERT_EQ(runCli("build " + scene + " --backend cpu --quiet --out " + brk).code, 0);
  ASSERT_EQ(runCli("mesh " + brk + " --quiet --out " + a).code, 0);
  ASSERT_EQ(runCli("mesh " + scene + " --backend cpu --quiet --out " + b).code, 0);
  auto ma = mesh::readMesh(a), mb = mesh::readMesh(b);
  ASSERT_TRUE(ma.ok() && mb.ok());
  EXPECT_TRUE(sameMesh(*ma, *mb));
  for (const auto& p : {brk, a, b}) std::remove(p.c_str());
}

TEST(CliMesh, BadArgumentsAreOneLineExitTwo) {
  const std::string scene = BL_SOURCE_DIR "/scenes/default.json";
  struct Case {
    std::string args, says;
  } cases[] = {
      {"mesh " + scene + " --out x.stl", "extension must be .ply or .obj"},
      {"mesh " + scene, "--out F.ply or F.obj is required"},
      {"mesh /nonexistent.brk --out x.ply", "/nonexistent.brk"},
      {"mesh " + scene + " --out /nonexistent/dir/x.ply --backend cpu", "cannot write"},
      {"mesh a.brk --voxel-size 0.1 --out x.ply", "scene files only"},
      {"mesh " + scene + " --out x.ply --frobnicate", "--frobnicate"},
  };
  for (const auto& c : cases) {
    auto r = runCli(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.args << "\n" << r.output;
  }
}
