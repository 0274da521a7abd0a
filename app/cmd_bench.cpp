// cmd_bench.cpp — `bricklayer bench SCENE --voxel-sizes a,b,c`: builds a scene at several voxel
// sizes, culled and not culled, several runs each; prints a table shaped like the seed
// project's (bricks, brick-building ms, evaluation ms, culling speed-up) with min and median,
// the evaluation throughput, and the memory of every resource. The atlas stays on the GPU
// (AtlasReadback::Bricks): no run pays for reading it back.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <utility>

#include "app/backend_choice.h"
#include "app/commands.h"
#include "app/cpu_memory.h"
#include "app/min_median.h"
#include "app/scene_input.h"
#include "core/build_error_cause.h"
#include "core/gpu/gpu_backend.h"
#include "core/image_png.h"
#include "core/plural.h"
#include "core/render/camera.h"
#include "core/scene_json.h"
#include "shaders/shared/bl_config.h"

namespace bl::app {

namespace {
using Stat = MinMedian;
Stat stat(std::vector<double> v) {
  return minMedian(std::move(v));
}

using Bytes = std::vector<std::pair<std::string, uint64_t>>;

struct Config {
  double voxel = 0;
  bool cull = true;
  uint64_t bricks = 0;
  double meanEdits = 0;
  uint64_t evaluations = 0;  // edit evaluations: sum of the leaf lists' lengths x 512 samples
  Stat buildMs, evalMs, totalMs;
  std::optional<Stat> leafReadbackMs;  // GPU backends
  Bytes memory, memoryUsed;            // the last run's (BuildReport::memoryBytes / UsedBytes)
  bool rendered = false;
  Stat asMs, traceMs;
  std::string tracePath;
  uint64_t blasBytes = 0, tlasBytes = 0, scratchBytes = 0;
  uint64_t cellBytes = 0;  // the compute path's cell table
};

uint64_t total(const Bytes& b) {
  uint64_t t = 0;
  for (const auto& [name, bytes] : b) t += bytes;
  return t;
}

// Evaluations per second of evaluate_bricks taking `ms`.
double evalRate(uint64_t evaluations, double ms) {
  return ms > 0 ? double(evaluations) / (ms * 1e-3) : 0;
}

// A figure, or null where the backend has none (the keys stay the same on every backend).
template <class T>
nlohmann::ordered_json orNull(bool has, const T& value) {
  return has ? nlohmann::ordered_json(value) : nlohmann::ordered_json();
}

nlohmann::ordered_json rateJson(double perSecond) {
  return {{"per_s", perSecond}, {"t_per_s", perSecond / 1e12}, {"g_per_s", perSecond / 1e9}};
}

nlohmann::ordered_json bytesJson(const Bytes& b) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, bytes] : b) j[name] = bytes;
  return j;
}

// The memory table's columns: resources grouped by the plan's names (core/passes/pass_list.cpp;
// the CPU reference's bricks_and_lists_peak counts as other).
const char* memoryGroup(const std::string& name) {
  if (name == "atlas") return "atlas";
  if (name == "bricks_even" || name == "bricks_odd") return "bricks";
  if (name == "lists_even" || name == "lists_odd") return "lists";
  if (name == "aabbs") return "aabbs";
  return "other";
}
constexpr const char* kMemoryGroups[] = {"atlas", "bricks", "lists", "aabbs", "other"};

uint64_t groupBytes(const Bytes& b, const char* group) {
  uint64_t t = 0;
  for (const auto& [name, bytes] : b)
    if (std::string(memoryGroup(name)) == group) t += bytes;
  return t;
}
}  // namespace

