// scene_json_validate.cpp — the checks of a parsed scene document: every key, type and range,
// one error line for the first that fails ("<name>: <json path>: <reason>"). The format is
// documented in docs/FORMATS.md.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <utility>

#include "scene_json.h"
#include "scene_json_internal.h"

namespace bl {

namespace scene_json {
namespace {

constexpr double kFloatMax = double(FLT_MAX);  // every number must fit a float (3.4e38)
// Largest size, scale, blend radius and |position| component, in world units. Far beyond any
// useful scene, and small enough that products of two of them stay well inside float range.
constexpr double kMaxLength = kMaxSceneLength;
// Smallest non-zero size, scale or blend radius. Keeps 1/scale, 1/(4 blend), e^2 of the smooth
// blends and the cone's precomputed inverse finite, normal floats on the GPU.
constexpr double kMinLength = kMinSceneLength;
constexpr double kQuatTolerance = 1e-3;  // most | |q| - 1 | accepted for a written quaternion
// A quaternion whose squared norm is this close to 1 is kept bit for bit (so that writing and
// reading back a normalized quaternion is exact); any other is divided by its norm.
constexpr double kQuatKeepTolerance = 16 * DBL_EPSILON;

std::string typeOf(const Json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_null()) return "null";
  if (v.is_array()) return "an array";
  return "an object";
}

// Optimal string alignment distance, for "did you mean".
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

bool checkKeys(Reader& r, const Json& obj, const std::string& path,
               const std::vector<std::string>& allowed, const std::string& owner) {
  for (const auto& item : obj.items()) {
    const std::string& key = item.key();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string best;
    size_t bestDist = 3;  // suggest only close matches
    for (const auto& a : allowed) {
      size_t d = editDistance(key, a);
      if (d < bestDist) bestDist = d, best = a;
    }
    if (!best.empty())
      return r.fail(childPath(path, key), "unknown key (did you mean '" + best + "'?)");
    std::string list;
    for (size_t i = 0; i < allowed.size(); ++i) list += (i ? ", " : "") + allowed[i];
    return r.fail(childPath(path, key), "unknown key (" + owner + " takes " + list + ")");
  }
  return true;
}

bool readNumber(Reader& r, const Json& v, const std::string& path, double& out) {
  if (!v.is_number()) return r.fail(path, "must be a number (got " + typeOf(v) + ")");
  double x = v.get<double>();
  if (!std::isfinite(x)) return r.fail(path, "must be a finite number");
  if (std::fabs(x) > kFloatMax)
    return r.fail(path, "outside the float range |x| <= 3.4e38 (got " + formatDouble(x) + ")");
  out = x;
  return true;
}

bool readString(Reader& r, const Json& v, const std::string& path, std::string& out) {
  if (!v.is_string()) return r.fail(path, "must be a string (got " + typeOf(v) + ")");
  out = v.get<std::string>();
  return true;
}

bool readNumbers(Reader& r, const Json& v, const std::string& path, size_t n, double* out) {
  std::string what = "must be an array of " + std::to_string(n) + " numbers";
  if (!v.is_array()) return r.fail(path, what + " (got " + typeOf(v) + ")");
  if (v.size() != n) return r.fail(path, what + " (got " + std::to_string(v.size()) + " elements)");
  for (size_t i = 0; i < n; ++i)
    if (!readNumber(r, v[i], indexPath(path, i), out[i])) return false;
  return true;
}

// A size (world units) or scale: sign, then the [1e-6, 1e7] window for non-zero values.
bool checkLength(Reader& r, const std::string& path, double x, Range range) {
  if (range == Range::Positive && !(x > 0))
    return r.fail(path, "must be > 0 (got " + formatDouble(x) + ")");
  if (range == Range::NonNegative && x < 0)
    return r.fail(path, "must be >= 0 (got " + formatDouble(x) + ")");
  if (x != 0 && x < kMinLength)
    return r.fail(path, std::string(range == Range::Positive ? "must be" : "must be 0 or") +
                            " at least 1e-6 (got " + formatDouble(x) +
                            "): smaller values underflow the GPU's float math");
  if (x > kMaxLength)
    return r.fail(path, "must be at most 1e7 (got " + formatDouble(x) +
                            "): sizes and scales are limited to 1e7");
  return true;
}

bool readPoint(Reader& r, const Json& v, const std::string& path, dvec3& out) {
  if (!readNumbers(r, v, path, 3, out.data())) return false;
  for (size_t i = 0; i < 3; ++i)
    if (std::fabs(out[i]) > kMaxLength)
      return r.fail(indexPath(path, i),
                    "must be within [-1e7, 1e7] (got " + formatDouble(out[i]) +
                        "): positions are limited to 1e7 units from the origin");
  return true;
}

}  // namespace

const std::vector<ParamSpec>& shapeParams(Shape shape) {
  using R = Range;
  static const std::vector<ParamSpec> kParams[kShapeCount] = {
      /* sphere */ {{"radius", 1, 0, R::Positive, false}},
      /* box */
      {{"half_extents", 3, 0, R::Positive, false}, {"rounding", 1, 3, R::NonNegative, true}},
      /* torus */
      {{"major_radius", 1, 0, R::NonNegative, false}, {"minor_radius", 1, 1, R::Positive, false}},
      /* capsule */
      {{"half_height", 1, 0, R::NonNegative, false}, {"radius", 1, 1, R::Positive, false}},
      /* cylinder */
      {{"half_height", 1, 0, R::Positive, false}, {"radius", 1, 1, R::Positive, false}},
      /* cone */
      {{"half_height", 1, 0, R::Positive, false},
       {"radius", 1, 1, R::NonNegative, false},
       {"top_radius", 1, 2, R::NonNegative, true}},
      /* octahedron */ {{"radius", 1, 0, R::Positive, false}},
      /* box_frame */
      {{"half_extents", 3, 0, R::Positive, false}, {"thickness", 1, 3, R::Positive, false}},
  };
  return kParams[uint32_t(shape)];
}

namespace {

const std::vector<std::string> kEditKeys = {"shape", "position", "rotation", "scale",
                                            "op",    "blend",    "color"};

std::string shapeList() {
  std::string s;
  for (uint32_t i = 0; i < kShapeCount; ++i)
    s += std::string(i == 0 ? "" : i + 1 == kShapeCount ? " or " : ", ") + shapeName(Shape(i));
  return s;
}

bool readShapeParams(Reader& r, const Json& j, const std::string& path, Edit& e) {
  for (const ParamSpec& p : shapeParams(e.shape)) {
    std::string at = childPath(path, p.key);
    if (!j.contains(p.key)) {
      if (p.optional) continue;  // params{} is zero-initialized
      return r.fail(at,
                    std::string("missing required key (a ") + shapeName(e.shape) + " needs it)");
    }
    if (p.count == 1) {
      if (!readNumber(r, j[p.key], at, e.params[p.index])) return false;
      if (!checkLength(r, at, e.params[p.index], p.range)) return false;
    } else {
      if (!readNumbers(r, j[p.key], at, p.count, &e.params[p.index])) return false;
      for (uint32_t i = 0; i < p.count; ++i)
        if (!checkLength(r, indexPath(at, i), e.params[p.index + i], p.range)) return false;
    }
  }
  const auto& a = e.params;
  double minHalf = std::min({a[0], a[1], a[2]});
  if (e.shape == Shape::Box && a[3] > minHalf)
    return r.fail(childPath(path, "rounding"), "must be <= the smallest half extent " +
                                                   formatDouble(minHalf) + " (got " +
                                                   formatDouble(a[3]) + ")");
  if (e.shape == Shape::BoxFrame && a[3] > minHalf)
    return r.fail(childPath(path, "thickness"), "must be <= the smallest half extent " +
                                                    formatDouble(minHalf) + " (got " +
                                                    formatDouble(a[3]) + ")");
  if (e.shape == Shape::Cone && a[1] == 0 && a[2] == 0)
    return r.fail(childPath(path, "radius"), "radius and top_radius cannot both be 0");
  return true;
}

bool readRotation(Reader& r, const Json& v, const std::string& path, dquat& out) {
  const char* what = "must be 3 numbers (degrees about X, Y, Z) or 4 (unit quaternion x, y, z, w)";
  if (!v.is_array()) return r.fail(path, std::string(what) + " (got " + typeOf(v) + ")");
  if (v.size() != 3 && v.size() != 4)
    return r.fail(path, std::string(what) + " (got " + std::to_string(v.size()) + " elements)");
  double q[4];
  if (!readNumbers(r, v, path, v.size(), q)) return false;
  if (v.size() == 3) {
    out = quatFromEulerDegrees(q[0], q[1], q[2]);
  } else {
    out = {q[0], q[1], q[2], q[3]};
  }
  double n2 = out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3];
  double n = std::sqrt(n2);
  if (v.size() == 4 && !(std::fabs(n - 1) <= kQuatTolerance))
    return r.fail(
        path, "not a unit quaternion (|q| = " + formatDouble(n) + "; must be within 1e-3 of 1)");
  if (std::fabs(n2 - 1) > kQuatKeepTolerance)
    for (double& c : out) c /= n;
  return true;
}

bool readEdit(Reader& r, const Json& j, const std::string& path, Edit& e) {
  if (!j.is_object()) return r.fail(path, "must be an object (got " + typeOf(j) + ")");
  if (!j.contains("shape")) return r.fail(childPath(path, "shape"), "missing required key");
  std::string shape;
  if (!readString(r, j["shape"], childPath(path, "shape"), shape)) return false;
  auto s = shapeFromName(shape);
  if (!s)
    return r.fail(childPath(path, "shape"),
                  "unknown shape '" + shown(shape, false) + "' (expected " + shapeList() + ")");
  e.shape = *s;

  std::vector<std::string> allowed = {"shape"};
  for (const ParamSpec& p : shapeParams(e.shape)) allowed.push_back(p.key);
  allowed.insert(allowed.end(), kEditKeys.begin() + 1, kEditKeys.end());
  if (!checkKeys(r, j, path, allowed, std::string("a ") + shape + " edit")) return false;
  if (!readShapeParams(r, j, path, e)) return false;

  if (j.contains("position") &&
      !readPoint(r, j["position"], childPath(path, "position"), e.position))
    return false;
  if (j.contains("rotation") &&
      !readRotation(r, j["rotation"], childPath(path, "rotation"), e.rotation))
    return false;
  if (j.contains("scale")) {
    std::string at = childPath(path, "scale");
    if (!readNumber(r, j["scale"], at, e.scale) || !checkLength(r, at, e.scale, Range::Positive))
      return false;
  }
  if (j.contains("op")) {
    std::string at = childPath(path, "op"), op;
    if (!readString(r, j["op"], at, op)) return false;
    auto o = opFromName(op);
    if (!o)
      return r.fail(
          at, "unknown op '" + shown(op, false) + "' (expected union, subtract or intersect)");
    e.op = *o;
  }
  if (j.contains("blend")) {
    std::string at = childPath(path, "blend");
    if (!readNumber(r, j["blend"], at, e.blend)) return false;
    if (e.blend < 0) return r.fail(at, "must be >= 0 (got " + formatDouble(e.blend) + ")");
    if (e.blend != 0 && e.blend < kMinLength)
      return r.fail(at, "must be 0 (hard) or at least 1e-6 (got " + formatDouble(e.blend) +
                            "), to keep the GPU's smooth-blend math free of subnormal floats");
    if (e.blend > kMaxLength)
      return r.fail(at, "must be at most 1e7 (got " + formatDouble(e.blend) + ")");
  }
  if (j.contains("color")) {
    std::string at = childPath(path, "color");
    double c[3];
    if (!readNumbers(r, j["color"], at, 3, c)) return false;
    for (size_t i = 0; i < 3; ++i) {
      if (!(c[i] >= 0 && c[i] <= 1))
        return r.fail(indexPath(at, i), "must be in [0, 1] (got " + formatDouble(c[i]) + ")");
      e.color[i] = float(c[i]);
    }
  }
  return true;
}

bool readCamera(Reader& r, const Json& j, Camera& cam) {
  const std::string path = "camera";
  if (!j.is_object()) return r.fail(path, "must be an object (got " + typeOf(j) + ")");
  if (!checkKeys(r, j, path, {"eye", "target", "fov"}, "camera")) return false;
  for (const char* key : {"eye", "target"}) {
    if (!j.contains(key)) return r.fail(childPath(path, key), "missing required key");
    if (!readPoint(r, j[key], childPath(path, key), key[0] == 'e' ? cam.eye : cam.target))
      return false;
  }
  if (j.contains("fov")) {
    if (!readNumber(r, j["fov"], "camera.fov", cam.fovDegrees)) return false;
    if (!(cam.fovDegrees > 0 && cam.fovDegrees < 180))
      return r.fail("camera.fov",
                    "must be in (0, 180) degrees (got " + formatDouble(cam.fovDegrees) + ")");
  }
  if (cam.eye == cam.target) return r.fail("camera.target", "must differ from camera.eye");
  return true;
}

}  // namespace

