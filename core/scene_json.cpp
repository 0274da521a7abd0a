// scene_json.cpp — scene files: strict validation (every key, type, range) on the way in, and an
// exact, readable writer on the way out. The format is documented in docs/FORMATS.md.
#include "scene_json.h"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>
#include <vector>

namespace bl {

namespace {

// ordered_json keeps document order, so "the first unknown key" is the first one in the file.
using Json = nlohmann::ordered_json;

constexpr int kFormatVersion = 1;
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
constexpr size_t kMaxDepth = 32;       // a valid scene nests 4 deep; deeper input stops early
constexpr size_t kMaxObjectKeys = 64;  // a valid scene object has at most 9 keys
constexpr size_t kMaxShownChars = 60;  // longest key or string echoed back in an error

// ---- formatting ---------------------------------------------------------------------------

// Shortest decimal that reads back as exactly x. "-0" would read back as the integer 0, so
// negative zero is written "-0.0".
std::string formatDouble(double x) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, res.ptr);
  if (x == 0 && std::signbit(x)) s = "-0.0";
  return s;
}

// Shortest decimal of a float, if reading it as a double and rounding that to float gives the
// same float back (double rounding can break it in rare cases); else the exact double value.
std::string formatFloat(float x) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  double back = 0;
  auto parsed = std::from_chars(buf, res.ptr, back);
  if (parsed.ec == std::errc() && float(back) == x && !(x == 0 && std::signbit(x)))
    return std::string(buf, res.ptr);
  return formatDouble(double(x));
}

// Text taken from the input, made safe to echo: one line, printable, not too long.
std::string shown(const std::string& s, bool escapeNonAscii, size_t maxChars = kMaxShownChars) {
  std::string out;
  for (unsigned char c : s) {
    if (out.size() >= maxChars) {
      out += "...";
      break;
    }
    if (c < 0x20 || c == 0x7f || (escapeNonAscii && c >= 0x80)) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += char(c);
    }
  }
  return out;
}

std::string childPath(const std::string& parent, const std::string& key) {
  std::string k = shown(key, false);
  return parent.empty() ? k : parent + "." + k;
}
std::string indexPath(const std::string& parent, size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}
std::string pathOrRoot(const std::string& path) {
  return path.empty() ? "(root)" : path;
}

// "too large: 70000000 bytes, more than the 64 MiB (67108864 bytes) a scene file may hold".
// bytes 0: the size is not known (a pipe or device, read up to the limit and no further).
std::string tooLarge(uint64_t bytes) {
  const std::string limit = std::to_string(kMaxSceneFileBytes >> 20) + " MiB (" +
                            std::to_string(kMaxSceneFileBytes) + " bytes)";
  if (!bytes)
    return "too large: more than the " + limit + " a scene file may hold (read stopped there)";
  return "too large: " + std::to_string(bytes) + " bytes, more than the " + limit +
         " a scene file may hold";
}

// ---- parse-time tracking ------------------------------------------------------------------

// Thrown from the parser callback and caught in parseScene (never crosses the API).
struct ParseAbort {
  std::string path;
  std::string reason;
};

// Follows the parser through the document so that errors the JSON parser itself raises get a
// path too, and rejects what the DOM would silently accept or choke on: duplicate keys (the DOM
// keeps the last), absurd nesting, objects with thousands of keys.
class PathTracker {
 public:
  bool onEvent(Json::parse_event_t event, const Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        if (m_frames.size() >= kMaxDepth)
          throw ParseAbort{nextPath(), "nested deeper than " + std::to_string(kMaxDepth) +
                                           " levels (a scene nests 4 deep)"};
        m_frames.emplace_back();
        m_frames.back().array = event == Json::parse_event_t::array_start;
        m_frames.back().path = m_frames.size() > 1 ? nextPathIn(m_frames[m_frames.size() - 2]) : "";
        // The scene's own edit list (root key "edits"): counted as it is read.
        m_frames.back().edits =
            m_frames.back().array && m_frames.size() == 2 && m_frames.back().path == "edits";
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        m_frames.pop_back();
        finishValue();
        break;
      case Json::parse_event_t::key: {
        Frame& f = m_frames.back();
        std::string key = parsed.get<std::string>();
        if (!f.keys.insert(key).second) throw ParseAbort{childPath(f.path, key), "duplicate key"};
        if (f.keys.size() > kMaxObjectKeys)
          throw ParseAbort{pathOrRoot(f.path),
                           "object has more than " + std::to_string(kMaxObjectKeys) + " keys"};
        f.key = key;
        f.haveKey = true;
        break;
      }
      case Json::parse_event_t::value:
        finishValue();
        break;
    }
    return true;
  }

  // Path of the value the parser reads next (or of the object it is in, between members).
  std::string nextPath() const { return m_frames.empty() ? "" : nextPathIn(m_frames.back()); }

 private:
  struct Frame {
    bool array = false;
    std::string path;
    size_t count = 0;      // arrays: elements finished
    bool haveKey = false;  // objects: a key was read and its value is not finished yet
    bool edits = false;    // the root's "edits" array
    std::string key;
    std::set<std::string> keys;
  };

  static std::string nextPathIn(const Frame& f) {
    if (f.array) return indexPath(f.path, f.count);
    return f.haveKey ? childPath(f.path, f.key) : f.path;
  }

  void finishValue() {
    if (m_frames.empty()) return;
    Frame& f = m_frames.back();
    if (f.array)
      ++f.count;
    else
      f.haveKey = false;
    // Stop at the first edit past the limit, not after parsing (and validating) the rest.
    if (f.edits && f.count > kMaxEdits)
      throw ParseAbort{"edits", "too many edits (more than " + std::to_string(kMaxEdits) +
                                    "; stopped reading at edits[" + std::to_string(kMaxEdits) +
                                    "])"};
  }

  std::vector<Frame> m_frames;
};

