// scene_json_text.cpp — how scene files write numbers (exactly, shortest first) and how their
// errors show input text and JSON paths (scene_json_internal.h).
#include <charconv>
#include <cmath>
#include <cstdio>

#include "scene_json_internal.h"

namespace bl::scene_json {

std::string formatDouble(double x) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, res.ptr);
  if (x == 0 && std::signbit(x)) s = "-0.0";
  return s;
}

std::string formatFloat(float x) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  double back = 0;
  auto parsed = std::from_chars(buf, res.ptr, back);
  if (parsed.ec == std::errc() && float(back) == x && !(x == 0 && std::signbit(x)))
    return std::string(buf, res.ptr);
  return formatDouble(double(x));
}

std::string shown(const std::string& s, bool escapeNonAscii, size_t maxChars) {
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

}  // namespace bl::scene_json
