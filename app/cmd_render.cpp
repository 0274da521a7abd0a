// cmd_render.cpp — `bricklayer render SCENE.json|F.brk --out F.png`: sphere-traces the brick
// atlas and writes a PNG. --backend cpu (default): the scene is built with the CPU reference
// construction and traced by core/render; a .brk is rendered as stored. --backend vulkan: the
// scene is built on the GPU and traced there over the leaf-brick AABBs, with ray queries
// (backends/vulkan/render.h) or a ray-tracing pipeline (backends/vulkan/render_pipeline.h),
// the step described by core/render/render_step.h.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/atlas_input.h"
#include "app/backend_choice.h"
#include "app/cpu_memory.h"
#include "app/min_median.h"
#include "cli_args.h"
#include "commands.h"
#include "core/atlas_file.h"
#include "core/gpu/gpu_backend.h"
#include "core/image_png.h"
#include "core/reference/reference.h"
#include "core/render/camera.h"
#include "core/render/render_image.h"
#include "core/scene_json.h"


namespace bl::app {
namespace {
const char* kHelp =
    "usage: bricklayer render SCENE.json|F.brk --out F.png [options]\n"
    "\n"
    "Sphere-traces the sparse distance field and writes a PNG. A scene file is built first\n"
    "(on the chosen backend); a .brk atlas is rendered as stored (CPU only).\n"
    "\n"
    "options:\n"
    "  --out F.png        output image (required)\n"
    "  --width W          image width in pixels (default 960)\n"
    "  --height H         image height in pixels (default 540)\n"
    "  --eye x,y,z        camera position     (default: the scene's camera, else a view\n"
    "  --target x,y,z     point looked at      that frames the atlas's bricks)\n"
    "  --fov deg          vertical field of view, 0 < deg < 180 (default: the scene's, else 45)\n"
    "  --view V           shaded | normals | depth | steps | bricks | edits | albedo\n"
    "                     (default shaded: the stored colours, lit; albedo: unlit)\n"
    "                     edits: how many edits the hit brick evaluates, 0 black .. 64+ white\n"
    "                     steps: sphere-trace samples per pixel, 0 black .. 48+ white;\n"
    "                     bricks: a colour per brick, dark lines where brick faces cross\n"
    "  --voxel-size V     build the scene at this voxel size (scene files only)\n"
    "  --no-shadows       shaded view without the shadow ray\n"
    "  --threads N        worker threads, 1..1024 (default: all cores)\n"
    "  --backend B        cpu | vulkan | d3d12 | auto (default cpu). vulkan: build and trace on\n"
    "                     the GPU; auto: vulkan when there is a Vulkan device, else cpu.\n"
    "                     d3d12 (Windows builds): DXR 1.1 inline ray queries\n"
    "                     (backends/d3d12/render.h)\n"
    "  --trace P          rayquery | pipeline | compute | auto; vulkan only. rayquery\n"
    "                     (VK_KHR_ray_query) and pipeline (VK_KHR_ray_tracing_pipeline) trace\n"
    "                     the brick boxes' acceleration structure; compute needs only Vulkan\n"
    "                     1.2 compute: a DDA over a cell table built on the GPU from the leaf\n"
    "                     bricks. auto (default): compute on a CPU device (lavapipe, where\n"
    "                     it is fastest), else ray queries if the device has them, else the\n"
    "                     pipeline, else compute\n"
    "  --device N         Vulkan device index (see bricklayer devices); d3d12: DXGI adapter\n"
    "                     index or 'warp'\n"
    "  --validation       enable the Vulkan validation layer\n"
    "  --gpu-memory N     GPU builds: the most device memory (bytes) the build may take\n"
    "  --runs N           vulkan: one warm-up render, then N timed renders (each rebuilds the\n"
    "                     acceleration structures); reports min / median GPU times\n"
    "  --json             print one JSON object (sizes, hit pixels, rays/s, times; vulkan:\n"
    "                     trace_path, as_build_ms, trace_ms from GPU timestamps,\n"
    "                     blas/tlas/scratch bytes)\n"
    "\n"
    "exit status: 0 success, 2 error (bad arguments, unreadable scene or atlas, cannot write)\n";

constexpr uint64_t kMaxImageSide = 16384;

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int fail(const std::string& message) {
  std::fprintf(stderr, "bricklayer render: %s\n", message.c_str());
  return 2;
}

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// The render step (ray queries, the ray-tracing pipeline or compute: `trace`) over the GPU
// backend's last build (`atlas`: its header and leaf coordinates; the samples stayed on the GPU),
// on any API. With runs > 0: one warm-up, then `runs` timed renders (each rebuilds the
// acceleration structures); times are min / median of those.
int renderOnGpu(GpuBackend& backend, const BrickAtlas& atlas, const render::RenderOptions& ro,
                const std::string& input, const std::string& out, bool json, double buildMs,
                TracePath trace, int runs) {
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
  if (Status s = writePng(out, img.width, img.height, img.rgba); !s) return fail(s.error());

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
    nlohmann::json j;
    j["input"] = input;
    j["out"] = out;
    j["backend"] = backend.name();
    j["device"] = device;
    j["trace_path"] = pathName;
    j["view"] = render::viewName(ro.view);
    j["width"] = img.width;
    j["height"] = img.height;
    j["bricks"] = atlas.brickCount();
    j["hit_pixels"] = img.hitPixels;
    j["hit_fraction"] = double(img.hitPixels) / pixels;
    j["rays"] = img.rays;
    j["rays_per_s"] = raysPerSecond;
    j["as_build_ms"] = as.median;
    j["trace_ms"] = tr.median;
    if (runs > 0) {
      j["runs"] = runs;
      j["as_build_ms_min"] = as.min;
      j["trace_ms_min"] = tr.min;
    }
    j["wall_ms"] = wallMs;
    j["build_ms"] = buildMs;
    j["blas_bytes"] = img.accelSizes.blasBytes;
    j["tlas_bytes"] = img.accelSizes.tlasBytes;
    j["scratch_bytes"] = img.accelSizes.scratchBytes;
    j["cell_bytes"] = img.cellBytes;
    j["camera"] = {
        {"eye", ro.camera.eye}, {"target", ro.camera.target}, {"fov", ro.camera.fovDegrees}};
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }
  std::string times =
      structure + " " + fixed(as.median, 2) + " ms, trace " + fixed(tr.median, 2) + " ms";
  if (compute) times += ", cell table " + fixed(double(img.cellBytes) / 1048576.0, 2) + " MiB";
  if (runs > 0)
    times = structure + " " + fixed(as.min, 2) + " / " + fixed(as.median, 2) + " ms, trace " +
            fixed(tr.min, 2) + " / " + fixed(tr.median, 2) + " ms (min / median of " +
            std::to_string(runs) + " runs)";
  std::printf(
      "%s: %dx%d %s (%s %s, %s), %zu bricks, %llu hit pixels (%.1f%%), %s, "
      "%.2f Mrays/s, build %d ms\n",
      out.c_str(), img.width, img.height, render::viewName(ro.view), backend.name().c_str(),
      pathName, device.c_str(), atlas.brickCount(), (unsigned long long)img.hitPixels,
      100.0 * double(img.hitPixels) / pixels, times.c_str(), raysPerSecond / 1e6,
      int(buildMs + 0.5));
  return 0;
}
}  // namespace

