#include "shading.h"

#include <cmath>
#include <iterator>

namespace bl::render {

using glsl::vec3;

namespace {
constexpr const char* kViewNames[] = {"shaded", "normals", "depth", "steps",
                                      "bricks", "edits",   "albedo"};

vec3 mix(vec3 a, vec3 b, float t) {
  return a + (b - a) * t;
}

uint32_t hash32(uint32_t x) {  // lowbias32 (Chris Wellons)
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}
}  // namespace

const char* viewName(View v) {
  return kViewNames[uint32_t(v)];
}

std::optional<View> viewFromName(const std::string& name) {
  for (uint32_t i = 0; i < std::size(kViewNames); ++i)
    if (name == kViewNames[i]) return View(i);
  return std::nullopt;
}

const char* viewNames() {
  return "shaded|normals|depth|steps|bricks|edits|albedo";
}

vec3 skyColor(vec3 dir) {
  const vec3 horizon{0.78f, 0.84f, 0.92f}, zenith{0.28f, 0.45f, 0.78f}, below{0.42f, 0.45f, 0.50f};
  if (dir.y < 0.0f) return mix(horizon, below, glsl::min(-dir.y * 2.0f, 1.0f));
  return mix(horizon, zenith, std::sqrt(dir.y));
}

vec3 shadeSurface(vec3 n, float lit, vec3 albedo) {
  float diffuse = glsl::max(glsl::dot(n, kLightDir), 0.0f) * lit;
  // Hemisphere ambient: more from the sky above than from the ground below.
  float hemi = 0.5f + 0.5f * n.y;
  vec3 ambient = mix(vec3(0.6f, 0.55f, 0.5f), vec3(0.8f, 0.9f, 1.1f), hemi) * kAmbient;
  vec3 light = vec3(1.0f, 0.95f, 0.88f) * diffuse + ambient;
  return albedo * light;
}

vec3 normalColor(vec3 n) {
  return n * 0.5f + 0.5f;
}

vec3 depthColor(float t01) {
  float g = 1.0f - 0.85f * glsl::clamp(t01, 0.0f, 1.0f);
  return vec3(g);
}

vec3 heatColor(float x) {
  static const vec3 stops[] = {{0, 0, 0},           {0.1f, 0.2f, 0.9f},    {0.1f, 0.85f, 0.9f},
                               {0.95f, 0.9f, 0.1f}, {0.95f, 0.15f, 0.05f}, {1, 1, 1}};
  constexpr int n = 6;
  float s = glsl::clamp(x, 0.0f, 1.0f) * float(n - 1);
  int i = int(s) < n - 2 ? int(s) : n - 2;
  return mix(stops[i], stops[i + 1], s - float(i));
}

vec3 brickColor(uint32_t cx, uint32_t cy, uint32_t cz, vec3 n, vec3 local) {
  uint32_t h = hash32(cx * 73856093u ^ cy * 19349663u ^ cz * 83492791u);
  vec3 base(0.25f + 0.7f * float(h & 255u) / 255.0f, 0.25f + 0.7f * float((h >> 8) & 255u) / 255.0f,
            0.25f + 0.7f * float((h >> 16) & 255u) / 255.0f);
  float lambert = 0.35f + 0.65f * glsl::max(glsl::dot(n, kLightDir), 0.0f);
  constexpr float kEdge = 0.2f;  // voxels
  auto nearFace = [](float u) { return u < kEdge || u > 7.0f - kEdge; };
  bool edge = nearFace(local.x) || nearFace(local.y) || nearFace(local.z);
  return base * (lambert * (edge ? 0.25f : 1.0f));
}

uint8_t toSrgb8(float v) {
  v = glsl::clamp(v, 0.0f, 1.0f);
  float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  return uint8_t(s * 255.0f + 0.5f);
}

uint8_t toUnorm8(float v) {
  return uint8_t(glsl::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

}  // namespace bl::render
