// cmd_build.cpp — `bricklayer build SCENE`: construct the brick atlas on a backend, print a
// summary (or --json), optionally write the .brk file.
#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/backend_choice.h"
#include "app/build_summary.h"
#include "app/commands.h"
#include "app/cpu_memory.h"
#include "app/out_path.h"
#include "app/scene_input.h"
#include "core/atlas_file.h"
#include "core/build_error_cause.h"
#include "core/plural.h"
#include "core/scene_json.h"

namespace bl::app {

int cmdBuild(const Args& args) {
  CommandLine cl(
      "build", "SCENE.json [options]",
      "Constructs the sparse SDF brick atlas of a scene and prints a summary. A GPU build\n"
      "reads the atlas back to the CPU; the summary gives its time and rate (--json:\n"
      "readback_ms, readback_gb_per_s). SCENE.json may be - (standard input).");
  BackendChoice choice;
  backendOptions(cl, choice);
  BuildOptions options;
  const auto& voxel =
      voxelSizeOption(cl, "override the scene's voxel_size (world units, in [1e-6, 1e7])");
  const bool& noCull = cl.flag("--no-cull",
                               "every brick evaluates every edit (the reference for\n"
                               "culling)");
  const bool& noColor = cl.flag("--no-color",
                                "store distances only (no RGBA8 colour per sample;\n"
                                "a version-1 .brk)");
  const auto& lod =
      cl.onOff("--lod",
               "on: also evaluate a coarse brick (samples 4 voxels apart) for every\n"
               "brick of the level above the leaves; reported only (coarse_bricks,\n"
               "coarse_memory_bytes): .brk files store no coarse bricks (default off)");
  const auto& out = cl.text("--out", "F.brk",
                            "write the atlas (format: docs/FORMATS.md); - writes it to stdout\n"
                            "(the summary then goes to stderr)");
  const JsonFlags json = jsonOptions(cl, "print one JSON object on stdout instead of the summary");
  const auto& band =
      cl.number("--band", "V", "stored distance band in voxels (default 4, at most 6)");
  const auto& bits = cl.count("--bits", "8|16", "quantization of stored samples (default 8)");
  const auto& brickBudget =
      cl.count("--brick-budget", "N",
               "most bricks in any level (default: cpu 1048576; GPU backends: as\n"
               "many as the device's memory holds)");
  const auto& listBudget =
      cl.count("--list-budget", "N",
               "most edit-list entries in any level (default: cpu 268435456; GPU\n"
               "backends: as many as the device's memory holds)");
  const auto& maxMemory = maxMemoryOption(cl);
  const auto& threads = threadsOption(cl);
  evalKernelOption(cl, options.evalKernel,
                   "GPU evaluation kernel: column (default), column-shared, half-shared,\n"
                   "sample-shared (same bytes; for measuring which is fastest)");
  const bool& quiet = cl.flag("--quiet", "no progress output");
  const auto& pos = cl.positionals("SCENE", "the scene (JSON, docs/FORMATS.md), or - for stdin");
  if (auto exit = cl.parse(args)) return *exit;
  options.cull = !noCull;
  options.color = !noColor;
  options.lod = lod.value_or(false);
  if (pos.size() != 1) cl.setError("expects exactly one SCENE.json (see --help)");
  if (!cl.failed() && band && !(*band > 0 && *band <= 6))
    cl.setError("--band must be in (0, 6] voxels");
  if (!cl.failed() && bits && *bits != 8 && *bits != 16) cl.setError("--bits must be 8 or 16");
  if (!cl.failed() && brickBudget && *brickBudget == 0) cl.setError("--brick-budget must be > 0");
  if (!cl.failed() && listBudget && *listBudget == 0) cl.setError("--list-budget must be > 0");
  if (!cl.failed() && out && *out != "-")
    if (std::string e = outPathError("--out", *out, {".brk"}); !e.empty()) cl.setError(e);
  const bool toStdout = out && *out == "-";
  if (!cl.failed() && toStdout && json)
    cl.setError("--out - and --json both write stdout: give one (or --out F.brk)");
  if (!cl.failed() && toStdout && isatty(1))
    cl.setError("--out -: stdout is a terminal; pipe it (| bricklayer info -) or redirect it");
  if (cl.failed()) return cl.fail();
  if (voxel) options.voxelSize = *voxel;
  if (band) options.bandVoxels = *band;
  if (bits) options.quantBits = uint32_t(*bits);
  if (threads) options.threads = unsigned(*threads);

  const std::string& path = pos[0];
  const std::string shown = path == "-" ? "stdin" : path;  // the summary's and --json's name
  auto scene = loadSceneInput(path);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().c_str());
    return 2;
  }
  auto backend = makeBackend(choice);
  if (!backend) return failInput("build", backend.error());
  applyBudgets(options, **backend, brickBudget, listBudget);
  if ((*backend)->name() == "cpu")
    if (int refused = refuseOverMemory(path, *scene, options, out.has_value(), maxMemory))
      return refused;
  bool progress = !quiet && isatty(2);
  ProgressFn onLevel;
  if (progress)
    onLevel = [](uint32_t level, uint32_t leaf, uint64_t bricks) {
      std::fprintf(stderr, "\rbuilding: level %u/%u, %s   ", level, leaf,
                   plural(bricks, "brick").c_str());
      std::fflush(stderr);
    };
  auto built = (*backend)->build(*scene, options, onLevel);
  if (progress) std::fprintf(stderr, "\r%60s\r", "");
  if (!built) {
    if (built.errorKind() == ErrorKind::Machine) return failCommand("build", built.failure());
    const GivenFlags given{.voxelSize = voxel.has_value(),
                           .brickBudget = brickBudget.has_value(),
                           .listBudget = listBudget.has_value(),
                           .gpuMemory = choice.gpuMemory != 0};
    std::fprintf(stderr, "%s\n",
                 describeBuildError(path, *scene, options, given, built.error()).c_str());
    return 2;
  }
  if (out) {
    Status w = toStdout ? writeStdout(encodeAtlas(built->atlas)) : writeAtlas(*out, built->atlas);
    if (!w) return failInput("build", w.error());
  }
  if (json)
    std::printf("%s\n", json.dump(buildReportJson(*built, shown)).c_str());
  else
    std::fputs(buildSummaryText(*built, shown,
                                !out       ? ""
                                : toStdout ? "stdout"
                                           : *out)
                   .c_str(),
               toStdout ? stderr : stdout);
  if (!out && !json) {
    std::fflush(stdout);  // after the summary, when both go to one pipe
    std::fputs("bricklayer build: no --out F.brk given: nothing was written\n", stderr);
  }
  return 0;
}

}  // namespace bl::app
