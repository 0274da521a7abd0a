// Scene files: every class of bad input gives one error line with the exact JSON path; good
// input reads with the documented defaults; sceneToJson -> parseScene is exact; rotations follow
// the documented convention.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/generate.h"
#include "core/scene_json.h"
#include "core/shapes.h"

using namespace bl;

namespace {

const char* kName = "t.json";

// A scene whose edits are `edits` (the inside of the array).
std::string sceneWith(const std::string& edits, const std::string& extra = "") {
  return "{ \"bricklayer\": 1, " + extra + "\"edits\": [" + edits + "] }";
}
const std::string kSphere = R"({ "shape": "sphere", "radius": 0.5 })";

// The error must be exactly one line: "t.json: <path>: <reason>" with `reason` inside.
void expectError(const std::string& text, const std::string& path, const std::string& reason) {
  auto r = parseScene(text, kName);
  ASSERT_FALSE(r.ok()) << "accepted: " << text;
  const std::string& e = r.error();
  std::string prefix = std::string(kName) + ": " + path + ": ";
  EXPECT_EQ(e.rfind(prefix, 0), 0u) << "error: " << e << "\nexpected prefix: " << prefix;
  EXPECT_NE(e.find(reason), std::string::npos) << "error: " << e << "\nexpected: " << reason;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "not one line: " << e;
}
void expectEditError(const std::string& edit, const std::string& path, const std::string& reason) {
  expectError(sceneWith(kSphere + ", " + edit), "edits[1]." + path, reason);
}

Scene parseOk(const std::string& text) {
  auto r = parseScene(text, kName);
  EXPECT_TRUE(r.ok()) << r.error() << "\n" << text;
  return r.ok() ? *r : Scene{};
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
bool sameBits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_TRUE(sameBits(a.voxelSize, b.voxelSize));
  ASSERT_EQ(a.camera.has_value(), b.camera.has_value());
  if (a.camera) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(sameBits(a.camera->eye[i], b.camera->eye[i]));
      EXPECT_TRUE(sameBits(a.camera->target[i], b.camera->target[i]));
    }
    EXPECT_TRUE(sameBits(a.camera->fovDegrees, b.camera->fovDegrees));
  }
  ASSERT_EQ(a.edits.size(), b.edits.size());
  for (size_t i = 0; i < a.edits.size(); ++i) {
    const Edit &x = a.edits[i], &y = b.edits[i];
    SCOPED_TRACE("edit " + std::to_string(i));
    EXPECT_EQ(x.shape, y.shape);
    EXPECT_EQ(x.op, y.op);
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(sameBits(x.params[k], y.params[k])) << k;
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(sameBits(x.position[k], y.position[k])) << k;
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(sameBits(x.rotation[k], y.rotation[k])) << k;
    EXPECT_TRUE(sameBits(x.scale, y.scale));
    EXPECT_TRUE(sameBits(x.blend, y.blend));
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(sameBits(x.color[k], y.color[k])) << k;
  }
}

// v rotated by the unit quaternion q (local -> world), v' = q v q*.
dvec3 rotate(const dquat& q, const dvec3& v) {
  // t = 2 (q.xyz x v); v' = v + w t + q.xyz x t
  dvec3 u{q[0], q[1], q[2]};
  auto cross = [](const dvec3& a, const dvec3& b) {
    return dvec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  dvec3 t = cross(u, v);
  for (auto& c : t) c *= 2;
  dvec3 ut = cross(u, t);
  return {v[0] + q[3] * t[0] + ut[0], v[1] + q[3] * t[1] + ut[1], v[2] + q[3] * t[2] + ut[2]};
}

void expectNear3(const dvec3& a, const dvec3& b) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << "component " << i;
}

}  // namespace

// ---- good input ---------------------------------------------------------------------------

