#include "shading.h"

#include <iterator>

namespace bl::render {

namespace {
constexpr const char* kViewNames[] = {"shaded", "normals", "depth", "steps",
                                      "bricks", "edits",   "albedo", "level"};
}  // namespace

const char* viewName(View v) {
  return kViewNames[uint32_t(v)];
}

std::optional<View> viewFromName(const std::string& name) {
  for (uint32_t i = 0; i < std::size(kViewNames); ++i)
    if (name == kViewNames[i]) return View(i);
  return std::nullopt;
}

const char* viewNames() {
  return "shaded|normals|depth|steps|bricks|edits|albedo|level";
}

}  // namespace bl::render
