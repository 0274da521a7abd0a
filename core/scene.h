// scene.h — the scene model: an ordered edit list, each edit a primitive with a rigid transform
// and uniform scale, combined into the running field by union / subtract / intersect.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bl {

enum class Shape : uint32_t { Sphere, Box, Torus, Capsule, Cylinder, Cone, Octahedron, BoxFrame };
enum class Op : uint32_t { Union, Subtract, Intersect };

constexpr uint32_t kShapeCount = 8;
constexpr uint32_t kMaxEdits = 65535;  // scene-file limit (the seed capped at 1024)
// Largest scene file read, in bytes (64 MiB): checked before the file is read. A file at the
// edit limit with every key and 17-digit numbers is about 26 MB; `gen drops --edits 65535`
// writes 9.7 MB.
constexpr uint64_t kMaxSceneFileBytes = uint64_t(64) << 20;
// Non-zero sizes, scales, blend radii and voxel sizes lie in [kMinSceneLength, kMaxSceneLength]
// world units (docs/FORMATS.md): the scene key voxel_size and every --voxel-size flag alike.
constexpr double kMinSceneLength = 1e-6;
constexpr double kMaxSceneLength = 1e7;

const char* shapeName(Shape s);
const char* opName(Op o);
std::optional<Shape> shapeFromName(const std::string& name);
std::optional<Op> opFromName(const std::string& name);

using dvec3 = std::array<double, 3>;
using dquat = std::array<double, 4>;  // x, y, z, w; unit length; rotates local -> world

// Shape parameters as written in the scene file (not the evaluation form):
//   sphere     {radius}
//   box        {hx, hy, hz, rounding}          (rounding <= min half extent)
//   torus      {major_radius, minor_radius}
//   capsule    {half_height, radius}           (along local Y)
//   cylinder   {half_height, radius}           (along local Y)
//   cone       {half_height, radius, top_radius} (along local Y, radius at y = -h)
//   octahedron {radius}                        (centre to vertex)
//   box_frame  {hx, hy, hz, thickness}
struct Edit {
  Shape shape = Shape::Sphere;
  Op op = Op::Union;
  std::array<double, 4> params{};
  dvec3 position{0, 0, 0};
  dquat rotation{0, 0, 0, 1};
  double scale = 1.0;
  double blend = 0.0;                   // smooth radius in world units; 0 = hard
  std::array<float, 3> color{1, 1, 1};  // linear RGB 0..1
};

struct Camera {
  dvec3 eye{0, 0, 5};
  dvec3 target{0, 0, 0};
  double fovDegrees = 45.0;  // vertical
};

struct Scene {
  std::string name;         // the file's "name" and "description" (free text; "" when absent),
  std::string description;  // kept so that a scene saved by the viewer keeps them
  double voxelSize = 0.02;
  std::vector<Edit> edits;
  std::optional<Camera> camera;
};

// Quaternion from rotation angles in degrees, applied about the fixed world axes X, then Y,
// then Z (R = Rz * Ry * Rx). Documented in docs/FORMATS.md.
dquat quatFromEulerDegrees(double rx, double ry, double rz);

}  // namespace bl