TEST(SceneJson, BriefExampleParses) {
  Scene s = parseOk(R"({ "bricklayer": 1,
    "voxel_size": 0.02,
    "camera": { "eye": [3, 2, 4], "target": [0, 0, 0], "fov": 45 },
    "edits": [
      { "shape": "sphere", "radius": 0.5, "position": [0, 0, 0] },
      { "shape": "box", "half_extents": [1, 0.25, 0.25], "rounding": 0.05,
        "position": [0.5, 0, 0], "rotation": [0, 45, 0], "op": "subtract", "blend": 0.1 },
      { "shape": "torus", "major_radius": 0.6, "minor_radius": 0.1, "scale": 1.5,
        "op": "union", "blend": 0.2, "color": [1, 0.5, 0] } ] })");
  ASSERT_EQ(s.edits.size(), 3u);
  EXPECT_EQ(s.voxelSize, 0.02);
  ASSERT_TRUE(s.camera);
  EXPECT_EQ(s.camera->eye, (dvec3{3, 2, 4}));
  const Edit& box = s.edits[1];
  EXPECT_EQ(box.shape, Shape::Box);
  EXPECT_EQ(box.op, Op::Subtract);
  EXPECT_EQ(box.params, (std::array<double, 4>{1, 0.25, 0.25, 0.05}));
  EXPECT_EQ(box.blend, 0.1);
  dquat q = quatFromEulerDegrees(0, 45, 0);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(box.rotation[i], q[i]);
  const Edit& torus = s.edits[2];
  EXPECT_EQ(torus.params[0], 0.6);
  EXPECT_EQ(torus.params[1], 0.1);
  EXPECT_EQ(torus.scale, 1.5);
  EXPECT_EQ(torus.color, (std::array<float, 3>{1, 0.5f, 0}));
}

TEST(SceneJson, Defaults) {
  Scene s = parseOk(sceneWith(kSphere));
  EXPECT_EQ(s.voxelSize, 0.02);
  EXPECT_FALSE(s.camera);
  const Edit& e = s.edits[0];
  EXPECT_EQ(e.op, Op::Union);
  EXPECT_EQ(e.position, (dvec3{0, 0, 0}));
  EXPECT_EQ(e.rotation, (dquat{0, 0, 0, 1}));
  EXPECT_EQ(e.scale, 1.0);
  EXPECT_EQ(e.blend, 0.0);
  EXPECT_EQ(e.color, (std::array<float, 3>{1, 1, 1}));
  Scene c = parseOk(sceneWith(kSphere, R"("camera": { "eye": [1, 2, 3], "target": [0, 0, 0] }, )"));
  ASSERT_TRUE(c.camera);
  EXPECT_EQ(c.camera->fovDegrees, 45.0);
  Scene b = parseOk(sceneWith(R"({ "shape": "box", "half_extents": [1, 2, 3] })"));
  EXPECT_EQ(b.edits[0].params[3], 0.0);  // rounding
  Scene k = parseOk(sceneWith(R"({ "shape": "cone", "half_height": 1, "radius": 0.5 })"));
  EXPECT_EQ(k.edits[0].params[2], 0.0);  // top_radius
}

