// scene_input.h — a command's SCENE.json argument: a file, or `-` for standard input
// (`bricklayer gen drops | bricklayer build - --out drops.brk`).
#pragma once
#include <string>

#include "core/result.h"
#include "core/scene.h"

namespace bl::app {

// The scene at `path`, or read from stdin when `path` is "-" (its errors then name "stdin").
Result<Scene> loadSceneInput(const std::string& path);

}  // namespace bl::app
