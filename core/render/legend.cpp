// legend.cpp — see legend.h.
#include "legend.h"

#include <algorithm>
#include <cstdio>

namespace bl::render {

namespace {

constexpr int kMargin = 8;    // image edge to the box (pixels)
constexpr int kPad = 4;       // box edge to the bar and labels
constexpr int kBarH = 12;     // bar height
constexpr int kLabelGap = 3;  // bar to labels
constexpr int kMaxBarW = 256;
constexpr Rgb8 kBox{24, 24, 24};
constexpr Rgb8 kText{255, 255, 255};

// A 3 x 5 font: 5 rows of 3 bits (bit 2 = the left column), for the labels' characters.
struct Glyph {
  char c;
  uint8_t rows[5];
};
constexpr Glyph kFont[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'-', {0, 0, 7, 0, 0}},
    {'+', {0, 2, 7, 2, 0}},
};

const Glyph* glyph(char c) {
  for (const Glyph& g : kFont)
    if (g.c == c) return &g;
  return nullptr;  // not in the font: a blank cell
}

int textWidth(const std::string& s) {
  return int(s.size()) * kLegendGlyphW - kLegendGlyphScale;
}

void put(RgbaImage& im, int x, int y, Rgb8 c) {
  if (x < 0 || y < 0 || x >= im.width || y >= im.height) return;
  uint8_t* p = im.rgba + (size_t(y) * size_t(im.width) + size_t(x)) * 4;
  p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
}

void fill(RgbaImage& im, int x0, int y0, int w, int h, Rgb8 c) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) put(im, x, y, c);
}

void text(RgbaImage& im, int x, int y, const std::string& s) {
  for (char ch : s) {
    if (const Glyph* g = glyph(ch))
      for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 3; ++col)
          if (g->rows[row] & (4 >> col))
            fill(im, x + col * kLegendGlyphScale, y + row * kLegendGlyphScale, kLegendGlyphScale,
                 kLegendGlyphScale, kText);
    x += kLegendGlyphW;
  }
}

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

}  // namespace

std::optional<HeatmapLegend> heatmapLegend(View view) {
  if (view == View::Steps)
    return HeatmapLegend{0, kStepsHeatmapScale, "distance samples per primary ray"};
  if (view == View::Edits)
    return HeatmapLegend{0, kEditsHeatmapScale, "edits in the hit brick's list"};
  return std::nullopt;
}

Rgb8 heatmapLegendColor(float x01) {
  const glsl::vec3 c = heatColor(x01);
  return {toUnorm8(c.x), toUnorm8(c.y), toUnorm8(c.z)};
}

std::string legendMinLabel(const HeatmapLegend& legend) {
  return number(legend.min);
}
std::string legendMaxLabel(const HeatmapLegend& legend) {
  return number(legend.max) + "+";
}

std::optional<LegendLayout> heatmapLegendLayout(int width, int height,
                                                const HeatmapLegend& legend) {
  if (width < 64 || height < 56) return std::nullopt;
  LegendLayout l;
  l.barW = std::min(kMaxBarW, width - 2 * kMargin - 2 * kPad);
  l.barH = kBarH;
  l.boxW = l.barW + 2 * kPad;
  l.boxH = kPad + kBarH + kLabelGap + kLegendGlyphH + kPad;
  l.boxX = kMargin;
  l.boxY = height - kMargin - l.boxH;
  l.barX = l.boxX + kPad;
  l.barY = l.boxY + kPad;
  l.labelY = l.barY + kBarH + kLabelGap;
  const int minW = textWidth(legendMinLabel(legend)), maxW = textWidth(legendMaxLabel(legend));
  if (minW + kLegendGlyphW + maxW > l.barW) return std::nullopt;
  l.minLabelX = l.barX;
  l.maxLabelX = l.barX + l.barW - maxW;
  return l;
}

bool drawHeatmapLegend(RgbaImage image, const HeatmapLegend& legend) {
  const auto layout = heatmapLegendLayout(image.width, image.height, legend);
  if (!layout || !image.rgba) return false;
  const LegendLayout& l = *layout;
  fill(image, l.boxX, l.boxY, l.boxW, l.boxH, kBox);
  // Column x of the bar shows the value at its centre: (x + 0.5) / barW of the way min -> max.
  for (int x = 0; x < l.barW; ++x)
    fill(image, l.barX + x, l.barY, 1, l.barH,
         heatmapLegendColor((float(x) + 0.5f) / float(l.barW)));
  text(image, l.minLabelX, l.labelY, legendMinLabel(legend));
  text(image, l.maxLabelX, l.labelY, legendMaxLabel(legend));
  return true;
}

}  // namespace bl::render