TEST(SceneJson, EveryShapeMapsToParams) {
  Scene s = parseOk(sceneWith(R"(
    { "shape": "sphere", "radius": 0.5 },
    { "shape": "box", "half_extents": [1, 2, 3], "rounding": 0.5 },
    { "shape": "torus", "major_radius": 0.6, "minor_radius": 0.1 },
    { "shape": "capsule", "half_height": 0.7, "radius": 0.2 },
    { "shape": "cylinder", "half_height": 0.8, "radius": 0.3 },
    { "shape": "cone", "half_height": 0.9, "radius": 0.4, "top_radius": 0.1 },
    { "shape": "octahedron", "radius": 0.6 },
    { "shape": "box_frame", "half_extents": [1, 1.5, 2], "thickness": 0.05 })"));
  using P = std::array<double, 4>;
  EXPECT_EQ(s.edits[0].params, (P{0.5, 0, 0, 0}));
  EXPECT_EQ(s.edits[1].params, (P{1, 2, 3, 0.5}));
  EXPECT_EQ(s.edits[2].params, (P{0.6, 0.1, 0, 0}));
  EXPECT_EQ(s.edits[3].params, (P{0.7, 0.2, 0, 0}));
  EXPECT_EQ(s.edits[4].params, (P{0.8, 0.3, 0, 0}));
  EXPECT_EQ(s.edits[5].params, (P{0.9, 0.4, 0.1, 0}));
  EXPECT_EQ(s.edits[6].params, (P{0.6, 0, 0, 0}));
  EXPECT_EQ(s.edits[7].params, (P{1, 1.5, 2, 0.05}));
  for (uint32_t i = 0; i < kShapeCount; ++i) EXPECT_EQ(s.edits[i].shape, Shape(i));
}

TEST(SceneJson, ZeroAllowedWhereDocumented) {
  parseOk(sceneWith(R"({ "shape": "torus", "major_radius": 0, "minor_radius": 0.1 })"));
  parseOk(sceneWith(R"({ "shape": "capsule", "half_height": 0, "radius": 0.1 })"));
  parseOk(sceneWith(R"({ "shape": "cone", "half_height": 1, "radius": 0, "top_radius": 0.5 })"));
  parseOk(sceneWith(R"({ "shape": "box", "half_extents": [1, 1, 1], "rounding": 0 })"));
  parseOk(sceneWith(R"({ "shape": "box", "half_extents": [1, 0.5, 1], "rounding": 0.5 })"));
  parseOk(sceneWith(R"({ "shape": "box_frame", "half_extents": [1, 0.5, 1], "thickness": 0.5 })"));
  parseOk(sceneWith(R"({ "shape": "sphere", "radius": 1, "blend": 0 })"));
  parseOk(sceneWith(R"({ "shape": "sphere", "radius": 1, "blend": 1e-6, "color": [0, 0, 0] })"));
  parseOk(sceneWith(R"({ "shape": "sphere", "radius": 1e7, "position": [-1e7, 1e7, 0] })"));
  parseOk(sceneWith(kSphere, R"("name": "x", "description": "y", )"));
}

// ---- bad input, one test per class --------------------------------------------------------

TEST(SceneJson, MalformedJsonReportsBytePosition) {
  expectError("{ \"bricklayer\": 1, \"edits\": [1, 2,] }", "edits[2]", "malformed JSON at byte 35");
  expectError("{ \"bricklayer\": 1, \"edits\": [ { \"shape\": \"sphere\", \"radius\": } ] }",
              "edits[0].radius", "malformed JSON at byte");
  expectError("", "(root)", "malformed JSON at byte 1");
  expectError("{} trailing", "(root)", "malformed JSON");
  expectError("{ \"a\": \"x\ny\" }", "a", "malformed JSON");  // raw control character
  expectError("[\"\xff\"]", "[0]", "\\xff");                  // bad UTF-8 is escaped, not echoed
  expectError("{ \"bricklayer\": 1, \"voxel_size\": 1e400 }", "voxel_size", "number overflow");
}

TEST(SceneJson, RootMustBeAnObject) {
  expectError("[]", "(root)", "must be a JSON object (got an array)");
  expectError("3", "(root)", "must be a JSON object (got a number)");
}

TEST(SceneJson, FormatVersion) {
  expectError("{ \"edits\": [] }", "bricklayer", "missing required key");
  expectError("{ \"bricklayer\": 2, \"edits\": [] }", "bricklayer", "unsupported format version 2");
  expectError("{ \"bricklayer\": 1.5, \"edits\": [] }", "bricklayer",
              "unsupported format version 1.5");
  expectError("{ \"bricklayer\": \"1\", \"edits\": [] }", "bricklayer",
              "must be a number (got a string)");
}

TEST(SceneJson, UnknownKeys) {
  expectError(sceneWith(kSphere + ", " + kSphere + R"(, { "shape": "sphere", "radiu": 1 })"),
              "edits[2].radiu", "unknown key (did you mean 'radius'?)");
  expectError(sceneWith(kSphere, R"("voxelsize": 0.1, )"), "voxelsize",
              "unknown key (did you mean 'voxel_size'?)");
  expectError(
      sceneWith(kSphere, R"("camera": { "eye": [1, 2, 3], "target": [0, 0, 0], "zoom": 2 }, )"),
      "camera.zoom", "unknown key (camera takes eye, target, fov)");
  // A parameter of another shape is unknown too.
  expectEditError(R"({ "shape": "sphere", "radius": 1, "half_extents": [1, 1, 1] })",
                  "half_extents", "unknown key (a sphere edit takes shape, radius, position");
  // Unknown keys are found before missing ones (a typo gives the typo, not "missing radius").
  expectEditError(R"({ "shape": "sphere", "raduis": 1 })", "raduis", "unknown key");
}

TEST(SceneJson, DuplicateKeys) {
  expectEditError(R"({ "shape": "sphere", "radius": 1, "radius": 2 })", "radius", "duplicate key");
  expectError("{ \"bricklayer\": 1, \"bricklayer\": 1, \"edits\": [] }", "bricklayer",
              "duplicate key");
}

TEST(SceneJson, WrongTypes) {
  expectEditError(R"({ "shape": "sphere", "radius": "1" })", "radius",
                  "must be a number (got a string)");
  expectEditError(R"({ "shape": "sphere", "radius": true })", "radius",
                  "must be a number (got a boolean)");
  expectEditError(R"({ "shape": "sphere", "radius": null })", "radius",
                  "must be a number (got null)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "position": 3 })", "position",
                  "must be an array of 3 numbers (got a number)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "position": [0, "1", 2] })", "position[1]",
                  "must be a number (got a string)");
  expectEditError(R"({ "shape": 1, "radius": 1 })", "shape", "must be a string (got a number)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "op": 0 })", "op", "must be a string");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "rotation": {} })", "rotation",
                  "must be 3 numbers (degrees about X, Y, Z) or 4 (unit quaternion");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "color": [1, [1], 1] })", "color[1]",
                  "must be a number (got an array)");
  expectError(sceneWith(kSphere + ", 5"), "edits[1]", "must be an object (got a number)");
  expectError("{ \"bricklayer\": 1, \"edits\": {} }", "edits",
              "must be an array of edits (got an object)");
  expectError(sceneWith(kSphere, "\"name\": 3, "), "name", "must be a string (got a number)");
  expectError(sceneWith(kSphere, "\"camera\": [1], "), "camera",
              "must be an object (got an array)");
  expectError(sceneWith(kSphere, "\"voxel_size\": \"fine\", "), "voxel_size", "must be a number");
}

