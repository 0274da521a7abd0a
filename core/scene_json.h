// scene_json.h — reading and writing scene files (JSON, format version 1, docs/FORMATS.md).
// Every input is validated: a bad scene is one error line, never a crash, never a silent clamp.
#pragma once
#include <string>

#include "result.h"
#include "scene.h"

namespace bl {

// Parses and validates a scene. Errors are ONE line: "<name>: <json path>: <reason>",
// e.g. "scene.json: edits[3].radius: must be > 0 (got -1)". `name` is the file path (or any
// label for text that did not come from a file). Throws nothing.
Result<Scene> parseScene(const std::string& text, const std::string& name);

// Reads and parses a scene file. A read error is "<path>: cannot read: <strerror>".
Result<Scene> loadScene(const std::string& path);

// The checks of parseScene on a scene made or changed in memory (the viewer's panel): ok, or
// the same one-line error parseScene would give for it written out ("<name>: edits[3].rounding:
// must be <= the smallest half extent ...").
Status validateScene(const Scene& scene, const std::string& name);

// Pretty JSON that parseScene reads back exactly (every double and float bit for bit; -0 kept).
// Keys holding their default value are left out (rotation when it is the identity, scale 1,
// op union, blend 0, color white, box rounding 0, cone top_radius 0).
std::string sceneToJson(const Scene& scene);

}  // namespace bl
