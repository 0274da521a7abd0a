// cmd_build.cpp — `bricklayer build SCENE`: construct the brick atlas on a backend, print a
// summary (or --json), optionally write the .brk file.
#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/backend_choice.h"
#include "app/build_summary.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "app/cpu_memory.h"
#include "core/atlas_file.h"
#include "core/build_error_cause.h"
#include "core/scene_json.h"

namespace bl::app {

namespace {
const char* kHelp =
    "usage: bricklayer build SCENE.json [options]\n"
    "\n"
    "Constructs the sparse SDF brick atlas of a scene and prints a summary. A GPU build reads\n"
    "the atlas back to the CPU; the summary gives its time and rate (--json: readback_ms,\n"
    "readback_gb_per_s).\n"
    "\n"
    "options:\n"
    "  --backend B        cpu | vulkan | d3d12 | auto (default auto: vulkan if a device exists,\n"
    "                     else d3d12 where built (Windows) and an adapter exists, else cpu)\n"
    "  --device N         Vulkan device index (see 'bricklayer devices'); d3d12: DXGI adapter\n"
    "                     index, or 'warp' (default: the adapter with the most video memory)\n"
    "  --validation       enable the Vulkan validation layer / the D3D12 debug layer with\n"
    "                     GPU-based validation\n"
    "  --voxel-size V     override the scene's voxel_size (world units, in [1e-6, 1e7])\n"
    "  --no-cull          every brick evaluates every edit (the reference for culling)\n"
    "  --no-color         store distances only (no RGBA8 colour per sample; a version-1 .brk)\n"
    "  --out F.brk        write the atlas (format: docs/FORMATS.md)\n"
    "  --json             print one JSON object on stdout instead of the summary\n"
    "  --band V           stored distance band in voxels (default 4, at most 6)\n"
    "  --bits 8|16        quantization of stored samples (default 8)\n"
    "  --brick-budget N   most bricks in any level (default: cpu 1048576; GPU backends: as\n"
    "                     many as the device's memory holds)\n"
    "  --list-budget N    most edit-list entries in any level (default: cpu 268435456; GPU\n"
    "                     backends: as many as the device's memory holds)\n"
    "  --gpu-memory N     GPU backends: the most device memory (bytes) the build may take\n"
    "                     (default: what the device reports free); a build that needs more\n"
    "                     fails with one line naming both figures (exit 2)\n"
    "  --max-memory N     CPU backend: the most memory (bytes) the build may take (default: what\n"
    "                     the machine has free, and ulimit / cgroup limits); a build whose\n"
    "                     estimate (budgets, atlas) is larger is refused before it starts with\n"
    "                     one line naming both figures and budgets that fit (exit 2; exit 3\n"
    "                     when the machine's own memory is what it exceeds)\n"
    "  --threads N        CPU threads, 1..1024 (default: all cores)\n"
    "  --eval-kernel K    GPU evaluation kernel: column (default), column-shared, half-shared,\n"
    "                     sample-shared (same bytes; for measuring which is fastest)\n"
    "  --quiet            no progress output\n";
}  // namespace

int cmdBuild(const Args& args) {
  ArgReader r("build", args);
  if (r.flag("--help") || r.flag("-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  BackendChoice choice = readBackendChoice(r, /*allowD3d12=*/true);
  BuildOptions options;
  bool json = r.flag("--json");
  bool quiet = r.flag("--quiet");
  options.cull = !r.flag("--no-cull");
  options.color = !r.flag("--no-color");
  auto out = r.value("--out");
  auto voxel = readVoxelSize(r);
  auto band = r.number("--band");
  auto bits = r.count("--bits");
  auto brickBudget = r.count("--brick-budget");
  auto listBudget = r.count("--list-budget");
  auto threads = readThreads(r);
  auto maxMemory = readMaxMemory(r);
  readEvalKernel(r, options.evalKernel);
  auto pos = r.positionals();
  if (!r.failed() && pos.size() != 1) r.setError("expects exactly one SCENE.json (see --help)");
  if (!r.failed() && band && !(*band > 0 && *band <= 6))
    r.setError("--band must be in (0, 6] voxels");
  if (!r.failed() && bits && *bits != 8 && *bits != 16) r.setError("--bits must be 8 or 16");
  if (!r.failed() && brickBudget && *brickBudget == 0) r.setError("--brick-budget must be > 0");
  if (!r.failed() && listBudget && *listBudget == 0) r.setError("--list-budget must be > 0");
  if (r.failed()) return r.fail();
  if (voxel) options.voxelSize = *voxel;
  if (band) options.bandVoxels = *band;
  if (bits) options.quantBits = uint32_t(*bits);
  if (threads) options.threads = *threads;

  const std::string& path = pos[0];
  auto scene = loadScene(path);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().c_str());
    return 2;
  }
  auto backend = makeBackend(choice);
  if (!backend) {
    std::fprintf(stderr, "bricklayer build: %s\n", backend.error().c_str());
    return 2;
  }
  applyBudgets(options, **backend, brickBudget, listBudget);
  if ((*backend)->name() == "cpu")
    if (int refused = refuseOverMemory(path, *scene, options, out.has_value(), maxMemory))
      return refused;
  bool progress = !quiet && isatty(2);
  ProgressFn onLevel;
  if (progress)
    onLevel = [](uint32_t level, uint32_t leaf, uint64_t bricks) {
      std::fprintf(stderr, "\rbuilding: level %u/%u, %llu bricks   ", level, leaf,
                   (unsigned long long)bricks);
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
    Status w = writeAtlas(*out, built->atlas);
    if (!w) {
      std::fprintf(stderr, "bricklayer build: %s\n", w.error().c_str());
      return 2;
    }
  }
  if (json)
    std::printf("%s\n", buildReportJson(*built, path).c_str());
  else
    std::fputs(buildSummaryText(*built, path, out ? *out : "").c_str(), stdout);
  return 0;
}

}  // namespace bl::app
