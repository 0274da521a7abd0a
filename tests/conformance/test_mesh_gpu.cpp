// The mesh export on the GPU (mesh_count, scans, mesh_emit) against its CPU reference
// (core/mesh/extract_mesh.cpp): the same vertices bit for bit, the same triangles, the same
// per-brick offsets, and so the same welded mesh; on the bundled scenes, with and without
// colour, 8 and 16 bits, and when the first guess of the mesh pools is too small.
#include <cstring>
#include <filesystem>

#include "conformance.h"
#include "core/mesh/mesh.h"
#include "core/passes/capacity.h"
#include "core/scene_json.h"

namespace bl::conformance {
namespace {

// Builds `scene` with the mesh passes on both backends and expects identical soups. Returns
// the vertex count.
size_t expectSameMesh(const Scene& scene, BuildOptions o, const std::string& what) {
  o.mesh = true;
  auto cpu = reference::construct(scene, o);
  EXPECT_TRUE(cpu.ok()) << what << ": " << cpu.error();
  auto gpu = backend()->buildWithReadback(scene, o, {}, AtlasReadback::Bricks);
  EXPECT_TRUE(gpu.ok()) << what << ": " << gpu.error();
  if (!cpu.ok() || !gpu.ok()) return 0;
  const mesh::MeshSoup &c = cpu->mesh, &g = gpu->mesh;
  EXPECT_EQ(g.colors, c.colors) << what;
  EXPECT_EQ(g.brickVertexOffsets, c.brickVertexOffsets) << what;
  EXPECT_EQ(g.triangles, c.triangles) << what;
  EXPECT_EQ(g.vertices.size(), c.vertices.size()) << what;
  size_t differing = 0, first = SIZE_MAX;
  for (size_t i = 0; i < std::min(g.vertices.size(), c.vertices.size()); ++i)
    if (std::memcmp(&g.vertices[i], &c.vertices[i], sizeof(glsl::MeshVertex)) != 0) {
      if (first == SIZE_MAX) first = i;
      ++differing;
    }
  EXPECT_EQ(differing, 0u) << what << ": first differing vertex " << first;
  // And the welded meshes: the weld sees only the soup and the leaf coordinates.
  auto mc = mesh::weldMesh(c, cpu->atlas);
  auto mg = mesh::weldMesh(g, gpu->atlas);
  EXPECT_TRUE(mc.ok() && mg.ok()) << what;
  if (mc.ok() && mg.ok()) {
    EXPECT_EQ(mg->triangles, mc->triangles) << what;
    EXPECT_EQ(mg->positions, mc->positions) << what;
    EXPECT_EQ(mg->normals, mc->normals) << what;
    EXPECT_EQ(mg->colors, mc->colors) << what;
    EXPECT_EQ(mesh::countEdges(*mg).boundary, 0u) << what << ": the bundled scenes are closed";
  }
  return c.vertices.size();
}

TEST(MeshGpu, BundledScenesGiveTheCpuVerticesBitForBit) {
  ValidationScope scope;
  ASSERT_TRUE(backend());
  for (const auto& [name, scene] : bundledSceneFiles())
    EXPECT_GT(expectSameMesh(scene, BuildOptions{}, name), 1000u);
}

Scene defaultScene() {
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  EXPECT_TRUE(scene.ok()) << scene.error();
  return scene.ok() ? *scene : Scene{};
}

TEST(MeshGpu, WithoutColourAndAtSixteenBits) {
  ValidationScope scope;
  ASSERT_TRUE(backend());
  const Scene scene = defaultScene();
  BuildOptions o;
  o.color = false;
  EXPECT_GT(expectSameMesh(scene, o, "default --no-color"), 1000u);
  o.color = true;
  o.quantBits = 16;
  EXPECT_GT(expectSameMesh(scene, o, "default, 16 bits"), 1000u);
}

// A first guess of one vertex per brick overflows the mesh pools: the GPU records the exact
// totals, the pools grow to them and the build runs again, with the same result.
TEST(MeshGpu, PoolsGrowWhenTheFirstGuessIsTooSmall) {
  ValidationScope scope;
  ASSERT_TRUE(backend());
  const Scene scene = defaultScene();
  BuildOptions o;
  o.meshVerticesPerBrick = 1;
  o.voxelSize = 0.04;
  o.mesh = true;
  auto grid = makeGrid(scene, o);
  ASSERT_TRUE(grid.ok()) << grid.error();
  const uint32_t firstGuess = passes::initialCapacities(*grid, o).meshVertices;
  EXPECT_GT(expectSameMesh(scene, o, "default, mesh pools of 1 vertex a brick"), firstGuess);
}

}  // namespace
}  // namespace bl::conformance