// nlohmann's message without its "[json.exception.xxx.nnn] " prefix, safe to echo.
std::string jsonReason(const std::exception& e) {
  std::string what = e.what();
  if (!what.empty() && what[0] == '[') {
    size_t close = what.find("] ");
    if (close != std::string::npos) what = what.substr(close + 2);
  }
  return shown(what, true, 400);
}

// ---- validation ---------------------------------------------------------------------------

// Collects the first error; every check returns false once it has failed.
class Reader {
 public:
  explicit Reader(const std::string& name) : m_name(name) {}
  bool fail(const std::string& path, const std::string& reason) {
    if (m_error.empty()) m_error = m_name + ": " + pathOrRoot(path) + ": " + reason;
    return false;
  }
  const std::string& error() const { return m_error; }

 private:
  const std::string& m_name;
  std::string m_error;
};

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

enum class Range { Positive, NonNegative };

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

// One shape parameter as written in the file, and where it lands in Edit::params.
struct ParamSpec {
  const char* key;
  uint32_t count;  // 1 number or 3 (half extents)
  uint32_t index;  // first slot in Edit::params
  Range range;
  bool optional;  // optional parameters default to 0
};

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
  std::string text;
  for (const char* key : {"name", "description"})
    if (j.contains(key) && !readString(r, j[key], key, text)) return false;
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

// ---- writing ------------------------------------------------------------------------------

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
  if (e.color != std::array<float, 3>{1, 1, 1})
    field("color", "[" + formatFloat(e.color[0]) + ", " + formatFloat(e.color[1]) + ", " +
                       formatFloat(e.color[2]) + "]");
  return s + " }";
}

}  // namespace

Result<Scene> parseScene(const std::string& text, const std::string& name) {
  if (text.size() > kMaxSceneFileBytes) return Error{name + ": " + tooLarge(text.size())};
  try {
    PathTracker tracker;
    Json json;
    try {
      json = Json::parse(text, [&tracker](int, Json::parse_event_t event, Json& parsed) {
        return tracker.onEvent(event, parsed);
      });
    } catch (const ParseAbort& a) {
      return Error{name + ": " + pathOrRoot(a.path) + ": " + a.reason};
    } catch (const Json::parse_error& e) {
      return Error{name + ": " + pathOrRoot(tracker.nextPath()) + ": malformed JSON at byte " +
                   std::to_string(e.byte) + ": " + jsonReason(e)};
    } catch (const Json::exception& e) {  // e.g. out_of_range.406: number overflow
      return Error{name + ": " + pathOrRoot(tracker.nextPath()) + ": " + jsonReason(e) +
                   " (numbers must fit a float, |x| <= 3.4e38)"};
    }
    Scene scene;
    Reader reader(name);
    if (!readScene(reader, json, scene)) return Error{reader.error()};
    return scene;
  } catch (const std::exception& e) {  // out of memory; never expected otherwise
    return Error{name + ": (root): cannot parse: " + shown(e.what(), true)};
  }
}

Result<Scene> loadScene(const std::string& path) {
  // A regular file's size is checked before reading it; anything else (a pipe, /dev/zero) is
  // read up to one byte past the limit.
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxSceneFileBytes) return Error{path + ": " + tooLarge(size)};
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return Error{path + ": cannot read: " + std::strerror(errno)};
  std::string text;
  char buf[1 << 16];
  size_t n;
  while (text.size() <= kMaxSceneFileBytes && (n = std::fread(buf, 1, sizeof buf, f)) > 0)
    text.append(buf, n);
  int err = std::ferror(f) ? errno : 0;
  std::fclose(f);
  if (err) return Error{path + ": cannot read: " + std::strerror(err)};
  if (text.size() > kMaxSceneFileBytes) return Error{path + ": " + tooLarge(0)};
  return parseScene(text, path);
}

Status validateScene(const Scene& scene, const std::string& name) {
  // One validator: the scene written out exactly (sceneToJson round-trips every value bit for
  // bit) and read back.
  auto parsed = parseScene(sceneToJson(scene), name);
  if (!parsed) return Error{parsed.error()};
  return Ok{};
}

std::string sceneToJson(const Scene& scene) {
  std::string s = "{\n  \"bricklayer\": " + std::to_string(kFormatVersion) + ",\n";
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
