// The CPU renderer against analytic scenes: silhouettes, depth, normals, seams across brick
// faces, step limits; the PNG writer; the `render` command on the bundled default scene.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

// stb_image decodes the PNGs the CLI writes (its implementation is compiled in this file only).
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_image.h>  // tests do not get bl_core's private stb include dir
#pragma GCC diagnostic pop

#include "cli_run.h"
#include "core/atlas_file.h"
#include "core/image_png.h"
#include "core/reference/reference.h"
#include "core/render/atlas_sampler.h"
#include "core/render/brick_index.h"
#include "core/render/camera.h"
#include "core/render/cpu_tracer.h"
#include "core/render/render_image.h"
#include "temp_path.h"

using bl::testing_files::tempPath;

using namespace bl;
using namespace bl::render;

namespace {

constexpr double kVoxel = 0.05;

BrickAtlas buildAtlas(const Scene& scene, uint32_t quantBits = 8) {
  BuildOptions options;
  options.quantBits = quantBits;
  auto out = reference::construct(scene, options);
  EXPECT_TRUE(out.ok()) << out.error();
  return out.ok() ? out->atlas : BrickAtlas{};
}

Scene sphereScene(double radius, dvec3 centre = {0, 0, 0}) {
  Scene s;
  s.voxelSize = kVoxel;
  Edit e;
  e.shape = Shape::Sphere;
  e.params = {radius, 0, 0, 0};
  e.position = centre;
  s.edits.push_back(e);
  return s;
}

double dot3(const dvec3& a, const dvec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Nearest t >= 0 of the unit ray o + t d against the sphere (c, r); negative if missed.
double raySphere(const dvec3& o, const dvec3& d, const dvec3& c, double r) {
  dvec3 oc{o[0] - c[0], o[1] - c[1], o[2] - c[2]};
  double b = dot3(oc, d), q = dot3(oc, oc) - r * r, disc = b * b - q;
  if (disc < 0) return -1;
  return -b - std::sqrt(disc);
}

RenderOptions viewOptions(const Camera& cam, int w, int h, View view = View::Shaded) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.camera = cam;
  o.view = view;
  return o;
}

// PNG: 8-byte signature, then the IHDR chunk with big-endian width and height.
bool readPngSize(const std::string& path, uint32_t& w, uint32_t& h) {
  std::ifstream f(path, std::ios::binary);
  unsigned char b[24];
  if (!f.read(reinterpret_cast<char*>(b), 24)) return false;
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (std::memcmp(b, sig, 8) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0) return false;
  w = uint32_t(b[16]) << 24 | uint32_t(b[17]) << 16 | uint32_t(b[18]) << 8 | b[19];
  h = uint32_t(b[20]) << 24 | uint32_t(b[21]) << 16 | uint32_t(b[22]) << 8 | b[23];
  return true;
}

struct CliResult {
  int code = -1;
  std::string out;
};

CliResult runCli(const std::string& args) {
  testing_cli::CliRun r = testing_cli::runCli(args, true);
  return {r.code, r.output};
}

}  // namespace

