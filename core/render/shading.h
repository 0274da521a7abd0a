// shading.h — how a traced pixel becomes a colour, per view: lit surface with shadows, normals,
// depth, sphere-trace step heatmap, per-brick colours. Colours are linear RGB 0..1 until
// toSrgb8.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "../gpu_types.h"

namespace bl::render {

// Values are BL_VIEW_* of shaders/shared/bl_render.h (the GPU trace uses the same numbers).
enum class View : uint32_t { Shaded, Normals, Depth, Steps, Bricks, Edits, Albedo };
const char* viewName(View v);
std::optional<View> viewFromName(const std::string& name);
// "shaded|normals|depth|steps|bricks|edits|albedo", for usage text.
const char* viewNames();

// The one directional light (unit vector towards the light) and the ambient term.
// From the upper left of the default view (which looks from +x +z), so shadows fall to the
// right, in view.
constexpr glsl::vec3 kLightDir{-0.5209f, 0.8050f, 0.2841f};  // normalize(-0.55, 0.85, 0.3)
constexpr float kAmbient = 0.22f;
// The albedo of an atlas without colours (build --no-color); with colours, the stored colour
// interpolated at the hit (shaders/lib/albedo.h).
constexpr glsl::vec3 kAlbedo{0.72f, 0.70f, 0.66f};
// Steps view: step counts map onto the colour ramp from 0 to this many steps (saturating).
constexpr float kStepsHeatmapScale = 48.0f;
// Edits view (the seed's heatmap): edits evaluated by the hit brick, 0 .. this many (saturating).
constexpr float kEditsHeatmapScale = 64.0f;

// Background: a vertical gradient from the horizon to the zenith (below the horizon: ground).
glsl::vec3 skyColor(glsl::vec3 dir);
// Lambert + ambient (with a sky/ground hemisphere tint); lit = 0 in shadow.
glsl::vec3 shadeSurface(glsl::vec3 normal, float lit, glsl::vec3 albedo = kAlbedo);
glsl::vec3 normalColor(glsl::vec3 normal);
// t01: 0 near (white) .. 1 far (dark grey); misses are black.
glsl::vec3 depthColor(float t01);
// 0 (no steps) .. 1 (kStepsHeatmapScale steps or more): black, blue, cyan, yellow, red, white.
glsl::vec3 heatColor(float x01);
// A stable pseudo-random colour per brick coordinate, lit like shadeSurface; `edge` darkens the
// lines where the surface crosses a brick face (local coordinate within a fraction of a voxel
// of 0 or 7).
glsl::vec3 brickColor(uint32_t cx, uint32_t cy, uint32_t cz, glsl::vec3 normal, glsl::vec3 local);

// Linear 0..1 -> 8-bit sRGB (the standard piecewise curve; values clamp).
uint8_t toSrgb8(float linear);
// Linear 0..1 -> 8 bits without the sRGB curve (data views: normals, depth, steps).
uint8_t toUnorm8(float v);

}  // namespace bl::render