bool readScene(Reader& r, const Json& j, Scene& scene) {
  if (!j.is_object()) return r.fail("", "must be a JSON object (got " + typeOf(j) + ")");
  // The version first: a file of a later version should say so, not "unknown key".
  if (!j.contains("bricklayer"))
    return r.fail("bricklayer", "missing required key (the format version; must be 1)");
  double version = 0;
  if (!readNumber(r, j["bricklayer"], "bricklayer", version)) return false;
  if (version != kFormatVersion)
    return r.fail("bricklayer", "unsupported format version " + formatDouble(version) +
                                    " (this build reads version 1)");
  if (!checkKeys(r, j, "", {"bricklayer", "name", "description", "voxel_size", "camera", "edits"},
                 "a scene"))
    return false;
  if (j.contains("name") && !readString(r, j["name"], "name", scene.name)) return false;
  if (j.contains("description") && !readString(r, j["description"], "description", scene.description))
    return false;
  if (j.contains("voxel_size")) {
    if (!readNumber(r, j["voxel_size"], "voxel_size", scene.voxelSize)) return false;
    if (!checkLength(r, "voxel_size", scene.voxelSize, Range::Positive)) return false;
  }
  if (j.contains("camera")) {
    Camera cam;
    if (!readCamera(r, j["camera"], cam)) return false;
    scene.camera = cam;
  }
  if (!j.contains("edits")) return r.fail("edits", "missing required key");
  const Json& edits = j["edits"];
  if (!edits.is_array())
    return r.fail("edits", "must be an array of edits (got " + typeOf(edits) + ")");
  if (edits.empty()) return r.fail("edits", "must hold at least one edit (got an empty list)");
  // More than kMaxEdits edits never get here: PathTracker stops the parser at the first one.
  scene.edits.resize(edits.size());
  for (size_t i = 0; i < edits.size(); ++i)
    if (!readEdit(r, edits[i], indexPath("edits", i), scene.edits[i])) return false;
  return true;
}

}  // namespace scene_json

Status validateScene(const Scene& scene, const std::string& name) {
  // One validator: the scene written out exactly (sceneToJson round-trips every value bit for
  // bit) and read back.
  auto parsed = parseScene(sceneToJson(scene), name);
  if (!parsed) return Error{parsed.error()};
  return Ok{};
}

}  // namespace bl
