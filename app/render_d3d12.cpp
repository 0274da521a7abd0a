// render_d3d12.cpp — the D3D12 render path of `bricklayer render` (see render_d3d12.h). Only
// d3d12_backend.h is included: the CLI sees no D3D12 type.
#ifdef BL_HAVE_D3D12
#include "render_d3d12.h"

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/image_png.h"

namespace bl::app {

int renderOnD3d12(d3d12::D3d12Backend& backend, const BrickAtlas& atlas,
                  const render::RenderOptions& ro, const std::string& input, const std::string& out,
                  bool json, double buildMs) {
  auto fail = [](const std::string& m) {
    std::fprintf(stderr, "bricklayer render: %s\n", m.c_str());
    return 2;
  };
  const auto t0 = std::chrono::steady_clock::now();
  auto img = backend.renderLastBuild(atlas, ro);
  if (!img) return failCommand("render", img.failure());
  const double wallMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (Status s = writePng(out, img->width, img->height, img->rgba); !s) return fail(s.error());

  const double pixels = double(img->width) * double(img->height);
  const double traceMs = img->traceMs > 0 ? img->traceMs : wallMs;
  const double raysPerSecond = traceMs > 0 ? double(img->rays) / (traceMs / 1000) : 0;
  const std::string device = backend.deviceName();
  if (json) {
    nlohmann::json j;
    j["input"] = input;
    j["out"] = out;
    j["backend"] = "d3d12";
    j["device"] = device;
    j["trace_path"] = "rayquery";
    j["view"] = render::viewName(ro.view);
    j["width"] = img->width;
    j["height"] = img->height;
    j["bricks"] = atlas.brickCount();
    j["hit_pixels"] = img->hitPixels;
    j["hit_fraction"] = double(img->hitPixels) / pixels;
    j["rays"] = img->rays;
    j["rays_per_s"] = raysPerSecond;
    j["as_build_ms"] = img->asBuildMs;
    j["trace_ms"] = img->traceMs;
    j["wall_ms"] = wallMs;
    j["build_ms"] = buildMs;
    j["blas_bytes"] = img->blasBytes;
    j["tlas_bytes"] = img->tlasBytes;
    j["scratch_bytes"] = img->scratchBytes;
    j["camera"] = {
        {"eye", ro.camera.eye}, {"target", ro.camera.target}, {"fov", ro.camera.fovDegrees}};
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }
  std::printf(
      "%s: %dx%d %s (d3d12 rayquery, %s), %zu bricks, %llu hit pixels (%.1f%%), AS build %.2f ms, "
      "trace %.2f ms, %.2f Mrays/s, build %d ms\n",
      out.c_str(), img->width, img->height, render::viewName(ro.view), device.c_str(),
      atlas.brickCount(), (unsigned long long)img->hitPixels,
      100.0 * double(img->hitPixels) / pixels, img->asBuildMs, img->traceMs, raysPerSecond / 1e6,
      int(buildMs + 0.5));
  return 0;
}

}  // namespace bl::app
#endif