// Sphere r = 1 at voxel 0.05 seen head-on: silhouette, depth, normals against the analytic
// sphere.
TEST(RenderCpu, SphereMatchesAnalytic) {
  const dvec3 c{0.3, -0.2, 0.1};
  const BrickAtlas atlas = buildAtlas(sphereScene(1.0, c));
  ASSERT_GT(atlas.brickCount(), 100u);
  Camera cam;
  cam.eye = {0.3, -0.2, 4.1};
  cam.target = c;
  cam.fovDegrees = 40;
  const int w = 200, h = 150;
  const RenderResult img = renderAtlas(atlas, viewOptions(cam, w, h));
  const Pinhole pin = makePinhole(cam, w, h);
  int agree = 0, depthChecked = 0, depthBad = 0, normalBad = 0, analyticHits = 0;
  double worstDepth = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const size_t px = size_t(j) * w + i;
      const dvec3 d = pixelDirection(pin, i, j);
      const double t = raySphere(cam.eye, d, c, 1.0);
      const bool want = t >= 0, got = img.brick[px] != kNoBrick;
      analyticHits += want;
      agree += want == got;
      if (!want || !got) continue;
      dvec3 p{cam.eye[0] + t * d[0] - c[0], cam.eye[1] + t * d[1] - c[1],
              cam.eye[2] + t * d[2] - c[2]};
      // Away from grazing incidence (cos > 0.1) depth must be within half a voxel.
      if (-dot3(p, d) > 0.1) {
        ++depthChecked;
        double err = std::fabs(double(img.depth[px]) - t);
        worstDepth = std::max(worstDepth, err);
        depthBad += err > 0.5 * kVoxel;
        const glsl::vec3 n = img.normal[px];
        normalBad += n.x * p[0] + n.y * p[1] + n.z * p[2] <= 0.95;
      }
    }
  EXPECT_GT(analyticHits, w * h / 5);
  EXPECT_GE(agree, int(0.99 * w * h)) << "silhouette pixels agreeing: " << agree << " of " << w * h;
  EXPECT_GT(depthChecked, analyticHits * 9 / 10);
  EXPECT_EQ(depthBad, 0) << "worst depth error " << worstDepth / kVoxel << " voxels";
  EXPECT_EQ(normalBad, 0);
  EXPECT_EQ(img.hitPixels, uint64_t(std::count_if(img.brick.begin(), img.brick.end(),
                                                  [](uint32_t b) { return b != kNoBrick; })));
}

// 16-bit samples trace the same sphere.
TEST(RenderCpu, Sphere16Bit) {
  const BrickAtlas atlas = buildAtlas(sphereScene(1.0), 16);
  Camera cam;
  cam.eye = {0, 0, 4};
  cam.fovDegrees = 40;
  const RenderResult img = renderAtlas(atlas, viewOptions(cam, 64, 48, View::Depth));
  const size_t centre = 24 * 64 + 32;
  ASSERT_NE(img.brick[centre], kNoBrick);
  EXPECT_NEAR(img.depth[centre],
              raySphere(cam.eye, pixelDirection(makePinhole(cam, 64, 48), 32, 24), {0, 0, 0}, 1.0),
              0.25 * kVoxel);
}

// A large rotated box: its faces cross many brick faces at arbitrary places. Every ray that
// hits the box shrunk by one voxel must hit the atlas (no holes along brick seams).
TEST(RenderCpu, NoHolesAtBrickSeams) {
  Scene s;
  s.voxelSize = kVoxel;
  Edit e;
  e.shape = Shape::Box;
  e.params = {1.3, 0.9, 1.1, 0};
  const double angle = 27.0 * 3.14159265358979 / 180.0;
  e.rotation = {0, std::sin(angle / 2), 0, std::cos(angle / 2)};  // about Y
  e.position = {0.11, 0.07, -0.05};
  s.edits.push_back(e);
  const BrickAtlas atlas = buildAtlas(s);
  ASSERT_GT(atlas.brickCount(), 250u);
  const int w = 240, h = 180;
  Camera cam;
  cam.eye = {3.1, 2.3, 3.9};
  cam.target = e.position;
  cam.fovDegrees = 45;
  const RenderResult img = renderAtlas(atlas, viewOptions(cam, w, h, View::Normals));
  const Pinhole pin = makePinhole(cam, w, h);
  int inside = 0, holes = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const dvec3 d = pixelDirection(pin, i, j);
      // Ray into the box frame: local = R^T (p - c), R = rotation about Y by `angle`.
      const double ca = std::cos(angle), sa = std::sin(angle);
      const dvec3 o{cam.eye[0] - e.position[0], cam.eye[1] - e.position[1],
                    cam.eye[2] - e.position[2]};
      const dvec3 lo{ca * o[0] - sa * o[2], o[1], sa * o[0] + ca * o[2]};
      const dvec3 ld{ca * d[0] - sa * d[2], d[1], sa * d[0] + ca * d[2]};
      double t0 = 0, t1 = 1e30;
      for (int a = 0; a < 3; ++a) {
        const double half = e.params[size_t(a)] - kVoxel;
        double ta = (-half - lo[a]) / ld[a], tb = (half - lo[a]) / ld[a];
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
      }
      if (t0 > t1) continue;
      ++inside;
      holes += img.brick[size_t(j) * w + i] == kNoBrick;
    }
  EXPECT_GT(inside, w * h / 6);
  EXPECT_EQ(holes, 0) << "of " << inside << " pixels inside the silhouette";
  // The hit bricks are many different ones (the surface really crosses brick faces).
  std::set<uint32_t> bricks(img.brick.begin(), img.brick.end());
  EXPECT_GT(bricks.size(), 80u);
}

