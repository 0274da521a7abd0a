// fuzz_scene_json.cpp — libFuzzer target for the scene reader (core/scene_json.h). Any input:
// parseScene returns a scene or one error line, never crashes (the sanitizers watch memory and
// undefined behaviour). A scene it accepts must also pass validateScene, and writing it and
// reading it back must give the same text (sceneToJson is exact).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/scene_json.h"
#include "fuzz_require.h"

namespace {
void require(bool ok, const char* what) {
  fuzzRequire(ok, "fuzz_scene_json", what);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto scene = bl::parseScene(text, "fuzz.json");
  if (!scene) {
    require(scene.error().find('\n') == std::string::npos, "error is not one line");
    require(scene.error().rfind("fuzz.json: ", 0) == 0, "error does not name the file");
    return 0;
  }
  require(bl::validateScene(*scene, "fuzz.json").ok(), "accepted scene fails validateScene");
  const std::string written = bl::sceneToJson(*scene);
  auto back = bl::parseScene(written, "written.json");
  require(back.ok(), "sceneToJson output does not parse");
  require(bl::sceneToJson(*back) == written, "sceneToJson -> parseScene is not exact");
  return 0;
}
