// test_scenes.cpp — hand-made scenes like the bundled ones, every shape and operation, 8- and
// 16-bit, culled and --no-cull: the GPU atlas must equal the CPU reference's byte for byte.
#include "conformance.h"
#include "core/scene.h"

namespace bl::conformance {
namespace {

Scene sphereScene() {
  Scene s;
  s.voxelSize = 0.05;
  s.edits.push_back(makeEdit(Shape::Sphere, {1, 0, 0, 0}, {0, 0, 0}));
  return s;
}

// A rounded box with a smooth sphere carved out and a torus intersected: the three ops.
Scene carvedScene() {
  Scene s;
  s.voxelSize = 0.04;
  s.edits.push_back(makeEdit(Shape::Box, {0.8, 0.5, 0.6, 0.1}, {0, 0, 0}));
  s.edits.push_back(makeEdit(Shape::Sphere, {0.5, 0, 0, 0}, {0.5, 0.4, 0.2}, Op::Subtract, 0.1));
  s.edits.push_back(makeEdit(Shape::Torus, {0.7, 0.45, 0, 0}, {0, 0, 0}, Op::Intersect, 0.05, 1.0,
                             quatFromEulerDegrees(20, 0, 10)));
  s.edits.push_back(makeEdit(Shape::Capsule, {0.4, 0.15, 0, 0}, {-0.6, 0.5, 0}, Op::Union, 0.15));
  return s;
}

// Every shape, smooth-unioned in a chain, rotated and scaled.
Scene allShapesScene() {
  Scene s;
  s.voxelSize = 0.05;
  const Shape shapes[] = {Shape::Sphere,   Shape::Box,  Shape::Torus,      Shape::Capsule,
                          Shape::Cylinder, Shape::Cone, Shape::Octahedron, Shape::BoxFrame};
  const std::array<double, 4> params[] = {
      {0.4, 0, 0, 0},    {0.35, 0.3, 0.25, 0.05}, {0.35, 0.12, 0, 0}, {0.3, 0.15, 0, 0},
      {0.3, 0.25, 0, 0}, {0.35, 0.3, 0.1, 0},     {0.45, 0, 0, 0},    {0.35, 0.3, 0.3, 0.05}};
  for (int i = 0; i < 8; ++i) {
    double x = -1.4 + 0.4 * i;
    s.edits.push_back(makeEdit(shapes[i], params[i], {x, 0.1 * (i % 3), -0.1 * (i % 2)}, Op::Union,
                               i % 2 ? 0.12 : 0.0, 0.8 + 0.1 * (i % 4),
                               quatFromEulerDegrees(15.0 * i, 30.0 - 7.0 * i, 5.0 * i)));
  }
  s.edits.push_back(makeEdit(Shape::Cylinder, {1.0, 0.15, 0, 0}, {0, 0, 0}, Op::Subtract, 0.05, 1.0,
                             quatFromEulerDegrees(0, 0, 90)));
  return s;
}

BuildOptions options(bool cull, uint32_t bits = 8) {
  BuildOptions o;
  o.cull = cull;
  o.quantBits = bits;
  return o;
}

// Every evaluate_bricks kernel (thread mapping, shared-memory staging) stores the same bytes,
// 8- and 16-bit; the 80-edit chain built --no-cull has lists longer than one shared-memory
// chunk (64 edits).
TEST(Scenes, EveryEvalKernel) {
  ValidationScope v;
  Scene chain;
  chain.voxelSize = 0.04;
  for (int i = 0; i < 80; ++i)
    chain.edits.push_back(makeEdit(i % 2 ? Shape::Sphere : Shape::Box, {0.2, 0.15, 0.12, 0.02},
                                   {-0.8 + 0.02 * i, 0.05 * (i % 3), -0.04 * (i % 5)}, Op::Union,
                                   0.1));
  for (EvalKernel kernel : {EvalKernel::Column, EvalKernel::ColumnShared, EvalKernel::HalfShared,
                            EvalKernel::SampleShared})
    for (uint32_t bits : {8u, 16u}) {
      BuildOptions o = options(true, bits);
      o.evalKernel = kernel;
      std::string what = std::string(evalKernelName(kernel)) + " " + std::to_string(bits);
      EXPECT_GT(expectSameBuild(carvedScene(), o, "carved " + what), 100u);
      BuildOptions full = options(false, bits);
      full.evalKernel = kernel;
      EXPECT_GT(expectSameBuild(chain, full, "chain no-cull " + what), 50u);
    }
}

// Four levels: level 1 and 2 cull with a workgroup per brick, level 3 with a thread per brick,
// the leaves by octants — every cull_edits variant runs.
TEST(Scenes, FourLevels) {
  ValidationScope v;
  Scene s;
  s.voxelSize = 0.0004;
  s.edits.push_back(makeEdit(Shape::Sphere, {0.08, 0, 0, 0}, {0, 0, 0}));
  s.edits.push_back(makeEdit(Shape::Sphere, {0.05, 0, 0, 0}, {0.07, 0.03, 0}, Op::Union, 0.02));
  s.edits.push_back(
      makeEdit(Shape::Box, {0.04, 0.04, 0.04, 0.01}, {-0.06, 0, 0.02}, Op::Subtract, 0.01));
  BuildOutput probe = *reference::construct(s, options(true));
  ASSERT_EQ(probe.grid.leafLevel, 4u);
  EXPECT_GT(expectSameBuild(s, options(true), "four levels"), 1000u);
}

TEST(Scenes, Sphere) {
  ValidationScope v;
  EXPECT_GT(expectSameBuild(sphereScene(), options(true), "sphere culled"), 100u);
  expectSameBuild(sphereScene(), options(false), "sphere no-cull");
}

TEST(Scenes, CarvedAllOps) {
  ValidationScope v;
  EXPECT_GT(expectSameBuild(carvedScene(), options(true), "carved culled"), 100u);
  expectSameBuild(carvedScene(), options(false), "carved no-cull");
}

TEST(Scenes, AllShapes) {
  ValidationScope v;
  EXPECT_GT(expectSameBuild(allShapesScene(), options(true), "all shapes culled"), 100u);
  expectSameBuild(allShapesScene(), options(false), "all shapes no-cull");
}

TEST(Scenes, SixteenBit) {
  ValidationScope v;
  expectSameBuild(carvedScene(), options(true, 16), "carved 16-bit culled");
  expectSameBuild(allShapesScene(), options(false, 16), "all shapes 16-bit no-cull");
}

TEST(Scenes, WideBand) {
  ValidationScope v;
  BuildOptions o = options(true);
  o.bandVoxels = 9;
  o.voxelSize = 0.03;
  expectSameBuild(carvedScene(), o, "carved, band 9 voxels, voxel 0.03");
}

TEST(Scenes, EmptyAndCarvedAway) {
  ValidationScope v;
  Scene empty;
  empty.voxelSize = 0.05;
  expectSameBuild(empty, options(true), "no edits");
  Scene gone = sphereScene();
  gone.edits.push_back(makeEdit(Shape::Box, {2, 2, 2, 0}, {0, 0, 0}, Op::Subtract));
  EXPECT_EQ(expectSameBuild(gone, options(true), "everything subtracted"), 0u);
  expectSameBuild(gone, options(false), "everything subtracted, no-cull");
}

// Far from the world origin: the grid origin is subtracted in double on the CPU.
TEST(Scenes, FarFromOrigin) {
  ValidationScope v;
  Scene s = carvedScene();
  for (Edit& e : s.edits) e.position[0] += 10000.0;
  expectSameBuild(s, options(true), "carved at x = 10000");
}

}  // namespace
}  // namespace bl::conformance
