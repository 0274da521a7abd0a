// cmd_render.cpp — `bricklayer render SCENE.json|F.brk --out F.png`: sphere-traces the brick
// atlas and writes a PNG. --backend cpu: the scene is built with the CPU reference
// construction and traced by core/render; a .brk is rendered as stored. A GPU backend (auto,
// the default, takes one that can trace): the scene is built on the GPU, or a .brk uploaded
// (GpuBackend::load), and traced there by the render step (core/render/render_step.h) on
// ray queries, the ray-tracing pipeline or compute.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "app/atlas_input.h"
#include "app/backend_choice.h"
#include "app/cpu_memory.h"
#include "app/min_median.h"
#include "app/out_path.h"
#include "app/scene_input.h"
#include "commands.h"
#include "core/atlas_file.h"
#include "core/gpu/gpu_backend.h"
#include "core/image_png.h"
#include "core/ms_since.h"
#include "core/plural.h"
#include "core/reference/reference.h"
#include "core/render/camera.h"
#include "core/render/legend.h"
#include "core/render/render_image.h"
#include "core/scene_json.h"

namespace bl::app {
namespace {
constexpr uint64_t kMaxImageSide = 16384;

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// What `render --json` prints, the same keys on every backend (docs/FORMATS.md, "render
// --json"): a key a backend has no figure for is null.
struct RenderJson {
  std::string backend, device, tracePath;
  int width = 0, height = 0;
  uint64_t hitPixels = 0, rays = 0;
  double raysPerSecond = 0;
  int runs = 1;
  MinMedian asBuildMs, traceMs;  // the CPU's "AS build" is its tracer's brick index
  double wallMs = 0;
  std::optional<double> buildMs, readMs;  // a scene built, or a .brk read
  bool gpuBytes = false;                  // the four sizes below are the GPU's
  uint64_t blasBytes = 0, tlasBytes = 0, scratchBytes = 0, cellBytes = 0;
};

std::string cpuDeviceName(unsigned threads) {
  return "cpu: " +
         plural(threads ? threads : std::max(1u, std::thread::hardware_concurrency()), "thread");
}

nlohmann::ordered_json orNull(std::optional<double> v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

nlohmann::ordered_json renderJson(const RenderJson& r, const std::string& input,
                                  const std::string& out, const BrickAtlas& atlas,
                                  const render::RenderOptions& ro) {
  nlohmann::ordered_json j;
  j["input"] = input;
  j["out"] = out;
  j["backend"] = r.backend;
  j["device"] = r.device;
  j["trace_path"] = r.tracePath;
  j["view"] = render::viewName(ro.view);
  j["lod"] = ro.lod;
  j["width"] = r.width;
  j["height"] = r.height;
  j["bricks"] = atlas.brickCount();
  j["hit_pixels"] = r.hitPixels;
  j["hit_fraction"] = double(r.hitPixels) / (double(r.width) * double(r.height));
  j["rays"] = r.rays;
  j["rays_per_s"] = r.raysPerSecond;
  j["runs"] = r.runs;
  j["as_build_ms"] = r.asBuildMs.median;
  j["as_build_ms_min"] = r.asBuildMs.min;
  j["trace_ms"] = r.traceMs.median;
  j["trace_ms_min"] = r.traceMs.min;
  j["wall_ms"] = r.wallMs;
  j["build_ms"] = orNull(r.buildMs);
  j["read_ms"] = orNull(r.readMs);
  auto bytes = [&](uint64_t b) { return r.gpuBytes ? nlohmann::ordered_json(b) : nullptr; };
  j["blas_bytes"] = bytes(r.blasBytes);
  j["tlas_bytes"] = bytes(r.tlasBytes);
  j["scratch_bytes"] = bytes(r.scratchBytes);
  j["cell_bytes"] = bytes(r.cellBytes);
  j["camera"] = {
      {"eye", ro.camera.eye}, {"target", ro.camera.target}, {"fov", ro.camera.fovDegrees}};
  return j;
}

// The image as a PNG, with the heatmap's colour key drawn in (core/render/legend.h) if asked.
Status writeImage(const std::string& out, int width, int height, const std::vector<uint8_t>& rgba,
                  render::View view, bool legend) {
  if (!legend) return writePng(out, width, height, rgba);
  std::vector<uint8_t> keyed = rgba;
  render::drawHeatmapLegend({width, height, keyed.data()}, *render::heatmapLegend(view));
  return writePng(out, width, height, keyed);
}

// The render step (ray queries, the ray-tracing pipeline or compute: `trace`) over the GPU
// backend's last build (`atlas`: its header and leaf coordinates; the samples stayed on the GPU),
// on any API. With runs > 0: one warm-up, then `runs` timed renders (each rebuilds the
// acceleration structures); times are min / median of those.
int renderOnGpu(GpuBackend& backend, const BrickAtlas& atlas, const render::RenderOptions& ro,
                const std::string& input, const std::string& out, const JsonFlags& json,
                std::optional<double> buildMs, std::optional<double> readMs, TracePath trace,
                int runs, bool legend) {
  auto t0 = std::chrono::steady_clock::now();
  auto rendered = backend.render(atlas, ro, trace, runs > 0 ? runs + 1 : 1);
  if (!rendered) return failCommand("render", rendered.failure());
  const double wallMs = msSince(t0) / double(rendered->runs.size());
  const GpuRenderResult& img = rendered->runs.back();
  const char* pathName = tracePathName(rendered->path);
  const std::string device = backend.deviceName();
  // What is built before the trace: acceleration structures, or the compute path's cell table.
  const bool compute = rendered->path == TracePath::Compute;
  const std::string structure = compute ? "cell table" : "AS build";
  if (Status s = writeImage(out, img.width, img.height, img.rgba, ro.view, legend); !s)
    return failInput("render", s.error());

  std::vector<double> asMs, traceMsRuns;
  for (size_t i = runs > 0 ? 1 : 0; i < rendered->runs.size(); ++i) {
    asMs.push_back(rendered->runs[i].asBuildMs);
    traceMsRuns.push_back(rendered->runs[i].traceMs);
  }
  const MinMedian as = minMedian(asMs), tr = minMedian(traceMsRuns);
  const double pixels = double(img.width) * double(img.height);
  const double traceMs = tr.median > 0 ? tr.median : wallMs;
  const double raysPerSecond = traceMs > 0 ? double(img.rays) / (traceMs / 1000) : 0;
  if (json) {
    RenderJson r{.backend = backend.name(),
                 .device = device,
                 .tracePath = pathName,
                 .width = img.width,
                 .height = img.height,
                 .hitPixels = img.hitPixels,
                 .rays = img.rays,
                 .raysPerSecond = raysPerSecond,
                 .runs = runs > 0 ? runs : 1,
                 .asBuildMs = as,
                 .traceMs = tr,
                 .wallMs = wallMs,
                 .buildMs = buildMs,
                 .readMs = readMs,
                 .gpuBytes = true,
                 .blasBytes = img.accelSizes.blasBytes,
                 .tlasBytes = img.accelSizes.tlasBytes,
                 .scratchBytes = img.accelSizes.scratchBytes,
                 .cellBytes = img.cellBytes};
    std::printf("%s\n", json.dump(renderJson(r, input, out, atlas, ro)).c_str());
    return 0;
  }
  std::string times =
      structure + " " + fixed(as.median, 2) + " ms, trace " + fixed(tr.median, 2) + " ms";
  if (compute) times += ", cell table " + fixed(double(img.cellBytes) / 1048576.0, 2) + " MiB";
  if (runs > 0)
    times = structure + " " + fixed(as.min, 2) + " / " + fixed(as.median, 2) + " ms, trace " +
            fixed(tr.min, 2) + " / " + fixed(tr.median, 2) + " ms (min / median of " +
            plural(runs, "run") + ")";
  std::printf(
      "%s: %dx%d %s (%s %s%s, %s), %s, %s (%.1f%%), %s, "
      "%.2f Mrays/s, %s %d ms\n",
      out.c_str(), img.width, img.height, render::viewName(ro.view), backend.name().c_str(),
      pathName, ro.lod ? " + LOD" : "", device.c_str(), plural(atlas.brickCount(), "brick").c_str(),
      plural(img.hitPixels, "hit pixel").c_str(), 100.0 * double(img.hitPixels) / pixels,
      times.c_str(), raysPerSecond / 1e6, buildMs ? "build" : "read + upload",
      int(buildMs.value_or(readMs.value_or(0)) + 0.5));
  return 0;
}
}  // namespace

int cmdRender(const Args& args) {
  CommandLine cl(
      "render", "SCENE.json|F.brk --out F.png [options]",
      "Sphere-traces the sparse distance field and writes a PNG. A scene file (or - for\n"
      "standard input) is built first, on the chosen backend; a .brk atlas is rendered\n"
      "as stored (on a GPU backend: uploaded to the device first).");
  const auto& out = cl.text("--out", "F.png", "output image (required; PNG)");
  const auto& width = cl.count("--width", "W", "image width in pixels (default 960)");
  const auto& height = cl.count("--height", "H", "image height in pixels (default 540)");
  const auto& eye = cl.vec3("--eye",
                            "camera position (default: the scene's camera, else a\n"
                            "view that frames the atlas's bricks)");
  const auto& target = cl.vec3("--target", "point looked at (default: as --eye)");
  const auto& fov = cl.number("--fov", "deg",
                              "vertical field of view, 0 < deg < 180 (default: the scene's,\n"
                              "else 45)");
  const auto& viewName =
      cl.text("--view", "V",
              "shaded | normals | depth | steps | bricks | edits | albedo | level\n"
              "(default shaded: the stored colours, lit; albedo: unlit)\n"
              "level: blue where a leaf brick was sampled, orange a coarse one (--lod)\n"
              "edits: how many edits the hit brick evaluates, 0 black .. 64+ white\n"
              "steps: sphere-trace samples per pixel, 0 black .. 48+ white;\n"
              "bricks: a colour per brick, dark lines where brick faces cross");
  const auto& voxelSize =
      voxelSizeOption(cl, "build the scene at this voxel size (scene files only)");
  const bool& noShadows = cl.flag("--no-shadows", "shaded view without the shadow ray");
  const auto& lodSwitch =
      cl.onOff("--lod",
               "on: the build also evaluates a coarse brick per brick of the level\n"
               "above the leaves, and a ray samples it instead of the leaves where\n"
               "its pixel is at least a coarse voxel (4 voxels) wide: fewer steps\n"
               "far away. Scene files, the compute trace path and the CPU only\n"
               "(default off: the leaves everywhere)");
  const bool& legend = cl.flag("--legend",
                               "steps and edits views: draw the colour key (bottom left;\n"
                               "docs/VIEWER.md has the ramp)");
  const auto& threads = threadsOption(cl, "worker threads, 1..1024 (default: all cores)");
  BackendChoice choice;
  backendOptions(cl, choice);
  const auto& traceName =
      cl.text("--trace", "P",
              "rayquery | pipeline | compute | auto; GPU backends only. rayquery\n"
              "(VK_KHR_ray_query; D3D12: DXR 1.1) and pipeline (Vulkan:\n"
              "VK_KHR_ray_tracing_pipeline) trace the brick boxes' acceleration\n"
              "structure; compute needs only compute shaders (Vulkan 1.2; D3D12:\n"
              "shader model 6.5): a DDA over a cell table built on the GPU from the\n"
              "leaf bricks. auto (default): compute on a CPU device (lavapipe,\n"
              "WARP), else ray queries if the device has them, else the pipeline\n"
              "(Vulkan), else compute");
  const auto& runs =
      cl.count("--runs", "N",
               "GPU backends: one warm-up render, then N timed renders (each rebuilds\n"
               "the acceleration structures); reports min / median GPU times");
  const JsonFlags json = jsonOptions(cl,
                                     "print one JSON object (keys: docs/FORMATS.md, the same on\n"
                                     "every backend)");
  const auto& inputs = cl.positionals("INPUT", "SCENE.json (or - for stdin) or F.brk");
  cl.footer(
      "exit status: 0 success, 2 error (bad arguments, unreadable scene or atlas, cannot\n"
      "write), 3 the machine cannot (its memory, a GPU that stopped)\n");
  if (auto exit = cl.parse(args)) return *exit;

  if (inputs.size() != 1)
    cl.setError("expected one SCENE.json or F.brk, got " + std::to_string(inputs.size()) +
                " (see bricklayer render --help)");
  else if (!out)
    cl.setError("--out F.png is required");
  else if (std::string e = outPathError("--out", *out, {".png"}); !e.empty())
    cl.setError(e);
  if (width && (*width < 1 || *width > kMaxImageSide))
    cl.setError("--width must be 1.." + std::to_string(kMaxImageSide));
  if (height && (*height < 1 || *height > kMaxImageSide))
    cl.setError("--height must be 1.." + std::to_string(kMaxImageSide));
  if (fov && !(*fov > 0 && *fov < 180)) cl.setError("--fov must be between 0 and 180 degrees");
  std::optional<render::View> view = render::View::Shaded;
  if (viewName) {
    view = render::viewFromName(*viewName);
    if (!view)
      cl.setError("--view must be one of " + std::string(render::viewNames()) + " (got '" +
                  *viewName + "')");
  }
  if (legend && view && !render::heatmapLegend(*view))
    cl.setError("--legend draws the key of a heatmap: use it with --view steps or edits");
  if (cl.failed()) return cl.fail();
  const std::string& input = inputs[0];
  const bool isAtlas = isAtlasPath(input);
  if (isAtlas && view == render::View::Edits)
    return failInput(
        "render",
        "--view edits needs a SCENE.json: a .brk file does not store per-brick edit counts");
  const bool lod = lodSwitch.value_or(false);
  if (isAtlas && lod)
    return failInput("render",
                     "--lod on needs a SCENE.json: a .brk file does not store the coarse bricks");
  if (isAtlas && voxelSize)
    return failInput("render",
                     "--voxel-size applies to scene files only (" + input + " is an atlas)");
  if (runs && (*runs < 1 || *runs > 1000)) return failInput("render", "--runs must be 1..1000");
  if (runs && choice.name == "cpu")
    return failInput("render", "--runs times the GPU render step: use it with --backend vulkan");
  if (traceName && choice.name == "cpu")
    return failInput("render",
                     "--trace chooses the GPU trace path: use it with --backend vulkan or auto");
  TracePath trace = TracePath::Auto;
  if (traceName) {
    auto t = parseTracePath(*traceName);
    if (!t) return failInput("render", t.error());
    trace = *t;
  }
  if (lod) {  // the one LOD path
    auto t = lodTracePath(trace);
    if (!t) return failInput("render", t.error());
    trace = *t;
  }
  // The GPU path: a GPU backend whose device can trace on `trace` (auto falls back to the CPU).
  std::unique_ptr<ConstructionBackend> gpuOwner;
  GpuBackend* gpu = nullptr;
  if (choice.name != "cpu") {
    auto b = makeBackend(choice);
    if (!b) return failInput("render", b.error());
    if (GpuBackend* g = GpuBackend::of(**b)) {
      if (auto path = g->chooseTracePath(trace)) {
        gpu = g;
        gpuOwner = std::move(*b);
      } else if (choice.name != "auto") {
        return failInput("render", path.error() + " (use --backend cpu)");
      }
    }
  }
  if (runs && !gpu)
    return failInput(
        "render", "--runs times the GPU render step, and no GPU device that can trace was found");

  // The atlas: read, or built from the scene.
  auto t0 = std::chrono::steady_clock::now();
  BrickAtlas atlas;
  std::optional<Camera> sceneCamera;
  double buildMs = 0;
  if (isAtlas) {
    auto a = readAtlas(input);
    if (!a) return failInput("render", a.error());
    atlas = std::move(*a);
    if (gpu)  // the samples onto the device, as a build there would have left them
      if (auto s = gpu->load(atlas); !s) return failCommand("render", s.failure(input + ": "));
  } else {
    auto scene = loadSceneInput(input);
    if (!scene) return failInput("render", scene.error());
    sceneCamera = scene->camera;
    BuildOptions options;
    if (voxelSize) options.voxelSize = *voxelSize;
    if (threads) options.threads = *threads;
    options.lod = lod;
    // A GPU build keeps its samples on the GPU, where the render step reads them: only the
    // leaf bricks come back (the atlas's coordinates frame the default camera).
    if (gpu) applyBudgets(options, *gpu, std::nullopt, std::nullopt);
    if (!gpu)
      if (int refused = refuseOverMemory(input, *scene, options, false, std::nullopt))
        return refused;
    auto built = gpu ? gpu->buildWithReadback(*scene, options, {}, AtlasReadback::Bricks)
                     : reference::construct(*scene, options);
    if (!built) return failCommand("render", built.failure(input + ": "));
    atlas = std::move(built->atlas);
    buildMs = msSince(t0);
  }
  const double loadMs = msSince(t0);

  render::RenderOptions ro;
  ro.width = width ? int(*width) : 960;
  ro.height = height ? int(*height) : 540;
  ro.view = *view;
  ro.shadows = !noShadows;
  ro.lod = lod;
  if (threads) ro.threads = *threads;
  // Without a scene camera the view frames the atlas, at the requested fov.
  ro.camera = sceneCamera ? *sceneCamera
                          : render::defaultCamera(atlas, ro.width, ro.height,
                                                  fov ? *fov : render::kDefaultFovDegrees);
  if (eye) ro.camera.eye = *eye;
  if (target) ro.camera.target = *target;
  if (fov) ro.camera.fovDegrees = *fov;
  if (ro.camera.eye == ro.camera.target)
    return failInput("render", "--eye and --target must differ");
  if (gpu)
    return renderOnGpu(*gpu, atlas, ro, input, *out, json,
                       isAtlas ? std::optional<double>() : buildMs,
                       isAtlas ? std::optional<double>(loadMs) : std::nullopt, trace,
                       runs ? int(*runs) : 0, legend);

  const bool tty = isatty(2);
  std::atomic<int> shownPercent{-1};
  if (tty)
    ro.progress = [&](int done, int rows) {
      int pct = done * 100 / rows;
      int prev = shownPercent.load();
      while (pct > prev && !shownPercent.compare_exchange_weak(prev, pct)) {
      }
      if (pct > prev) std::fprintf(stderr, "\rbricklayer render: %3d%%", pct);
    };
  t0 = std::chrono::steady_clock::now();
  const render::CpuTracer tracer(atlas, ro.maxStepsPerRay);
  const double indexMs = msSince(t0);
  const render::RenderResult img = render::renderAtlas(tracer, ro);
  if (tty) std::fprintf(stderr, "\r%*s\r", 30, "");

  if (Status s = writeImage(*out, img.width, img.height, img.rgba, ro.view, legend); !s)
    return failInput("render", s.error());

  const double pixels = double(img.width) * double(img.height);
  const double raysPerSecond =
      img.milliseconds > 0 ? double(img.rays) / (img.milliseconds / 1000) : 0;
  if (json) {
    const MinMedian traced{img.milliseconds, img.milliseconds};
    RenderJson r{.backend = "cpu",
                 .device = cpuDeviceName(ro.threads),
                 .tracePath = "cpu",
                 .width = img.width,
                 .height = img.height,
                 .hitPixels = img.hitPixels,
                 .rays = img.rays,
                 .raysPerSecond = raysPerSecond,
                 .runs = 1,
                 .asBuildMs = MinMedian{indexMs, indexMs},
                 .traceMs = traced,
                 .wallMs = indexMs + img.milliseconds,
                 .buildMs = isAtlas ? std::optional<double>() : buildMs,
                 .readMs = isAtlas ? std::optional<double>(loadMs) : std::nullopt,
                 .gpuBytes = false,
                 .blasBytes = 0,
                 .tlasBytes = 0,
                 .scratchBytes = 0,
                 .cellBytes = 0};
    std::printf("%s\n", json.dump(renderJson(r, input, *out, atlas, ro)).c_str());
    return 0;
  }
  std::printf("%s: %dx%d %s%s, %s, %s (%.1f%%), %.0f ms (%.2f Mrays/s)%s\n", out->c_str(),
              img.width, img.height, render::viewName(ro.view), ro.lod ? " + LOD" : "",
              plural(atlas.brickCount(), "brick").c_str(),
              plural(img.hitPixels, "hit pixel").c_str(), 100.0 * double(img.hitPixels) / pixels,
              img.milliseconds, raysPerSecond / 1e6,
              isAtlas ? "" : (", build " + std::to_string(int(buildMs + 0.5)) + " ms").c_str());
  return 0;
}

}  // namespace bl::app
