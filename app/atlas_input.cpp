// atlas_input.cpp — a .brk file read, or a scene built with full readback (atlas_input.h).
#include "app/atlas_input.h"

#include <chrono>

#include "app/cpu_memory.h"
#include "app/scene_input.h"
#include "core/atlas_file.h"

namespace bl::app {

bool isAtlasPath(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".brk") == 0;
}

void exportOptions(CommandLine& cl, ExportArgs& a, const std::string& outWhat,
                   const std::string& outHelp) {
  const auto& out = cl.text("--out", "F", outHelp);
  backendOptions(cl, a.choice);
  const auto& voxelSize =
      voxelSizeOption(cl,
                      "override the scene's voxel_size (scene files only; world units,\n"
                      "in [1e-6, 1e7])");
  const auto& threads = threadsOption(cl);
  const auto& maxMemory = maxMemoryOption(cl);
  const JsonFlags json = jsonOptions(cl, "print one JSON object on stdout instead of the summary");
  const bool& quiet = cl.flag("--quiet", "no progress output");
  const auto& inputs = cl.positionals("INPUT", "SCENE.json (or - for stdin) or F.brk");
  cl.afterParse([&cl, &a, &out, &voxelSize, &threads, &maxMemory, json, &quiet, &inputs, outWhat] {
    a.voxelSize = voxelSize;
    a.threads = threads;
    a.maxMemory = maxMemory;
    a.json = json.json;
    a.pretty = json.pretty;
    a.quiet = quiet;
    if (!cl.failed() && inputs.size() != 1)
      cl.setError("expected one SCENE.json or F.brk, got " + std::to_string(inputs.size()) +
                  " (see bricklayer " + cl.command() + " --help)");
    if (!cl.failed() && !out) cl.setError("--out " + outWhat + " is required");
    if (cl.failed()) return;
    a.input = inputs[0];
    a.out = *out;
  });
}

Result<AtlasInput> loadAtlasInput(const std::string& input, const BackendChoice& choice,
                                  std::optional<double> voxelSize, std::optional<uint64_t> threads,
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
    auto scene = loadSceneInput(input);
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
