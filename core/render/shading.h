// shading.h — how a traced pixel becomes a colour, per view: lit surface with shadows, normals,
// depth, sphere-trace step heatmap, per-brick colours. The views are named here; their formulas
// are shaders/lib/shading.h (shared with the GPU trace). Colours are linear RGB 0..1 until
// toSrgb8.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "../../shaders/lib/shading.h"
#include "../gpu_types.h"

namespace bl::render {

// Values are BL_VIEW_* of shaders/shared/bl_render.h (the GPU trace uses the same numbers).
enum class View : uint32_t { Shaded, Normals, Depth, Steps, Bricks, Edits, Albedo, Level };
const char* viewName(View v);
std::optional<View> viewFromName(const std::string& name);
// "shaded|normals|depth|steps|bricks|edits|albedo|level", for usage text.
const char* viewNames();

// The light, the sky, the lit surface and the views' colours: shaders/lib/shading.h, the one
// definition the GPU trace (shaders/trace_common.glsl) uses too.
using glsl::kAlbedo;
using glsl::kAmbient;
using glsl::kEditsHeatmapScale;
using glsl::kLightDir;
using glsl::kStepsHeatmapScale;

using glsl::brickColor;
using glsl::depthColor;
using glsl::heatColor;
using glsl::levelColor;
using glsl::normalColor;
using glsl::shadeSurface;
using glsl::skyColor;

// Linear 0..1 -> 8-bit sRGB (the standard piecewise curve; values clamp).
inline uint8_t toSrgb8(float linear) { return uint8_t(glsl::srgb8(linear)); }
// Linear 0..1 -> 8 bits without the sRGB curve (data views: normals, depth, steps).
inline uint8_t toUnorm8(float v) { return uint8_t(glsl::unorm8(v)); }

}  // namespace bl::render
