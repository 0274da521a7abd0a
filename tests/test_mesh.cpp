// Mesh export (core/mesh/): the marching-tetrahedra mesh of every closed test scene is
// watertight and 2-manifold with no degenerate triangle, a sphere's area and volume match the
// analytic values, the result does not depend on the thread count, PLY and OBJ read back to the
// same mesh, and the `mesh` command's errors are one line with exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_run.h"
#include "core/generate.h"
#include "core/mesh/mesh_file.h"
#include "core/reference/reference.h"
#include "core/scene_json.h"
#include "shaders/lib/mesh.h"
#include "temp_path.h"

using bl::testing_files::tempPath;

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

// ---- The shared formulas (shaders/lib/mesh.h) ----

// The winding decided from the tetrahedron's corners faces outward for any placement of the
// vertices on their edges: checked in double precision with random fractions, for every inside
// mask of a cell, every tetrahedron and every triangle.
TEST(MeshFormulas, WindingFromTheCornersFacesOutwardForAnyPlacement) {
  uint64_t rng = 0x9E3779B97F4A7C15ull;
  auto fraction = [&] {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return 0.001 + 0.998 * double(rng >> 11) / double(1ull << 53);
  };
  uint64_t checked = 0;
  for (uint32_t mask = 1; mask < 255; ++mask)
    for (uint32_t tet = 0; tet < 6; ++tet)
      for (int trial = 0; trial < 20; ++trial) {
        const uint32_t n = glsl::meshTetTriangleCount(mask, tet);
        for (uint32_t k = 0; k < n; ++k) {
          const glsl::uvec3 e = glsl::meshTetTriangle(mask, tet, k);
          std::array<std::array<double, 3>, 3> v;
          const uint32_t edges[3] = {e.x, e.y, e.z};
          for (int i = 0; i < 3; ++i) {
            const uint32_t a = edges[i] & 7, b = edges[i] >> 3;
            ASSERT_NE(mask >> a & 1, mask >> b & 1) << "a vertex on an edge without a sign change";
            const uint32_t in = (mask >> a & 1) ? a : b, out = in == a ? b : a;
            const double t = fraction();
            for (uint32_t axis = 0; axis < 3; ++axis)
              v[i][axis] = double(in >> axis & 1) + t * (double(out >> axis & 1) - double(in >> axis & 1));
          }
          double e1[3], e2[3];
          for (int i = 0; i < 3; ++i) e1[i] = v[1][i] - v[0][i], e2[i] = v[2][i] - v[0][i];
          const double nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                 e1[0] * e2[1] - e1[1] * e2[0]};
          // Outward = towards the outside corners: every outside corner of the tetrahedron
          // lies on the normal's side of the triangle's plane, every inside one behind it.
          const glsl::uvec4 c = glsl::meshTetCorners(tet);
          for (uint32_t i = 0; i < 4; ++i) {
            const uint32_t corner = c[i];
            double side = 0;
            for (uint32_t axis = 0; axis < 3; ++axis)
              side += nrm[axis] * (double(corner >> axis & 1) - v[0][axis]);
            if (mask >> corner & 1)
              EXPECT_LT(side, 0) << "mask " << mask << " tet " << tet << " triangle " << k;
            else
              EXPECT_GT(side, 0) << "mask " << mask << " tet " << tet << " triangle " << k;
          }
          ++checked;
        }
      }
  EXPECT_GT(checked, 20000u);
}

TEST(MeshFormulas, EdgeFractionIsTheRoundedClampedZeroOfTheInterpolant) {
  for (int qIn = -32768; qIn < 0; qIn += qIn < -200 ? 97 : 1)
    for (int qOut = 0; qOut <= 32767; qOut += qOut > 200 ? 89 : 1) {
      const double exact = double(-qIn) / double(qOut - qIn) * 65536.0;
      const double want = std::clamp(std::floor(exact + 0.5), 64.0, 65536.0 - 64.0);
      ASSERT_EQ(double(glsl::meshEdgeFraction(qIn, qOut)), want) << qIn << " " << qOut;
    }
}

TEST(MeshFormulas, InverseSquareRootWithinTwoUlpsOverItsRange) {
  int worst = 0;
  for (float x = 0x1p-64f; x < 0x1p40f; x *= 1.0001237f) {
    const float want = float(1.0 / std::sqrt(double(x)));
    const int ulps = std::abs(int(std::bit_cast<uint32_t>(glsl::meshInvSqrt(x))) -
                              int(std::bit_cast<uint32_t>(want)));
    worst = std::max(worst, ulps);
  }
  EXPECT_LE(worst, 2);
}

// Every vertex of a soup sits on an edge whose ends differ in sign, has a unit normal (pointing
// from the inside end to the outside end along axis edges), and each brick's vertices come in
// edge-name order.
TEST(MeshFormulas, SoupVerticesAreOrderedUnitAndInsideTheirEdges) {
  const BrickAtlas atlas = build(sphere(0.6), 0.04);
  const mesh::MeshSoup soup = mesh::extractMeshSoup(atlas, 2);
  ASSERT_GT(soup.vertices.size(), 1000u);
  for (size_t b = 0; b < atlas.brickCount(); ++b) {
    const size_t begin = soup.brickVertexOffsets[b];
    const size_t end = b + 1 < atlas.brickCount() ? soup.brickVertexOffsets[b + 1] : soup.vertices.size();
    for (size_t i = begin; i < end; ++i) {
      const glsl::MeshVertex& v = soup.vertices[i];
      if (i > begin) {
        ASSERT_LT(soup.vertices[i - 1].edge, v.edge);
      }
      const double n[3] = {v.position.w, v.normalYZ.x, v.normalYZ.y};
      EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-6);
      const uint32_t p = v.edge >> 3, d = v.edge & 7;
      const uint32_t q = p + glsl::meshPoint(d & 1, d >> 1 & 1, d >> 2 & 1);
      const bool pInside = atlas.sample(b, p % 8, p / 8 % 8, p / 64) < 0;
      ASSERT_NE(pInside, atlas.sample(b, q % 8, q / 8 % 8, q / 64) < 0);
      // Along an axis edge the interpolant is linear, rising from the inside end: the normal
      // has a positive component that way (along a diagonal the trilinear form need not).
      if (std::popcount(d) != 1) continue;
      double along = 0;
      for (uint32_t axis = 0; axis < 3; ++axis) along += n[axis] * double(d >> axis & 1);
      EXPECT_GT(pInside ? along : -along, 0.0);
    }
  }
}