TEST(SceneJson, MissingKeys) {
  expectError("{ \"bricklayer\": 1 }", "edits", "missing required key");
  expectEditError(R"({ "radius": 1 })", "shape", "missing required key");
  expectEditError(R"({ "shape": "sphere" })", "radius", "missing required key (a sphere needs it)");
  expectEditError(R"({ "shape": "box" })", "half_extents", "missing required key (a box needs it)");
  expectEditError(R"({ "shape": "torus", "major_radius": 1 })", "minor_radius",
                  "missing required key");
  expectEditError(R"({ "shape": "box_frame", "half_extents": [1, 1, 1] })", "thickness",
                  "missing required key");
  expectError(sceneWith(kSphere, R"("camera": { "target": [0, 0, 0] }, )"), "camera.eye",
              "missing required key");
  expectError(sceneWith(kSphere, R"("camera": { "eye": [1, 1, 1] }, )"), "camera.target",
              "missing required key");
}

TEST(SceneJson, NumbersOutsideFloatRange) {
  expectEditError(R"({ "shape": "sphere", "radius": 1e39 })", "radius",
                  "outside the float range |x| <= 3.4e38 (got 1e+39)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "rotation": [0, -4e38, 0] })", "rotation[1]",
                  "outside the float range");
  expectEditError(R"({ "shape": "sphere", "radius": 1e400 })", "radius", "number overflow");
  expectEditError(R"({ "shape": "sphere", "radius": -1e400 })", "radius", "number overflow");
}

TEST(SceneJson, PositionAndSizeLimits) {
  expectEditError(R"({ "shape": "sphere", "radius": 1, "position": [0, 0, 2e7] })", "position[2]",
                  "must be within [-1e7, 1e7] (got 2e+07)");
  expectEditError(R"({ "shape": "sphere", "radius": 1.5e7 })", "radius",
                  "must be at most 1e7 (got 1.5e+07)");
  expectEditError(R"({ "shape": "box", "half_extents": [1, 2e7, 1] })", "half_extents[1]",
                  "must be at most 1e7");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "scale": 1e8 })", "scale",
                  "must be at most 1e7");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "blend": 2e7 })", "blend",
                  "must be at most 1e7");
  expectError(sceneWith(kSphere, R"("camera": { "eye": [1e8, 0, 0], "target": [0, 0, 0] }, )"),
              "camera.eye[0]", "must be within [-1e7, 1e7]");
  expectError(sceneWith(kSphere, "\"voxel_size\": 1e8, "), "voxel_size", "must be at most 1e7");
}

