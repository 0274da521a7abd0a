// atlas_input.h — the atlas of a command's input: a .brk file read, or a SCENE.json built on the
// chosen backend with every sample read back (`mesh`, `vdb`).
#pragma once
#include <optional>
#include <string>

#include "app/backend_choice.h"
#include "app/cli.h"
#include "core/atlas.h"
#include "core/mesh/mesh.h"

namespace bl::app {

struct AtlasInput {
  BrickAtlas atlas;
  std::string backend;  // "file" for a .brk input, else the backend that built it
  double loadMs = 0;    // reading or building
  // A scene built with `mesh`: the mesh passes' output, made by that backend (the atlas then
  // holds the leaf coordinates but, from a GPU, no samples).
  bool hasMesh = false;
  mesh::MeshSoup mesh;
  std::vector<std::pair<std::string, double>> timingsMs;  // the build's, per pass (none: file)
};

bool isAtlasPath(const std::string& path);  // ends in .brk

// The options `mesh` and `vdb` share, declared on `cl`: one SCENE.json|F.brk, --out (required;
// `outWhat` names it in the error, e.g. "F.vdb"), --backend/--device/--validation/--gpu-memory,
// --voxel-size, --threads, --max-memory, --json, --quiet. Filled in by cl.parse().
struct ExportArgs {
  BackendChoice choice;
  std::string input, out;
  std::optional<double> voxelSize;
  std::optional<uint64_t> threads;
  std::optional<uint64_t> maxMemory;  // --max-memory: a CPU build's limit (app/cpu_memory.h)
  bool json = false, pretty = false, quiet = false;
};
void exportOptions(CommandLine& cl, ExportArgs& a, const std::string& outWhat,
                   const std::string& outHelp);

// Errors are the user's one line: "<file>: <reason>" or "--voxel-size applies ...". A CPU
// build first checks its memory estimate against the machine and `maxMemory` (as `build` does,
// app/cpu_memory.h): over it, the refusal, of kind Machine when the machine's memory binds.
// With `mesh` a scene is built with the mesh passes (BuildOptions::mesh) instead of reading
// every sample back.
Result<AtlasInput> loadAtlasInput(const std::string& input, const BackendChoice& choice,
                                  std::optional<double> voxelSize, std::optional<uint64_t> threads,
                                  std::optional<uint64_t> maxMemory = std::nullopt,
                                  bool mesh = false);

}  // namespace bl::app
