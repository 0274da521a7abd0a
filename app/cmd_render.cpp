// cmd_render.cpp — `bricklayer render SCENE.json|F.brk --out F.png`: sphere-traces the brick
// atlas on the CPU (core/render) and writes a PNG. A scene is built first with the CPU
// reference construction; a .brk is rendered as stored.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "core/atlas_file.h"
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
    "Sphere-traces the sparse distance field on the CPU and writes a PNG. A scene file is\n"
    "built first (CPU reference construction); a .brk atlas is rendered as stored.\n"
    "\n"
    "options:\n"
    "  --out F.png        output image (required)\n"
    "  --width W          image width in pixels (default 960)\n"
    "  --height H         image height in pixels (default 540)\n"
    "  --eye x,y,z        camera position     (default: the scene's camera, else a view\n"
    "  --target x,y,z     point looked at      that frames the atlas's bricks)\n"
    "  --fov deg          vertical field of view, 0 < deg < 180 (default: the scene's, else 45)\n"
    "  --view V           shaded | normals | depth | steps | bricks (default shaded)\n"
    "                     steps: sphere-trace samples per pixel, 0 black .. 48+ white;\n"
    "                     bricks: a colour per brick, dark lines where brick faces cross\n"
    "  --voxel-size V     build the scene at this voxel size (scene files only)\n"
    "  --no-shadows       shaded view without the shadow ray\n"
    "  --threads N        worker threads (default: all cores)\n"
    "  --json             print one JSON object (sizes, hit pixels, rays/s, times)\n"
    "\n"
    "exit status: 0 success, 2 error (bad arguments, unreadable scene or atlas, cannot write)\n";

constexpr uint64_t kMaxImageSide = 16384;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "x,y,z" -> three finite numbers.
std::optional<dvec3> parseVec3(ArgReader& r, const std::string& name) {
  auto v = r.value(name);
  if (!v) return std::nullopt;
  dvec3 out;
  const char* p = v->c_str();
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    out[size_t(i)] = std::strtod(p, &end);
    bool sepOk = i < 2 ? *end == ',' : *end == '\0';
    if (end == p || !sepOk || !std::isfinite(out[size_t(i)])) {
      r.setError(name + ": '" + *v + "' is not three numbers x,y,z");
      return std::nullopt;
    }
    p = end + 1;
  }
  return out;
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int fail(const std::string& message) {
  std::fprintf(stderr, "bricklayer render: %s\n", message.c_str());
  return 2;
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
  const auto eye = parseVec3(r, "--eye");
  const auto target = parseVec3(r, "--target");
  const auto fov = r.number("--fov");
  const auto viewName = r.value("--view");
  const auto voxelSize = r.number("--voxel-size");
  const auto threads = r.count("--threads");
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
  if (voxelSize && !(*voxelSize > 0)) r.setError("--voxel-size must be > 0");
  std::optional<render::View> view = render::View::Shaded;
  if (viewName) {
    view = render::viewFromName(*viewName);
    if (*viewName == "edits")
      r.setError(
          "--view edits is not available: the construction does not report per-brick "
          "edit counts to the renderer");
    else if (!view)
      r.setError("--view must be one of " + std::string(render::viewNames()) + " (got '" +
                 *viewName + "')");
  }
  if (r.failed()) return r.fail();
  const std::string& input = inputs[0];
  const bool isAtlas = endsWith(input, ".brk");
  if (isAtlas && voxelSize)
    return fail("--voxel-size applies to scene files only (" + input + " is an atlas)");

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
    if (threads) options.threads = unsigned(*threads);
    auto built = reference::construct(*scene, options);
    if (!built) return fail(input + ": " + built.error());
    atlas = std::move(built->atlas);
    buildMs = msSince(t0);
  }
  const double loadMs = msSince(t0);

  render::RenderOptions ro;
  ro.width = width ? int(*width) : 960;
  ro.height = height ? int(*height) : 540;
  ro.view = *view;
  ro.shadows = !noShadows;
  if (threads) ro.threads = unsigned(*threads);
  // Without a scene camera the view frames the atlas, at the requested fov.
  ro.camera = sceneCamera ? *sceneCamera
                          : render::defaultCamera(atlas, ro.width, ro.height,
                                                  fov ? *fov : render::kDefaultFovDegrees);
  if (eye) ro.camera.eye = *eye;
  if (target) ro.camera.target = *target;
  if (fov) ro.camera.fovDegrees = *fov;
  if (ro.camera.eye == ro.camera.target) return fail("--eye and --target must differ");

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
