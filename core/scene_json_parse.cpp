// scene_json_parse.cpp — reading a scene file: the size limit, the JSON parse with a path
// tracked through it (duplicate keys, nesting and the edit count stop it early), then the checks
// of scene_json_validate.cpp. The format is documented in docs/FORMATS.md.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <set>
#include <vector>

#include "scene_json.h"
#include "scene_json_internal.h"

namespace bl {

namespace scene_json {
namespace {

constexpr size_t kMaxDepth = 32;       // a valid scene nests 4 deep; deeper input stops early
constexpr size_t kMaxObjectKeys = 64;  // a valid scene object has at most 9 keys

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

}  // namespace
}  // namespace scene_json

using namespace scene_json;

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

}  // namespace bl
