// scene_json_internal.h — what the scene-file reader (scene_json_parse.cpp, which calls the
// checks of scene_json_validate.cpp) and the writer (scene_json_write.cpp) share: the JSON type,
// the format version, the shape parameter table, the number and path text of
// scene_json_text.cpp. Private to core/scene_json_*.cpp; the API is scene_json.h.
#pragma once
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene.h"

namespace bl::scene_json {

// ordered_json keeps document order, so "the first unknown key" is the first one in the file.
using Json = nlohmann::ordered_json;

constexpr int kFormatVersion = 1;
constexpr size_t kMaxShownChars = 60;  // longest key or string echoed back in an error

// ---- formatting (scene_json_text.cpp) -----------------------------------------------------

// Shortest decimal that reads back as exactly x. "-0" would read back as the integer 0, so
// negative zero is written "-0.0".
std::string formatDouble(double x);
// Shortest decimal of a float, if reading it as a double and rounding that to float gives the
// same float back (double rounding can break it in rare cases); else the exact double value.
std::string formatFloat(float x);
// Text taken from the input, made safe to echo: one line, printable, not too long.
std::string shown(const std::string& s, bool escapeNonAscii, size_t maxChars = kMaxShownChars);
std::string childPath(const std::string& parent, const std::string& key);
std::string indexPath(const std::string& parent, size_t i);
std::string pathOrRoot(const std::string& path);

// ---- validation (scene_json_validate.cpp) -------------------------------------------------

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

enum class Range { Positive, NonNegative };

// One shape parameter as written in the file, and where it lands in Edit::params.
struct ParamSpec {
  const char* key;
  uint32_t count;  // 1 number or 3 (half extents)
  uint32_t index;  // first slot in Edit::params
  Range range;
  bool optional;  // optional parameters default to 0
};

const std::vector<ParamSpec>& shapeParams(Shape shape);

// Reads and checks a parsed scene document (scene_json.h's rules); false: r.error() says why.
bool readScene(Reader& r, const Json& j, Scene& scene);

}  // namespace bl::scene_json