int cmdRender(const Args& args) {
  ArgReader r("render", args);
  if (r.flag("--help") || r.flag("-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const bool json = r.flag("--json");
  const bool noShadows = r.flag("--no-shadows");
  const auto out = r.value("--out");
  const auto width = r.count("--width");
  const auto height = r.count("--height");
  const auto eye = r.vec3("--eye");
  const auto target = r.vec3("--target");
  const auto fov = r.number("--fov");
  const auto viewName = r.value("--view");
  const auto voxelSize = readVoxelSize(r);
  const auto threads = readThreads(r);
  const auto traceName = r.value("--trace");
  const auto runs = r.count("--runs");
  const bool backendGiven = std::find(args.begin(), args.end(), "--backend") != args.end();
  BackendChoice choice = readBackendChoice(r, /*allowD3d12=*/true);
  if (!backendGiven) choice.name = "cpu";  // the GPU render step is new: opt in for now
  const auto inputs = r.positionals();
  if (r.failed()) return r.fail();

  if (inputs.size() != 1)
    r.setError("expected one SCENE.json or F.brk, got " + std::to_string(inputs.size()) +
               " (see bricklayer render --help)");
  else if (!out)
    r.setError("--out F.png is required");
  if (width && (*width < 1 || *width > kMaxImageSide))
    r.setError("--width must be 1.." + std::to_string(kMaxImageSide));
  if (height && (*height < 1 || *height > kMaxImageSide))
    r.setError("--height must be 1.." + std::to_string(kMaxImageSide));
  if (fov && !(*fov > 0 && *fov < 180)) r.setError("--fov must be between 0 and 180 degrees");
  std::optional<render::View> view = render::View::Shaded;
  if (viewName) {
    view = render::viewFromName(*viewName);
    if (!view)
      r.setError("--view must be one of " + std::string(render::viewNames()) + " (got '" +
                 *viewName + "')");
  }
  if (r.failed()) return r.fail();
  const std::string& input = inputs[0];
  const bool isAtlas = isAtlasPath(input);
  if (isAtlas && view == render::View::Edits)
    return fail(
        "--view edits needs a SCENE.json: a .brk file does not store per-brick edit counts");
  if (isAtlas && voxelSize)
    return fail("--voxel-size applies to scene files only (" + input + " is an atlas)");
  if (isAtlas && choice.name != "cpu" && choice.name != "auto")
    return fail("--backend " + choice.name + " renders scene files only (" + input +
                " is an atlas: use --backend cpu)");
  if (runs && (*runs < 1 || *runs > 1000)) return fail("--runs must be 1..1000");
  if (runs && choice.name == "cpu")
    return fail("--runs times the GPU render step: use it with --backend vulkan");
  if (traceName && choice.name == "cpu")
    return fail("--trace chooses the GPU trace path: use it with --backend vulkan or auto");
  TracePath trace = TracePath::Auto;
  if (traceName) {
    auto t = parseTracePath(*traceName);
    if (!t) return fail(t.error());
    trace = *t;
  }
  // The GPU path: a GPU backend whose device can trace on `trace` (auto falls back to the CPU).
  std::unique_ptr<ConstructionBackend> gpuOwner;
  GpuBackend* gpu = nullptr;
  if (!isAtlas && choice.name != "cpu") {
    auto b = makeBackend(choice);
    if (!b) return fail(b.error());
    if (GpuBackend* g = GpuBackend::of(**b)) {
      if (auto path = g->chooseTracePath(trace)) {
        gpu = g;
        gpuOwner = std::move(*b);
      } else if (choice.name != "auto") {
        return fail(path.error() + " (use --backend cpu)");
      }
    }
  }
  if (runs && !gpu)
    return fail("--runs times the GPU render step, and no GPU device that can trace was found");

  // The atlas: read, or built from the scene.
  auto t0 = std::chrono::steady_clock::now();
  BrickAtlas atlas;
  std::optional<Camera> sceneCamera;
  double buildMs = 0;
  if (isAtlas) {
    auto a = readAtlas(input);
    if (!a) return fail(a.error());
    atlas = std::move(*a);
  } else {
    auto scene = loadScene(input);
    if (!scene) return fail(scene.error());
    sceneCamera = scene->camera;
    BuildOptions options;
    if (voxelSize) options.voxelSize = *voxelSize;
    if (threads) options.threads = *threads;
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
  if (threads) ro.threads = *threads;
  // Without a scene camera the view frames the atlas, at the requested fov.
  ro.camera = sceneCamera ? *sceneCamera
                          : render::defaultCamera(atlas, ro.width, ro.height,
                                                  fov ? *fov : render::kDefaultFovDegrees);
  if (eye) ro.camera.eye = *eye;
  if (target) ro.camera.target = *target;
  if (fov) ro.camera.fovDegrees = *fov;
  if (ro.camera.eye == ro.camera.target) return fail("--eye and --target must differ");
  if (gpu)
    return renderOnGpu(*gpu, atlas, ro, input, *out, json, buildMs, trace, runs ? int(*runs) : 0);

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

  if (Status s = writePng(*out, img.width, img.height, img.rgba); !s) return fail(s.error());

  const double pixels = double(img.width) * double(img.height);
  const double raysPerSecond =
      img.milliseconds > 0 ? double(img.rays) / (img.milliseconds / 1000) : 0;
  if (json) {
    nlohmann::json j;
    j["input"] = input;
    j["out"] = *out;
    j["view"] = render::viewName(ro.view);
    j["width"] = img.width;
    j["height"] = img.height;
    j["bricks"] = atlas.brickCount();
    j["hit_pixels"] = img.hitPixels;
    j["hit_fraction"] = double(img.hitPixels) / pixels;
    j["rays"] = img.rays;
    j["rays_per_second"] = raysPerSecond;
    j["time_ms"] = img.milliseconds;
    j["index_ms"] = indexMs;
    j[isAtlas ? "read_ms" : "build_ms"] = isAtlas ? loadMs : buildMs;
    j["camera"] = {
        {"eye", ro.camera.eye}, {"target", ro.camera.target}, {"fov", ro.camera.fovDegrees}};
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }
  std::printf("%s: %dx%d %s, %zu bricks, %llu hit pixels (%.1f%%), %.0f ms (%.2f Mrays/s)%s\n",
              out->c_str(), img.width, img.height, render::viewName(ro.view), atlas.brickCount(),
              (unsigned long long)img.hitPixels, 100.0 * double(img.hitPixels) / pixels,
              img.milliseconds, raysPerSecond / 1e6,
              isAtlas ? "" : (", build " + std::to_string(int(buildMs + 0.5)) + " ms").c_str());
  return 0;
}

}  // namespace bl::app
