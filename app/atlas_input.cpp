// atlas_input.cpp — a .brk file read, or a scene built with full readback (atlas_input.h).
#include "app/atlas_input.h"

#include <chrono>

#include "app/cpu_memory.h"
#include "core/atlas_file.h"
#include "core/scene_json.h"

namespace bl::app {

bool isAtlasPath(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".brk") == 0;
}

ExportArgs readExportArgs(ArgReader& r, const std::string& command, const std::string& outWhat) {
  ExportArgs a;
  a.choice = readBackendChoice(r, /*allowD3d12=*/true);
  a.json = r.flag("--json");
  a.quiet = r.flag("--quiet");
  const auto out = r.value("--out");
  a.voxelSize = readVoxelSize(r);
  a.threads = readThreads(r);
  a.maxMemory = readMaxMemory(r);
  const auto inputs = r.positionals();
  if (!r.failed() && inputs.size() != 1)
    r.setError("expected one SCENE.json or F.brk, got " + std::to_string(inputs.size()) +
               " (see bricklayer " + command + " --help)");
  if (!r.failed() && !out) r.setError("--out " + outWhat + " is required");
  if (r.failed()) return a;
  a.input = inputs[0];
  a.out = *out;
  a.ok = true;
  return a;
}

Result<AtlasInput> loadAtlasInput(const std::string& input, const BackendChoice& choice,
                                  std::optional<double> voxelSize,
                                  std::optional<uint64_t> threads,
                                  std::optional<uint64_t> maxMemory, bool mesh) {
  auto t0 = std::chrono::steady_clock::now();
  AtlasInput in;
  if (isAtlasPath(input)) {
    if (voxelSize)
      return Error{"--voxel-size applies to scene files only (" + input + " is an atlas)"};
    auto a = readAtlas(input);
    if (!a) return a.failure();
    in.atlas = std::move(*a);
    in.backend = "file";
  } else {
    auto scene = loadScene(input);
    if (!scene) return scene.failure();
    auto backend = makeBackend(choice);
    if (!backend) return backend.failure();
    BuildOptions options;
    if (voxelSize) options.voxelSize = *voxelSize;
    if (threads) options.threads = unsigned(*threads);
    options.mesh = mesh;
    applyBudgets(options, **backend, std::nullopt, std::nullopt);
    if ((*backend)->name() == "cpu")
      if (Status fits = checkOverMemory(input, *scene, options, false, maxMemory); !fits)
        return fits.failure();
    auto built = (*backend)->buildWithReadback(
        *scene, options, {}, mesh ? AtlasReadback::Bricks : AtlasReadback::Samples);
    if (!built) return built.failure(input + ": ");
    in.backend = built->report.backend;
    in.atlas = std::move(built->atlas);
    in.hasMesh = mesh;
    in.mesh = std::move(built->mesh);
    in.timingsMs = built->report.timingsMs;
  }
  in.loadMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return in;
}

}  // namespace bl::app