TEST(SceneJson, NegativeAndZeroSizes) {
  expectEditError(R"({ "shape": "sphere", "radius": -1 })", "radius", "must be > 0 (got -1)");
  expectEditError(R"({ "shape": "sphere", "radius": 0 })", "radius", "must be > 0 (got 0)");
  expectEditError(R"({ "shape": "sphere", "radius": 1e-9 })", "radius",
                  "must be at least 1e-6 (got 1e-09)");
  expectEditError(R"({ "shape": "box", "half_extents": [1, 0, 1] })", "half_extents[1]",
                  "must be > 0");
  expectEditError(R"({ "shape": "box", "half_extents": [1, 1, 1], "rounding": -0.1 })", "rounding",
                  "must be >= 0 (got -0.1)");
  expectEditError(R"({ "shape": "box", "half_extents": [1, 0.2, 1], "rounding": 0.3 })", "rounding",
                  "must be <= the smallest half extent 0.2 (got 0.3)");
  expectEditError(R"({ "shape": "torus", "major_radius": -1, "minor_radius": 0.1 })",
                  "major_radius", "must be >= 0 (got -1)");
  expectEditError(R"({ "shape": "torus", "major_radius": 1, "minor_radius": 0 })", "minor_radius",
                  "must be > 0");
  expectEditError(R"({ "shape": "capsule", "half_height": -1, "radius": 0.1 })", "half_height",
                  "must be >= 0");
  expectEditError(R"({ "shape": "capsule", "half_height": 1, "radius": 0 })", "radius",
                  "must be > 0");
  expectEditError(R"({ "shape": "capsule", "half_height": 1e-7, "radius": 1 })", "half_height",
                  "must be 0 or at least 1e-6");
  expectEditError(R"({ "shape": "cylinder", "half_height": 0, "radius": 1 })", "half_height",
                  "must be > 0");
  expectEditError(R"({ "shape": "cylinder", "half_height": 1, "radius": -2 })", "radius",
                  "must be > 0");
  expectEditError(R"({ "shape": "cone", "half_height": 0, "radius": 1 })", "half_height",
                  "must be > 0");
  expectEditError(R"({ "shape": "cone", "half_height": 1, "radius": -1 })", "radius",
                  "must be >= 0");
  expectEditError(R"({ "shape": "cone", "half_height": 1, "radius": 1, "top_radius": -1 })",
                  "top_radius", "must be >= 0");
  expectEditError(R"({ "shape": "cone", "half_height": 1, "radius": 0 })", "radius",
                  "radius and top_radius cannot both be 0");
  expectEditError(R"({ "shape": "octahedron", "radius": 0 })", "radius", "must be > 0");
  expectEditError(R"({ "shape": "box_frame", "half_extents": [1, 1, 1], "thickness": 0 })",
                  "thickness", "must be > 0");
  expectEditError(R"({ "shape": "box_frame", "half_extents": [1, 1, 0.1], "thickness": 0.2 })",
                  "thickness", "must be <= the smallest half extent 0.1");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "scale": 0 })", "scale",
                  "must be > 0 (got 0)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "scale": -2 })", "scale", "must be > 0");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "scale": 1e-300 })", "scale",
                  "must be at least 1e-6");
  expectError(sceneWith(kSphere, "\"voxel_size\": 0, "), "voxel_size", "must be > 0 (got 0)");
  expectError(sceneWith(kSphere, "\"voxel_size\": -0.1, "), "voxel_size", "must be > 0 (got -0.1)");
}

TEST(SceneJson, BlendLimits) {
  expectEditError(R"({ "shape": "sphere", "radius": 1, "blend": -0.1 })", "blend",
                  "must be >= 0 (got -0.1)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "blend": 1e-9 })", "blend",
                  "must be 0 (hard) or at least 1e-6 (got 1e-09), to keep the GPU's smooth-blend "
                  "math free of subnormal floats");
}

TEST(SceneJson, UnknownShapeOrOp) {
  expectEditError(R"({ "shape": "sphre", "radius": 1 })", "shape",
                  "unknown shape 'sphre' (expected sphere, box, torus, capsule, cylinder, cone, "
                  "octahedron or box_frame)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "op": "add" })", "op",
                  "unknown op 'add' (expected union, subtract or intersect)");
  expectEditError(R"({ "shape": "Sphere", "radius": 1 })", "shape", "unknown shape 'Sphere'");
}

TEST(SceneJson, WrongArrayLengths) {
  expectEditError(R"({ "shape": "sphere", "radius": 1, "position": [0, 0] })", "position",
                  "must be an array of 3 numbers (got 2 elements)");
  expectEditError(R"({ "shape": "box", "half_extents": [1, 1, 1, 1] })", "half_extents",
                  "must be an array of 3 numbers (got 4 elements)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "rotation": [1, 2] })", "rotation",
                  "(got 2 elements)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "rotation": [0, 0, 0, 1, 0] })", "rotation",
                  "(got 5 elements)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "color": [1, 1] })", "color",
                  "must be an array of 3 numbers (got 2 elements)");
  expectError(sceneWith(kSphere, R"("camera": { "eye": [1, 2, 3, 4], "target": [0, 0, 0] }, )"),
              "camera.eye", "must be an array of 3 numbers (got 4 elements)");
}

TEST(SceneJson, EditCount) {
  expectError(sceneWith(""), "edits", "must hold at least one edit (got an empty list)");
  std::string many;
  for (uint32_t i = 0; i < kMaxEdits; ++i) many += (i ? "," : "") + kSphere;
  EXPECT_EQ(parseOk(sceneWith(many)).edits.size(), size_t(kMaxEdits));
  expectError(sceneWith(many + "," + kSphere), "edits", "too many edits (more than 65535");
}