// Step counts never exceed the per-ray limit, with the default and with a tight one.
TEST(RenderCpu, StepsBoundedByLimit) {
  const BrickAtlas atlas = buildAtlas(sphereScene(1.0));
  Camera cam;
  cam.eye = {2.2, 1.4, 2.9};
  cam.fovDegrees = 45;
  for (uint32_t limit : {kMaxStepsPerRay, 12u}) {
    RenderOptions o = viewOptions(cam, 96, 72, View::Steps);
    o.maxStepsPerRay = limit;
    const RenderResult img = renderAtlas(atlas, o);
    uint32_t most = *std::max_element(img.steps.begin(), img.steps.end());
    EXPECT_LE(most, limit);
    EXPECT_GT(most, 0u);
    // The heatmap is not constant.
    std::set<uint32_t> colours;
    for (size_t p = 0; p < img.steps.size(); ++p)
      colours.insert(uint32_t(img.rgba[4 * p]) | uint32_t(img.rgba[4 * p + 1]) << 8 |
                     uint32_t(img.rgba[4 * p + 2]) << 16);
    EXPECT_GT(colours.size(), 3u);
  }
}

// Interpolation is continuous across brick faces: a point on a shared face reads the same
// value from both bricks, and sample points read back their decoded samples exactly.
TEST(RenderCpu, TrilinearContinuousAcrossFaces) {
  const BrickAtlas atlas = buildAtlas(sphereScene(1.0));
  const BrickIndex index(atlas);
  const AtlasSampler sampler(atlas);
  int pairs = 0;
  for (size_t b = 0; b < atlas.brickCount(); ++b) {
    const auto& c = atlas.coords[b];
    EXPECT_EQ(sampler.distance(uint32_t(b), glsl::vec3(3, 5, 2)), atlas.distance(b, 3, 5, 2));
    const uint32_t nb = index.find({int64_t(c[0]) + 1, int64_t(c[1]), int64_t(c[2])});
    if (nb == kNoBrick) continue;
    ++pairs;
    for (float y : {0.0f, 1.3f, 4.5f, 6.9f})
      for (float z : {0.2f, 3.7f, 7.0f})
        EXPECT_EQ(sampler.distance(uint32_t(b), glsl::vec3(7.0f, y, z)),
                  sampler.distance(nb, glsl::vec3(0.0f, y, z)));
  }
  EXPECT_GT(pairs, 50);
}

// The default camera sees the whole atlas: every corner of its box projects into the image.
TEST(RenderCpu, DefaultCameraFramesAtlas) {
  const BrickAtlas atlas = buildAtlas(sphereScene(0.8, {5, -2, 1}));
  const Aabb box = atlasBounds(atlas);
  const int w = 160, h = 90;
  const Camera cam = defaultCamera(atlas, w, h);
  const Pinhole pin = makePinhole(cam, w, h);
  for (int k = 0; k < 8; ++k) {
    dvec3 p{k & 1 ? box.hi[0] : box.lo[0], k & 2 ? box.hi[1] : box.lo[1],
            k & 4 ? box.hi[2] : box.lo[2]};
    dvec3 v{p[0] - pin.eye[0], p[1] - pin.eye[1], p[2] - pin.eye[2]};
    double z = dot3(v, pin.forward);
    ASSERT_GT(z, 0);
    EXPECT_LE(std::fabs(dot3(v, pin.right) / z), pin.tanHalfX);
    EXPECT_LE(std::fabs(dot3(v, pin.up) / z), pin.tanHalfY);
  }
  const RenderResult img = renderAtlas(atlas, viewOptions(cam, w, h));
  EXPECT_GT(img.hitPixels, uint64_t(w * h / 20));
}

// An atlas without bricks renders sky only.
TEST(RenderCpu, EmptyAtlasIsSky) {
  BrickAtlas atlas;
  atlas.voxelSize = 0.1;
  atlas.band = 0.4f;
  const RenderResult img = renderAtlas(atlas, viewOptions(Camera{}, 32, 24));
  EXPECT_EQ(img.hitPixels, 0u);
  EXPECT_NE(img.rgba[0], img.rgba[(23 * 32) * 4 + 2]);  // a gradient, not a constant
}