int cmdBench(const Args& args) {
  CommandLine cl(
      "bench", "SCENE.json [options]",
      "Builds the scene at each voxel size, culled and --no-cull, and prints a markdown table:\n"
      "bricks, brick-building time (every pass but evaluate_bricks), evaluation time\n"
      "(evaluate_bricks), their sum, the culling speed-up of evaluation, as min / median over\n"
      "the runs, and the evaluation rate: edit evaluations (leaf bricks' list lengths x 512\n"
      "samples) per second of evaluate_bricks, in T/s (G/s). A second table gives the memory of\n"
      "each resource of the culled build (allocated / holding data). GPU backends report GPU\n"
      "timestamps and keep the atlas on the GPU (nothing but the leaf bricks is read back); the\n"
      "CPU backend reports wall time per pass.");
  const auto& sizes = cl.text("--voxel-sizes", "a,b,..", "voxel sizes (default: the scene's)");
  const auto& runs =
      cl.count("--runs", "N", "runs per configuration after one warm-up (default 5)");
  const bool& skipUncull = cl.flag("--no-uncull", "skip the --no-cull builds");
  const bool& noColor = cl.flag("--no-color", "build distances only (no colour per sample)");
  BackendChoice choice;
  backendOptions(cl, choice);
  const auto& brickBudget =
      cl.count("--brick-budget", "N", "as for build (GPU default: the device's memory)");
  const auto& listBudget =
      cl.count("--list-budget", "N", "as for build (GPU default: the device's memory)");
  EvalKernel evalKernel = EvalKernel::Column;
  evalKernelOption(cl, evalKernel, "as for build: the GPU evaluation kernel timed");
  const auto& renderSize =
      cl.text("--render", "WxH",
              "GPU backends: also time the render step on each culled build at\n"
              "W x H (AS build or compute's cell table + trace, shaded view, the\n"
              "scene's camera or one framing the bricks), same runs");
  const auto& traceName = cl.text(
      "--trace", "P", "with --render: rayquery | pipeline | compute | auto (as for render)");
  const auto& renderOut =
      cl.text("--render-out", "PREFIX",
              "with --render: write each voxel size's image to PREFIX<voxel>.png");
  const bool& noShadows = cl.flag("--no-shadows",
                                  "with --render: primary rays only (no shadow ray), as the seed\n"
                                  "timed");
  const auto& lodSwitch = cl.onOff("--lod",
                                   "on: the builds also evaluate the coarse bricks (timed with\n"
                                   "them) and --render samples them far away (render --lod; the\n"
                                   "compute trace path). Default off");
  const JsonFlags json = jsonOptions(cl,
                                     "one JSON object instead of the tables (keys:\n"
                                     "docs/FORMATS.md, the same on every backend)");
  const auto& jsonOut =
      cl.text("--json-out", "F", "also write that JSON object to F (the tables still print)");
  const auto& pos = cl.positionals("SCENE", "the scene (JSON), or - for stdin");
  if (auto exit = cl.parse(args)) return *exit;
  if (pos.size() != 1) cl.setError("expects exactly one SCENE.json (see --help)");
  std::vector<double> voxels;
  if (!cl.failed() && sizes) {
    std::stringstream ss(*sizes);
    for (std::string item; std::getline(ss, item, ',');) {
      char* end = nullptr;
      double v = std::strtod(item.c_str(), &end);
      std::string error;
      if (item.empty() || *end || !(v > 0)) {
        cl.setError("--voxel-sizes: '" + item + "' is not a positive number");
        break;
      }
      if (voxelSizeError("--voxel-sizes", v, error)) {
        cl.setError(error);
        break;
      }
      voxels.push_back(v);
    }
  }
  if (!cl.failed() && runs && *runs == 0) cl.setError("--runs must be > 0");
  int renderW = 0, renderH = 0;
  if (!cl.failed() && renderSize) {
    char x = 0, rest = 0;
    if (std::sscanf(renderSize->c_str(), "%d%c%d%c", &renderW, &x, &renderH, &rest) != 3 ||
        x != 'x' || renderW < 1 || renderH < 1 || renderW > 16384 || renderH > 16384)
      cl.setError("--render: '" + *renderSize + "' is not WxH (1..16384 each, e.g. 3840x2160)");
  }
  if (!cl.failed() && renderOut && !renderSize) cl.setError("--render-out needs --render WxH");
  if (!cl.failed() && traceName && !renderSize) cl.setError("--trace needs --render WxH");
  const bool lod = lodSwitch.value_or(false);
  if (!cl.failed() && noShadows && !renderSize) cl.setError("--no-shadows needs --render WxH");
  if (cl.failed()) return cl.fail();
  if (jsonOut) {  // fail now, not after the runs
    std::FILE* f = std::fopen(jsonOut->c_str(), "w");
    if (!f) {
      std::fprintf(stderr, "bricklayer bench: cannot write %s\n", jsonOut->c_str());
      return 2;
    }
    std::fclose(f);
  }
  const std::string& path = pos[0];
  auto scene = loadSceneInput(path);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().c_str());
    return 2;
  }
  if (voxels.empty()) voxels.push_back(scene->voxelSize);
  auto backend = makeBackend(choice);
  if (!backend) return failInput("bench", backend.error());
  const uint64_t n = runs ? *runs : 5;
  GpuBackend* gpu = GpuBackend::of(**backend);
  TracePath trace = TracePath::Auto;
  if (traceName) {
    auto t = parseTracePath(*traceName);
    if (!t) return failInput("bench", t.error());
    trace = *t;
  }
  if (lod && renderSize) {  // before any build: the path that samples the coarse bricks
    auto t = lodTracePath(trace);
    if (!t) return failInput("bench", t.error());
    trace = *t;
  }
  if (renderSize && !gpu) {
    std::fprintf(stderr,
                 "bricklayer bench: --render times the GPU render step: use --backend vulkan\n");
    return 2;
  }
  std::vector<Config> configs;
  std::string deviceName;
  const bool tty = isatty(2);
  for (double v : voxels)
    for (bool cull : {true, false}) {
      if (!cull && skipUncull) continue;
      BuildOptions o;
      o.voxelSize = v;
      o.cull = cull;
      o.evalKernel = evalKernel;
      o.color = !noColor;
      o.lod = lod;
      applyBudgets(o, **backend, brickBudget, listBudget);
      if ((*backend)->name() == "cpu")
        if (int refused = refuseOverMemory(path, *scene, o, false, std::nullopt)) return refused;
      Config c;
      c.voxel = v;
      c.cull = cull;
      std::vector<double> buildMs, evalMs, totalMs, leafMs;
      for (uint64_t i = 0; i <= n; ++i) {  // run 0 is the warm-up
        auto out = (*backend)->buildWithReadback(*scene, o, {}, AtlasReadback::Bricks);
        if (!out) {
          if (out.errorKind() == ErrorKind::Machine) return failCommand("bench", out.failure());
          const GivenFlags given{.voxelSize = sizes.has_value(),
                                 .voxelSizeFlag = "--voxel-sizes",
                                 .brickBudget = brickBudget.has_value(),
                                 .listBudget = listBudget.has_value(),
                                 .gpuMemory = choice.gpuMemory != 0};
          std::fprintf(stderr, "%s\n",
                       describeBuildError(path, *scene, o, given, out.error()).c_str());
          return 2;
        }
        deviceName = out->report.device;
        if (renderSize && cull && i == n) {  // the render step over the last culled build
          render::RenderOptions ro;
          ro.width = renderW;
          ro.height = renderH;
          ro.shadows = !noShadows;
          ro.lod = lod;
          ro.camera = scene->camera ? *scene->camera
                                    : render::defaultCamera(out->atlas, renderW, renderH,
                                                            render::kDefaultFovDegrees);
          if (tty)
            std::fprintf(stderr, "\rbench: voxel %g render %dx%d          ", v, renderW, renderH);
          auto img = gpu->render(out->atlas, ro, trace, int(n) + 1);
          if (!img) {
            char at[64];
            std::snprintf(at, sizeof at, "render at voxel %g: ", v);
            return failCommand("bench", img.failure(at));
          }
          std::vector<double> as, tr;
          for (size_t k = 1; k < img->runs.size(); ++k) {  // run 0 is the warm-up
            as.push_back(img->runs[k].asBuildMs);
            tr.push_back(img->runs[k].traceMs);
          }
          c.rendered = true;
          c.asMs = stat(as);
          c.traceMs = stat(tr);
          c.tracePath = tracePathName(img->path);
          c.blasBytes = img->runs.back().accelSizes.blasBytes;
          c.tlasBytes = img->runs.back().accelSizes.tlasBytes;
          c.scratchBytes = img->runs.back().accelSizes.scratchBytes;
          c.cellBytes = img->runs.back().cellBytes;
          if (renderOut) {
            char name[64];
            std::snprintf(name, sizeof name, "%g.png", v);
            const GpuRenderResult& last = img->runs.back();
            if (Status st = writePng(*renderOut + name, last.width, last.height, last.rgba); !st)
              return failInput("bench", st.error());
          }
        }
        c.bricks = out->atlas.brickCount();
        c.meanEdits = out->report.editsPerBrick.mean;
        c.evaluations = out->report.editsPerBrick.total * BL_BRICK_SAMPLE_COUNT;
        c.memory = out->report.memoryBytes;
        c.memoryUsed = out->report.memoryUsedBytes;
        double b = 0, e = 0;
        for (const auto& [pass, ms] : out->report.timingsMs) {
          if (pass == "evaluate_bricks")
            e += ms;
          else if (pass != "upload_edits" && pass != "readback")
            b += ms;
        }
        if (i > 0) {
          buildMs.push_back(b);
          evalMs.push_back(e);
          totalMs.push_back(b + e);
          if (out->report.leafReadback) leafMs.push_back(out->report.leafReadback->ms);
        }
        if (tty)
          std::fprintf(stderr, "\rbench: voxel %g %s run %llu/%llu   ", v,
                       cull ? "cull" : "no-cull", (unsigned long long)i, (unsigned long long)n);
      }
      if (tty) std::fprintf(stderr, "\r%50s\r", "");
      c.buildMs = stat(buildMs);
      c.evalMs = stat(evalMs);
      c.totalMs = stat(totalMs);
      if (!leafMs.empty()) c.leafReadbackMs = stat(leafMs);
      configs.push_back(c);
    }

  if (json || jsonOut) {
    nlohmann::ordered_json j;
    j["scene"] = path;
    j["backend"] = (*backend)->name();
    j["device"] = deviceName;
    j["runs"] = n;
    j["results"] = nlohmann::ordered_json::array();
    j["render"] = nlohmann::ordered_json::array();
    for (const Config& c : configs) {
      nlohmann::ordered_json e = {
          {"voxel_size", c.voxel},
          {"culled", c.cull},
          {"bricks", c.bricks},
          {"edits_per_brick", c.meanEdits},
          {"build_ms_min", c.buildMs.min},
          {"build_ms_median", c.buildMs.median},
          {"eval_ms_min", c.evalMs.min},
          {"eval_ms_median", c.evalMs.median},
          {"total_ms_min", c.totalMs.min},
          {"total_ms_median", c.totalMs.median},
          {"edit_evaluations", c.evaluations},
          {"eval_rate_best", rateJson(evalRate(c.evaluations, c.evalMs.min))},
          {"eval_rate_median", rateJson(evalRate(c.evaluations, c.evalMs.median))}};
      const Stat leaf = c.leafReadbackMs.value_or(Stat{});
      e["leaf_readback_ms_min"] = orNull(c.leafReadbackMs.has_value(), leaf.min);
      e["leaf_readback_ms_median"] = orNull(c.leafReadbackMs.has_value(), leaf.median);
      e["memory_bytes"] = bytesJson(c.memory);
      e["memory_total_bytes"] = total(c.memory);
      const bool used = !c.memoryUsed.empty();
      e["memory_used_bytes"] = orNull(used, bytesJson(c.memoryUsed));
      e["memory_used_total_bytes"] = orNull(used, total(c.memoryUsed));
      j["results"].push_back(e);
    }
    for (const Config& c : configs)
      if (c.rendered)
        j["render"].push_back({{"voxel_size", c.voxel},
                               {"bricks", c.bricks},
                               {"width", renderW},
                               {"height", renderH},
                               {"shadows", !noShadows},
                               {"lod", lod},
                               {"trace_path", c.tracePath},
                               {"as_build_ms_min", c.asMs.min},
                               {"as_build_ms_median", c.asMs.median},
                               {"trace_ms_min", c.traceMs.min},
                               {"trace_ms_median", c.traceMs.median},
                               {"blas_bytes", c.blasBytes},
                               {"tlas_bytes", c.tlasBytes},
                               {"scratch_bytes", c.scratchBytes},
                               {"cell_bytes", c.cellBytes}});
    if (jsonOut) {
      std::FILE* f = std::fopen(jsonOut->c_str(), "w");
      if (!f || std::fprintf(f, "%s\n", json.dump(j).c_str()) < 0 || std::fclose(f) != 0) {
        std::fprintf(stderr, "bricklayer bench: cannot write %s\n", jsonOut->c_str());
        return 2;
      }
    }
    if (json) {
      std::printf("%s\n", json.dump(j).c_str());
      return 0;
    }
  }
  char date[32];
  std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  std::printf(
      "Scene `%s`, %s, backend %s, device %s, %s; %s after a warm-up, "
      "times as min / median ms.\n\n",
      path.c_str(), plural(scene->edits.size(), "edit").c_str(), (*backend)->name().c_str(),
      deviceName.c_str(), date, plural(n, "run").c_str());
  std::printf(
      "| voxel | bricks | edits/brick (cull) | build ms (no cull) | eval ms (no cull) | "
      "build ms (cull) | eval ms (cull) | total ms (cull) | eval speed-up | "
      "eval rate T/s (G/s), cull |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Config& c : configs) {
    if (!c.cull) continue;
    const Config* u = nullptr;
    for (const Config& o : configs)
      if (!o.cull && o.voxel == c.voxel) u = &o;
    char ub[64] = "–", ue[64] = "–", sp[32] = "–";
    if (u) {
      std::snprintf(ub, sizeof ub, "%.3f / %.3f", u->buildMs.min, u->buildMs.median);
      std::snprintf(ue, sizeof ue, "%.3f / %.3f", u->evalMs.min, u->evalMs.median);
      if (c.evalMs.median > 0)
        std::snprintf(sp, sizeof sp, "%.1f×", u->evalMs.median / c.evalMs.median);
    }
    const double rate = evalRate(c.evaluations, c.evalMs.median);
    std::printf(
        "| %g | %llu | %.1f | %s | %s | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %s | %.3g (%.3g) "
        "|\n",
        c.voxel, (unsigned long long)c.bricks, c.meanEdits, ub, ue, c.buildMs.min, c.buildMs.median,
        c.evalMs.min, c.evalMs.median, c.totalMs.min, c.totalMs.median, sp, rate / 1e12,
        rate / 1e9);
  }
  std::printf(
      "\nEval rate: edit evaluations (sum of the leaf bricks' edit lists x 512 samples) per second "
      "of evaluate_bricks, from the median.\n");
  std::printf(
      "\nMemory of the culled build, MB (1e6 bytes) allocated / holding data (bricks and lists: "
      "both ping-pong pools; other: edits, counters, scans, dispatch args):\n\n");
  std::printf("| voxel | bricks |");
  for (const char* g : kMemoryGroups) std::printf(" %s |", g);
  std::printf(" total |\n|---|---|");
  for (size_t g = 0; g <= std::size(kMemoryGroups); ++g) std::printf("---|");
  std::printf("\n");
  auto mb = [](uint64_t bytes) { return double(bytes) / 1e6; };
  for (const Config& c : configs) {
    if (!c.cull) continue;
    std::printf("| %g | %llu |", c.voxel, (unsigned long long)c.bricks);
    for (const char* g : kMemoryGroups) {
      if (c.memoryUsed.empty())
        std::printf(" %.2f |", mb(groupBytes(c.memory, g)));
      else
        std::printf(" %.2f / %.2f |", mb(groupBytes(c.memory, g)), mb(groupBytes(c.memoryUsed, g)));
    }
    if (c.memoryUsed.empty())
      std::printf(" %.2f |\n", mb(total(c.memory)));
    else
      std::printf(" %.2f / %.2f |\n", mb(total(c.memory)), mb(total(c.memoryUsed)));
  }
  if (renderSize) {
    std::printf(
        "\nRender step at %d x %d (shaded, %s; every run rebuilds the BLAS + TLAS, or the compute\n"
        "path's cell table):\n\n",
        renderW, renderH, noShadows ? "primary rays only" : "primary + shadow rays");
    std::printf(
        "| voxel | bricks | trace path | AS / cell build ms | trace ms | BLAS + TLAS or cells MB "
        "|\n"
        "|---|---|---|---|---|---|\n");
    for (const Config& c : configs)
      if (c.rendered)
        std::printf("| %g | %llu | %s | %.3f / %.3f | %.3f / %.3f | %.2f |\n", c.voxel,
                    (unsigned long long)c.bricks, c.tracePath.c_str(), c.asMs.min, c.asMs.median,
                    c.traceMs.min, c.traceMs.median,
                    double(c.blasBytes + c.tlasBytes + c.cellBytes) / 1e6);
  }
  return 0;
}

}  // namespace bl::app