// Issue 13, defect 6: the edit limit was checked after the whole file was parsed (200,000 edits:
// 36-49 s before "too many edits"). The parser must stop at edit 65536: malformed JSON after it
// is never reached, so the error is the edit count, not the syntax error.
TEST(SceneJson, TooManyEditsStopsTheParserAtTheFirstEditPastTheLimit) {
  std::string many;
  many.reserve(size_t(kMaxEdits + 2) * (kSphere.size() + 1));
  for (uint32_t i = 0; i < kMaxEdits + 1; ++i) many += (i ? "," : "") + kSphere;
  expectError(sceneWith(many + ", { \"shape\": ], ]"), "edits",
              "too many edits (more than 65535; stopped reading at edits[65535])");
  // At the limit, the same malformed tail is what gets reported.
  many.resize(many.size() - kSphere.size() - 1);
  auto r = parseScene(sceneWith(many + ", { \"shape\": ], ]"), kName);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("malformed JSON"), std::string::npos) << r.error();
  // Only the root's edit list is counted: a long array elsewhere is some other error.
  std::string numbers = "[0";
  for (uint32_t i = 0; i < kMaxEdits + 10; ++i) numbers += ",0";
  expectError(sceneWith(kSphere, "\"camera\": { \"eye\": " + numbers + "] }, "), "camera.eye",
              "must be an array of 3 numbers (got 65546 elements)");
}

// Issue 13, defect 2: `build /dev/zero` read until std::bad_alloc. A regular file above the limit
// is refused from its size, before it is read; anything else is read only up to the limit.
TEST(SceneJson, SceneFileSizeIsLimitedBeforeReading) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "bl_scene_size";
  std::filesystem::create_directories(dir);
  const std::string big = (dir / "big.json").string();
  {
    std::FILE* f = std::fopen(big.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fclose(f);
  }
  std::filesystem::resize_file(big, kMaxSceneFileBytes + 1);  // sparse: nothing is written
  auto r = loadScene(big);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), big +
                           ": too large: 67108865 bytes, more than the 64 MiB (67108864 bytes) "
                           "a scene file may hold");
  auto zero = loadScene("/dev/zero");
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error(),
            "/dev/zero: too large: more than the 64 MiB (67108864 bytes) a scene "
            "file may hold (read stopped there)");
  // Text in memory has the same limit.
  auto text = parseScene(std::string(kMaxSceneFileBytes + 1, ' '), kName);
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().find("t.json: too large: 67108865 bytes"), std::string::npos);
}

TEST(SceneJson, ColorRange) {
  expectEditError(R"({ "shape": "sphere", "radius": 1, "color": [1, 1.5, 0] })", "color[1]",
                  "must be in [0, 1] (got 1.5)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "color": [-0.1, 1, 0] })", "color[0]",
                  "must be in [0, 1]");
}

TEST(SceneJson, Camera) {
  auto cam = [](const std::string& c) { return sceneWith(kSphere, "\"camera\": " + c + ", "); };
  expectError(cam(R"({ "eye": [1, 2, 3], "target": [0, 0, 0], "fov": 0 })"), "camera.fov",
              "must be in (0, 180) degrees (got 0)");
  expectError(cam(R"({ "eye": [1, 2, 3], "target": [0, 0, 0], "fov": 180 })"), "camera.fov",
              "must be in (0, 180) degrees");
  expectError(cam(R"({ "eye": [1, 2, 3], "target": [1, 2, 3] })"), "camera.target",
              "must differ from camera.eye");
}

TEST(SceneJson, QuaternionRotation) {
  expectEditError(R"({ "shape": "sphere", "radius": 1, "rotation": [0, 0, 0, 2] })", "rotation",
                  "not a unit quaternion (|q| = 2; must be within 1e-3 of 1)");
  expectEditError(R"({ "shape": "sphere", "radius": 1, "rotation": [0, 0, 0, 0] })", "rotation",
                  "not a unit quaternion");
  // Within 1e-3 of unit length: accepted and normalized.
  Scene s =
      parseOk(sceneWith(R"({ "shape": "sphere", "radius": 1, "rotation": [0, 0.6, 0, 0.8008] })"));
  const dquat& q = s.edits[0].rotation;
  EXPECT_NEAR(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), 1.0, 1e-15);
  EXPECT_NEAR(q[1] / q[3], 0.6 / 0.8008, 1e-15);
  // A written unit quaternion is kept bit for bit.
  Scene u =
      parseOk(sceneWith(R"({ "shape": "sphere", "radius": 1, "rotation": [0, 0.6, 0, 0.8] })"));
  EXPECT_EQ(u.edits[0].rotation, (dquat{0, 0.6, 0, 0.8}));
}

