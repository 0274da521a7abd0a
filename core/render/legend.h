// legend.h — the colour key of the heatmap views (steps, edits): a bar of the heat ramp
// (shaders/lib/shading.h heatColor) with its min and max labelled, drawn into an RGBA8 image in
// its bottom-left corner. One function for every caller: `render --legend` draws it into the
// written image; the viewer draws the same key with ImGui from heatmapLegend().
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "shading.h"

namespace bl::render {

// What a heatmap view's colours mean: value `min` is the ramp's first stop (black), `max` and
// above its last (white). `unit` names the counted thing (for the viewer and the docs).
struct HeatmapLegend {
  double min = 0, max = 1;
  const char* unit = "";
};

// The legend of a heatmap view (steps: 0 .. kStepsHeatmapScale distance samples along the
// primary ray; edits: 0 .. kEditsHeatmapScale edits in the hit brick's list); nullopt for the
// other views.
std::optional<HeatmapLegend> heatmapLegend(View view);

// The ramp's colour at 0..1 of the bar as the image stores it: heatColor without the sRGB
// curve, as the heatmap views write it (shading.h toUnorm8). RGB, 8 bits each.
struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};
Rgb8 heatmapLegendColor(float x01);

// A non-owning RGBA8 image, row 0 at the top (RenderResult::rgba: {r.width, r.height,
// r.rgba.data()}).
struct RgbaImage {
  int width = 0, height = 0;
  uint8_t* rgba = nullptr;
};

// Where drawHeatmapLegend puts the key (pixels, from the image's top-left corner): a dark box
// [boxX, boxX + boxW) x [boxY, boxY + boxH); inside it the bar [barX, barX + barW) x [barY,
// barY + barH), left = min, right = max; the min label under its left end, the max label under
// its right end, glyph cells of kLegendGlyphW x kLegendGlyphH pixels.
struct LegendLayout {
  int boxX = 0, boxY = 0, boxW = 0, boxH = 0;
  int barX = 0, barY = 0, barW = 0, barH = 0;
  int minLabelX = 0, maxLabelX = 0, labelY = 0;
};
constexpr int kLegendGlyphScale = 2;                  // each font pixel is 2 x 2 image pixels
constexpr int kLegendGlyphW = 4 * kLegendGlyphScale;  // 3 font columns + 1 of spacing
constexpr int kLegendGlyphH = 5 * kLegendGlyphScale;  // 5 font rows
// The layout for an image of this size; nullopt when the image is too small to hold a key
// (under 64 x 56 pixels, or labels wider than the bar): nothing is drawn then.
std::optional<LegendLayout> heatmapLegendLayout(int width, int height, const HeatmapLegend& legend);

// The labels: the numbers as "%g" ("0", "48"); the max gets a "+" (larger values saturate).
std::string legendMinLabel(const HeatmapLegend& legend);
std::string legendMaxLabel(const HeatmapLegend& legend);

// Draws the key over `image` (heatmapLegendLayout); false (and nothing drawn) when the image
// is too small. Digits, '.', '-' and '+' come from a built-in 3 x 5 bitmap font (legend.cpp).
bool drawHeatmapLegend(RgbaImage image, const HeatmapLegend& legend);

}  // namespace bl::render
