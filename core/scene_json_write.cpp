// scene_json_write.cpp — writing a scene file: pretty JSON that parseScene reads back exactly,
// keys at their default value left out (scene_json.h).
#include <array>
#include <cmath>

#include "scene_json.h"
#include "scene_json_internal.h"

namespace bl {

namespace scene_json {
namespace {

std::string numbers(const double* v, size_t n) {
  std::string s = "[";
  for (size_t i = 0; i < n; ++i) s += (i ? ", " : "") + formatDouble(v[i]);
  return s + "]";
}

std::string editToJson(const Edit& e) {
  std::string s = std::string("{ \"shape\": \"") + shapeName(e.shape) + "\"";
  auto field = [&](const char* key, const std::string& value) {
    s += std::string(", \"") + key + "\": " + value;
  };
  for (const ParamSpec& p : shapeParams(e.shape)) {
    if (p.optional && e.params[p.index] == 0 && !std::signbit(e.params[p.index])) continue;
    field(p.key, p.count == 1 ? formatDouble(e.params[p.index]) : numbers(&e.params[p.index], 3));
  }
  field("position", numbers(e.position.data(), 3));
  if (e.rotation != dquat{0, 0, 0, 1}) field("rotation", numbers(e.rotation.data(), 4));
  if (e.scale != 1) field("scale", formatDouble(e.scale));
  if (e.op != Op::Union) field("op", std::string("\"") + opName(e.op) + "\"");
  if (!(e.blend == 0 && !std::signbit(e.blend))) field("blend", formatDouble(e.blend));
  // std::string("[") rather than "[" + ...: GCC 12 -O3 gives a false -Wrestrict for the
  // latter (const char* + std::string&&) in this file.
  if (e.color != std::array<float, 3>{1, 1, 1})
    field("color", std::string("[") + formatFloat(e.color[0]) + ", " + formatFloat(e.color[1]) +
                       ", " + formatFloat(e.color[2]) + "]");
  return s + " }";
}

}  // namespace
}  // namespace scene_json

using namespace scene_json;

std::string sceneToJson(const Scene& scene) {
  std::string s = "{\n  \"bricklayer\": " + std::to_string(kFormatVersion) + ",\n";
  if (!scene.name.empty()) s += "  \"name\": " + Json(scene.name).dump() + ",\n";
  if (!scene.description.empty())
    s += "  \"description\": " + Json(scene.description).dump() + ",\n";
  s += "  \"voxel_size\": " + formatDouble(scene.voxelSize) + ",\n";
  if (scene.camera) {
    const Camera& c = *scene.camera;
    s += "  \"camera\": { \"eye\": " + numbers(c.eye.data(), 3) +
         ", \"target\": " + numbers(c.target.data(), 3) +
         ", \"fov\": " + formatDouble(c.fovDegrees) + " },\n";
  }
  s += "  \"edits\": [\n";
  for (size_t i = 0; i < scene.edits.size(); ++i)
    s += "    " + editToJson(scene.edits[i]) + (i + 1 < scene.edits.size() ? ",\n" : "\n");
  s += "  ]\n}\n";
  return s;
}

}  // namespace bl