TEST(SceneJson, HostileInputStaysOneLine) {
  std::string deep(100000, '[');
  std::string deepPath;
  for (int i = 0; i < 32; ++i) deepPath += "[0]";
  expectError(deep + std::string(100000, ']'), deepPath, "nested deeper than 32 levels");
  std::string wide = "{ \"bricklayer\": 1, \"edits\": [ {";
  for (int i = 0; i < 100; ++i) wide += (i ? ", " : "") + ("\"k" + std::to_string(i) + "\": 1");
  expectError(wide + "} ] }", "edits[0]", "object has more than 64 keys");
  // Control characters and long keys are escaped and cut in the message.
  expectEditError("{ \"shape\": \"sphere\", \"radius\": 1, \"a\\nb\": 1 }", "a\\x0ab",
                  "unknown key");
  std::string longKey(5000, 'x');
  auto r = parseScene(sceneWith("{ \"shape\": \"sphere\", \"radius\": 1, \"" + longKey + "\": 1 }"),
                      kName);
  ASSERT_FALSE(r.ok());
  EXPECT_LT(r.error().size(), 400u);
}

TEST(SceneJson, EveryTruncationIsAnError) {
  // Every prefix of a valid file (and the file with each byte replaced) must give an error or
  // a scene, never a crash or a multi-line message.
  std::string text = sceneToJson(randomScene(7, RandomSceneOptions{.minEdits = 3, .maxEdits = 3}));
  for (size_t n = 0; n + 1 < text.size(); ++n) {
    auto r = parseScene(text.substr(0, n), kName);
    if (!r.ok()) {
      EXPECT_EQ(r.error().find('\n'), std::string::npos);
    }
  }
  const char subst[] = {'\0', '"', '{', ']', '-', '9', 'e', '\x80'};
  for (size_t n = 0; n < text.size(); n += 3) {
    std::string t = text;
    t[n] = subst[n % sizeof subst];
    auto r = parseScene(t, kName);
    if (!r.ok()) {
      EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
    }
  }
}

TEST(SceneJson, LoadSceneReadErrors) {
  auto r = loadScene("/nonexistent/dir/scene.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "/nonexistent/dir/scene.json: cannot read: No such file or directory");
  auto d = loadScene(BL_SOURCE_DIR "/scenes");
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error(), BL_SOURCE_DIR "/scenes: cannot read: Is a directory");
}

// ---- round trip ---------------------------------------------------------------------------

TEST(SceneJson, RoundTripIsExact) {
  Scene s;
  s.voxelSize = 0.0123456789;
  s.camera = Camera{.eye = {1.0 / 3, -2e-5, 7e6}, .target = {0.1, 0.2, 0.3}, .fovDegrees = 61.25};
  Edit a;
  a.shape = Shape::Box;
  a.params = {1.0 / 3, 0.25, 0.7, 0.1};
  a.position = {-0.0, 1e-7, 9999999.5};
  a.rotation = quatFromEulerDegrees(10, 20, 30);
  a.op = Op::Subtract;
  a.blend = 0.3;
  a.scale = 1.7;
  a.color = {0.3f, 1.0f / 3.0f, 0.0f};
  s.edits.push_back(a);
  Edit b;
  b.shape = Shape::Cone;
  b.params = {0.5, 0.2, 0, 0};
  b.op = Op::Intersect;
  s.edits.push_back(b);
  for (uint32_t i = 0; i < kShapeCount; ++i) {
    Edit e;
    e.shape = Shape(i);
    // Only the slots the shape uses (the others are not part of the format and stay 0).
    const std::array<double, 4> params[kShapeCount] = {
        {0.4, 0, 0, 0},   {0.5, 0.6, 0.7, 0.05}, {0.4, 0.3, 0, 0}, {0.4, 0.3, 0, 0},
        {0.4, 0.3, 0, 0}, {0.4, 0.3, 0.2, 0},    {0.4, 0, 0, 0},   {0.5, 0.6, 0.7, 0.05}};
    e.params = params[i];
    e.rotation = quatFromEulerDegrees(i * 17.0, i * 31.0, i * 43.0);
    s.edits.push_back(e);
  }
  std::string text = sceneToJson(s);
  Scene back = parseOk(text);
  expectSameScene(s, back);
  EXPECT_EQ(sceneToJson(back), text);
  EXPECT_TRUE(std::signbit(back.edits[0].position[0]));  // -0 survives
}