TEST(RenderCpu, ShadowDarkensGround) {
  // A ball above a flat slab: the slab right below the ball is in shadow, its edge is lit.
  Scene s;
  s.voxelSize = kVoxel;
  Edit slab;
  slab.shape = Shape::Box;
  slab.params = {2, 0.2, 2, 0};
  slab.position = {0, -1, 0};
  s.edits.push_back(slab);
  Edit ball;
  ball.shape = Shape::Sphere;
  ball.params = {0.5, 0, 0, 0};
  ball.position = {0, 0, 0};
  s.edits.push_back(ball);
  const BrickAtlas atlas = buildAtlas(s);
  CpuTracer tracer(atlas);
  auto lit = [&](dvec3 world) {
    Ray r;
    r.origin = glsl::vec3(float(world[0] - atlas.origin[0]), float(world[1] - atlas.origin[1]),
                          float(world[2] - atlas.origin[2]));
    r.dir = kLightDir;
    return !tracer.trace(r).hit;
  };
  // 2 voxels above the slab's top (y = -0.8): straight "below" the ball as seen from the light
  // is in shadow; 1.2 units further away from the ball, on the slab, is lit.
  const glsl::vec3 L = kLightDir;
  const double k = 0.7 / L.y;
  const dvec3 shadowed{-L.x * k, -0.7, -L.z * k};
  const double hl = std::sqrt(L.x * L.x + L.z * L.z);
  const dvec3 litPoint{shadowed[0] - 1.2 * L.x / hl, -0.7, shadowed[2] - 1.2 * L.z / hl};
  ASSERT_LT(std::max(std::fabs(litPoint[0]), std::fabs(litPoint[2])), 1.9);
  EXPECT_FALSE(lit(shadowed));
  EXPECT_TRUE(lit(litPoint));
}

TEST(RenderCpu, WritePng) {
  const std::string path = tempPath("write.png");
  std::vector<uint8_t> rgba(37 * 21 * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(i * 7);
  ASSERT_TRUE(writePng(path, 37, 21, rgba).ok());
  uint32_t w = 0, h = 0;
  ASSERT_TRUE(readPngSize(path, w, h));
  EXPECT_EQ(w, 37u);
  EXPECT_EQ(h, 21u);
  std::filesystem::remove(path);

  const Status bad = writePng("/nonexistent-dir/x.png", 37, 21, rgba);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("/nonexistent-dir/x.png: cannot write PNG"), std::string::npos)
      << bad.error();
  EXPECT_FALSE(writePng(path, 36, 21, rgba).ok());  // size mismatch
}

// trace.h is valid GLSL too (glslangValidator is a build dependency: ci/install.sh has it).
TEST(RenderCpu, TraceHeaderCompilesAsGlsl) {
  ASSERT_EQ(std::system("command -v glslangValidator >/dev/null 2>&1"), 0)
      << "no glslangValidator on PATH (ci/install.sh installs glslang-tools)";
  const std::string shader = tempPath("trace.comp");
  std::ofstream(shader) << R"(#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/trace.h"
layout(local_size_x = 64) in;
layout(binding = 0) buffer Out { float v[]; };
void main() {
  TraceParams p = defaultTraceParams(0.05f);
  vec3 o = vec3(0.0f);
  vec3 d = vec3(1.0f, 0.0f, 0.0f);
  vec3 inv = vec3(safeInverse(d.x), safeInverse(d.y), safeInverse(d.z));
  vec2 c = rayBoxClip(o, inv, vec3(1.0f), vec3(2.0f), 0.0f);
  BrickMarch m = brickMarchBegin(c.x, c.y);
  while (brickMarchRunning(m)) m = brickMarchStep(m, length(o + d * m.t) - 1.5f, p);
  m = brickMarchContinue(m, c.y, c.y + 1.0f);
  vec3 n = normalFromDifferences(1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f) + gradientStencilCentre(o, 0.5f);
  v[gl_GlobalInvocationID.x] = m.t + n.x;
}
)";
  const std::string cmd = "glslangValidator -V -I" BL_SOURCE_DIR "/shaders " + shader + " -o " +
                          tempPath("trace.spv") + " >/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::filesystem::remove(shader);
  std::filesystem::remove(tempPath("trace.spv"));
}

