#include "app/scene_input.h"

#include <cstdio>

#include "core/scene_json.h"

namespace bl::app {

Result<Scene> loadSceneInput(const std::string& path) {
  if (path != "-") return loadScene(path);
  std::string text;
  char buf[65536];
  size_t n;
  // Read up to one byte past the limit: parseScene names the limit, an endless pipe stops.
  while (text.size() <= kMaxSceneFileBytes && (n = std::fread(buf, 1, sizeof buf, stdin)) > 0)
    text.append(buf, n);
  if (std::ferror(stdin)) return Error{"stdin: cannot read the scene"};
  return parseScene(text, "stdin");
}

}  // namespace bl::app
