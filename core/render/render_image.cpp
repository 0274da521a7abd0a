#include "render_image.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include "../../shaders/lib/albedo.h"
#include "../check.h"
#include "../parallel.h"

namespace bl::render {

using glsl::vec3;

namespace {
vec3 toVec3(const dvec3& v) {
  return vec3(float(v[0]), float(v[1]), float(v[2]));
}

// The stored colour at `local` (voxels) in brick b, or kAlbedo for an atlas without colours.
vec3 surfaceAlbedo(const BrickAtlas& a, uint32_t b, vec3 local) {
  if (!a.hasColors()) return kAlbedo;
  using namespace glsl;
  uint cx = albedoCorner(local.x), cy = albedoCorner(local.y), cz = albedoCorner(local.z);
  const uint32_t* c = a.colors.data() + size_t(b) * 512;
  auto at = [&](uint k) { return c[albedoSampleIndex(cx, cy, cz, k)]; };
  vec3 f(albedoFraction(local.x, cx), albedoFraction(local.y, cy), albedoFraction(local.z, cz));
  return mixAlbedo(at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7), f);
}
}  // namespace

Camera defaultCamera(const BrickAtlas& atlas, int width, int height, double fovDegrees) {
  return frameBox(atlasBounds(atlas), double(width) / double(height), fovDegrees);
}

RenderResult renderAtlas(const BrickAtlas& atlas, const RenderOptions& options) {
  CpuTracer tracer(atlas, options.maxStepsPerRay);
  return renderAtlas(tracer, options);
}

RenderResult renderAtlas(const CpuTracer& tracer, const RenderOptions& options) {
  BL_CHECK(options.width > 0 && options.height > 0);
  const auto start = std::chrono::steady_clock::now();
  const BrickAtlas& atlas = tracer.atlas();
  const int w = options.width, h = options.height;
  const size_t n = size_t(w) * size_t(h);
  RenderResult r;
  r.width = w;
  r.height = h;
  r.rgba.assign(n * 4, 0);
  r.depth.assign(n, std::numeric_limits<float>::infinity());
  r.steps.assign(n, 0);
  r.brick.assign(n, kNoBrick);
  r.normal.assign(n, vec3(0.0f));

  const Pinhole pin = makePinhole(options.camera, w, h);
  // Rays start at the eye in grid-relative coordinates (subtracted in double).
  const vec3 eye = toVec3(
      {pin.eye[0] - atlas.origin[0], pin.eye[1] - atlas.origin[1], pin.eye[2] - atlas.origin[2]});
  const float voxel = float(atlas.voxelSize);

  // Depth view range: the atlas's bounding sphere as seen from the eye.
  float nearT = 0, farT = 1;
  if (const Aabb box = atlasBounds(atlas); !box.empty) {
    double c2 = 0, r2 = 0;
    for (int a = 0; a < 3; ++a) {
      double c = 0.5 * (box.lo[a] + box.hi[a]) - pin.eye[a], e = 0.5 * (box.hi[a] - box.lo[a]);
      c2 += c * c;
      r2 += e * e;
    }
    nearT = float(std::max(0.0, std::sqrt(c2) - std::sqrt(r2)));
    farT = float(std::sqrt(c2) + std::sqrt(r2));
  }

  // LOD: the pixel cone's width per unit distance (0: leaves only), as the compute path's.
  const float lodScale = options.lod && tracer.hasLod()
                             ? glsl::lodFootprintScale(float(pin.tanHalfY), uint32_t(h))
                             : 0.0f;
  std::atomic<uint64_t> hits{0}, rays{0};
  std::atomic<int> rowsDone{0};
  parallelFor(size_t(h), options.threads, [&](size_t rowBegin, size_t rowEnd) {
    uint64_t localHits = 0, localRays = 0;
    for (size_t j = rowBegin; j < rowEnd; ++j) {
      for (int i = 0; i < w; ++i) {
        const size_t px = j * size_t(w) + size_t(i);
        const vec3 dir = toVec3(pixelDirection(pin, i, int(j)));
        Ray ray;
        ray.origin = eye;
        ray.dir = dir;
        ray.lodScale = lodScale;
        const Hit hit = tracer.trace(ray);
        const BrickAtlas& hitAtlas = tracer.levelAtlas(hit);
        const uint32_t hitBrick = tracer.levelBrick(hit);
        ++localRays;
        r.steps[px] = hit.steps;
        vec3 color;
        vec3 n(0.0f);
        if (hit.hit) {
          ++localHits;
          n = tracer.normal(hit);
          r.depth[px] = hit.t;
          r.brick[px] = hit.brick;
          r.normal[px] = n;
        }
        bool linear = false;  // data views are written without the sRGB curve
        switch (options.view) {
          case View::Shaded: {
            if (!hit.hit) {
              color = skyColor(dir);
              break;
            }
            float lit = 1.0f;
            if (options.shadows && glsl::dot(n, kLightDir) > 0.0f) {
              Ray shadow;
              shadow.origin = eye + dir * hit.t + n * (kShadowOffsetVoxels * voxel);
              shadow.dir = kLightDir;
              shadow.lodScale = lodScale;
              shadow.lodTravelled = hit.t;
              ++localRays;
              if (tracer.trace(shadow).hit) lit = 0.0f;
            }
            color = shadeSurface(n, lit, surfaceAlbedo(hitAtlas, hitBrick, hit.local));
            break;
          }
          case View::Albedo:
            color = hit.hit ? surfaceAlbedo(hitAtlas, hitBrick, hit.local) : skyColor(dir);
            break;
          case View::Normals:
            linear = true;
            color = hit.hit ? normalColor(n) : vec3(0.0f);
            break;
          case View::Depth:
            linear = true;
            color = hit.hit ? depthColor((hit.t - nearT) / (farT - nearT)) : vec3(0.0f);
            break;
          case View::Steps:
            linear = true;
            color = heatColor(float(hit.steps) / kStepsHeatmapScale);
            break;
          case View::Edits: {
            if (!hit.hit) {
              color = skyColor(dir);
              break;
            }
            linear = true;  // a data view, as steps (the sky of a miss keeps the sRGB curve)
            float edits =
                hitBrick < hitAtlas.editCounts.size() ? float(hitAtlas.editCounts[hitBrick]) : 0.0f;
            color = heatColor(edits / kEditsHeatmapScale);
            break;
          }
          case View::Bricks: {
            if (!hit.hit) {
              color = skyColor(dir);
              break;
            }
            const auto& c = hitAtlas.coords[hitBrick];
            color = brickColor(c[0], c[1], c[2], n, hit.local);
            break;
          }
          case View::Level:
            color = hit.hit ? levelColor(hit.coarse ? 1u : 0u, n) : skyColor(dir);
            break;
        }
        uint8_t* o = &r.rgba[px * 4];
        o[0] = linear ? toUnorm8(color.x) : toSrgb8(color.x);
        o[1] = linear ? toUnorm8(color.y) : toSrgb8(color.y);
        o[2] = linear ? toUnorm8(color.z) : toSrgb8(color.z);
        o[3] = 255;
      }
    }
    hits += localHits;
    rays += localRays;
    int done = rowsDone += int(rowEnd - rowBegin);
    if (options.progress) options.progress(done, h);
  });
  r.hitPixels = hits;
  r.rays = rays;
  r.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace bl::render