// Timing of a 640x480 image (printed; the bound is loose so slow CI machines pass).
TEST(RenderCpu, TimingSphereScene) {
  Scene s = sphereScene(2.0);
  s.voxelSize = 0.02;
  const BrickAtlas atlas = buildAtlas(s);
  const RenderResult img =
      renderAtlas(atlas, viewOptions(defaultCamera(atlas, 640, 480), 640, 480));
  std::printf("640x480, %zu bricks: %.1f ms, %llu rays\n", atlas.brickCount(), img.milliseconds,
              (unsigned long long)img.rays);
  EXPECT_LT(img.milliseconds, 30000.0);
  const std::string path = tempPath("timing.png");
  EXPECT_TRUE(writePng(path, img.width, img.height, img.rgba).ok());
}

TEST(RenderCpu, CliUsage) {
  EXPECT_EQ(runCli("render --help").code, 0);
  EXPECT_EQ(runCli("render").code, 2);
  const std::string scene = std::string(BL_SOURCE_DIR) + "/scenes/default.json";
  EXPECT_EQ(runCli("render " + scene).code, 2);  // no --out
  EXPECT_EQ(runCli("render " + scene + " --out x.png --view bogus").code, 2);
  EXPECT_EQ(runCli("render " + scene + " --out x.png --width 0").code, 2);
  EXPECT_EQ(runCli("render " + scene + " --out x.png --eye 1,2").code, 2);
  EXPECT_EQ(runCli("render " + scene + " --out x.png --fov 180").code, 2);
  EXPECT_EQ(runCli("render " + scene + " --out x.png --frobnicate").code, 2);
  EXPECT_EQ(runCli("render /nonexistent/scene.json --out x.png").code, 2);
}

// A .brk input renders as stored; --json reports the image.
TEST(RenderCpu, CliRendersAtlasFile) {
  const BrickAtlas atlas = buildAtlas(sphereScene(1.0));
  const std::string brk = tempPath("sphere.brk"), png = tempPath("sphere.png");
  ASSERT_TRUE(writeAtlas(brk, atlas).ok());
  const CliResult r =
      runCli("render " + brk + " --out " + png + " --width 80 --height 60 --view normals --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["width"], 80);
  EXPECT_EQ(j["height"], 60);
  EXPECT_GT(j["hit_pixels"].get<int>(), 80 * 60 / 10);
  EXPECT_GT(j["rays_per_s"].get<double>(), 0);
  uint32_t w = 0, h = 0;
  ASSERT_TRUE(readPngSize(png, w, h));
  EXPECT_EQ(w, 80u);
  EXPECT_EQ(h, 60u);
  EXPECT_EQ(runCli("render " + brk + " --out " + png + " --voxel-size 0.1").code, 2);
  std::filesystem::remove(brk);
  std::filesystem::remove(png);
}

// The bundled default scene gives a non-trivial image.
TEST(RenderCpu, CliRendersDefaultScene) {
  const std::string scene = std::string(BL_SOURCE_DIR) + "/scenes/default.json";
  ASSERT_TRUE(std::filesystem::exists(scene)) << scene;
  const std::string png = tempPath("default.png");
  const CliResult r =
      runCli("render " + scene + " --backend cpu --out " + png + " --width 192 --height 108 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const double hit = j["hit_fraction"].get<double>();
  EXPECT_GT(hit, 0.05);
  EXPECT_LT(hit, 0.95);
  int w = 0, h = 0, n = 0;
  unsigned char* pixels = stbi_load(png.c_str(), &w, &h, &n, 4);
  ASSERT_NE(pixels, nullptr);
  EXPECT_EQ(w, 192);
  EXPECT_EQ(h, 108);
  std::set<uint32_t> colours;
  for (int p = 0; p < w * h; ++p)
    colours.insert(uint32_t(pixels[4 * p]) | uint32_t(pixels[4 * p + 1]) << 8 |
                   uint32_t(pixels[4 * p + 2]) << 16);
  stbi_image_free(pixels);
  EXPECT_GT(colours.size(), 50u);
  std::filesystem::remove(png);
}