TEST(SceneJson, RoundTripOfGeneratedScenes) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    Scene s = randomScene(seed, RandomSceneOptions{});
    Scene back = parseOk(sceneToJson(s));
    expectSameScene(s, back);
  }
  Scene d = dropsScene(DropsOptions{});
  expectSameScene(d, parseOk(sceneToJson(d)));
}

TEST(SceneJson, BundledScenesLoad) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(BL_SOURCE_DIR "/scenes")) {
    if (f.path().extension() != ".json") continue;
    auto r = loadScene(f.path().string());
    EXPECT_TRUE(r.ok()) << r.error();
    if (r.ok()) {
      expectSameScene(*r, parseOk(sceneToJson(*r)));
    }
    ++n;
  }
  EXPECT_GE(n, 3);
}

// ---- rotation convention ------------------------------------------------------------------

TEST(SceneJson, RotationConvention) {
  // 90 degrees about Y maps local +X to world -Z (right-handed, counter-clockwise looking down
  // the axis towards the origin).
  Scene s = parseOk(sceneWith(R"({ "shape": "sphere", "radius": 1, "rotation": [0, 90, 0] })"));
  const dquat& q = s.edits[0].rotation;
  expectNear3(rotate(q, {1, 0, 0}), {0, 0, -1});
  expectNear3(rotate(q, {0, 0, 1}), {1, 0, 0});
  // The evaluation form agrees: rot0.xyz is the world direction of local +X.
  glsl::Edit g = toGpuEdit(s.edits[0], {0, 0, 0});
  EXPECT_NEAR(g.rot0.x, 0.0f, 1e-7f);
  EXPECT_NEAR(g.rot0.y, 0.0f, 1e-7f);
  EXPECT_NEAR(g.rot0.z, -1.0f, 1e-7f);
  // 90 about X maps +Y to +Z; 90 about Z maps +X to +Y.
  expectNear3(rotate(quatFromEulerDegrees(90, 0, 0), {0, 1, 0}), {0, 0, 1});
  expectNear3(rotate(quatFromEulerDegrees(0, 0, 90), {1, 0, 0}), {0, 1, 0});
  // Order: X first, then Y, then Z about the fixed world axes (R = Rz Ry Rx). With [90, 90, 0]
  // local +Y goes to +Z (about X), then to +X (about Y); the other order would give +Z.
  expectNear3(rotate(quatFromEulerDegrees(90, 90, 0), {0, 1, 0}), {1, 0, 0});
  // [90, 0, 90]: +Y -> +Z (about X) -> +Z (about Z).  +X -> +X -> +Y.
  expectNear3(rotate(quatFromEulerDegrees(90, 0, 90), {0, 1, 0}), {0, 0, 1});
  expectNear3(rotate(quatFromEulerDegrees(90, 0, 90), {1, 0, 0}), {0, 1, 0});
  // The quaternion form of the same rotation reads the same.
  double h = std::sqrt(0.5);
  Scene t = parseOk(sceneWith("{ \"shape\": \"sphere\", \"radius\": 1, \"rotation\": [0, " +
                              std::to_string(h) + ", 0, " + std::to_string(h) + "] }"));
  expectNear3(rotate(t.edits[0].rotation, {1, 0, 0}), {0, 0, -1});
}

// A scene changed in memory (the viewer's panel) gets the file's checks and wording.
TEST(SceneJson, ValidateSceneInMemory) {
  auto scene = bl::parseScene(R"({ "bricklayer": 1, "edits": [
      { "shape": "sphere", "radius": 0.5 },
      { "shape": "box", "half_extents": [0.3, 0.2, 0.4], "rounding": 0.1 } ] })",
                              "mem.json");
  ASSERT_TRUE(scene.ok()) << scene.error();
  EXPECT_TRUE(bl::validateScene(*scene, "mem.json").ok());
  bl::Scene bad = *scene;
  bad.edits[1].params[3] = 0.25;  // rounding above the smallest half extent (0.2)
  auto r = bl::validateScene(bad, "mem.json");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind("mem.json: edits[1].rounding: must be <= the smallest half extent", 0),
            0u)
      << r.error();
  bad = *scene;
  bad.edits[0].params[0] = 0;  // zero radius
  r = bl::validateScene(bad, "mem.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("edits[0].radius: must be > 0"), std::string::npos) << r.error();
  bad = *scene;
  bad.edits[0].blend = 1e-9;  // neither hard nor a usable blend
  EXPECT_FALSE(bl::validateScene(bad, "mem.json").ok());
}
