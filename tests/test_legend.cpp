// The heatmap legend (core/render/legend.h): the bar's pixels are the ramp's colours at their
// positions, the labels are drawn where the layout says, nothing outside the box changes, and a
// too small image is left alone.
#include <gtest/gtest.h>

#include <vector>

#include "core/render/legend.h"

using namespace bl;
using namespace bl::render;

namespace {

struct TestImage {
  int w, h;
  std::vector<uint8_t> rgba;
  TestImage(int width, int height) : w(width), h(height), rgba(size_t(w) * size_t(h) * 4, 77) {}
  RgbaImage view() { return {w, h, rgba.data()}; }
  Rgb8 at(int x, int y) const {
    const uint8_t* p = &rgba[(size_t(y) * size_t(w) + size_t(x)) * 4];
    return {p[0], p[1], p[2]};
  }
};

int whitePixels(const TestImage& im, int x0, int y0, int w, int h) {
  int n = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) n += im.at(x, y) == Rgb8{255, 255, 255};
  return n;
}

}  // namespace

TEST(HeatmapLegend, OnlyTheHeatmapViewsHaveOne) {
  ASSERT_TRUE(heatmapLegend(View::Steps));
  EXPECT_EQ(heatmapLegend(View::Steps)->max, kStepsHeatmapScale);
  ASSERT_TRUE(heatmapLegend(View::Edits));
  EXPECT_EQ(heatmapLegend(View::Edits)->max, kEditsHeatmapScale);
  for (View v : {View::Shaded, View::Normals, View::Depth, View::Bricks, View::Albedo})
    EXPECT_FALSE(heatmapLegend(v)) << viewName(v);
  EXPECT_EQ(legendMinLabel(*heatmapLegend(View::Steps)), "0");
  EXPECT_EQ(legendMaxLabel(*heatmapLegend(View::Steps)), "48+");
  EXPECT_EQ(legendMaxLabel(*heatmapLegend(View::Edits)), "64+");
}

// The ramp's documented stops (docs/FORMATS.md): black, blue, cyan, yellow, red, white at
// 0, 1/5, ..., 1, stored without the sRGB curve.
TEST(HeatmapLegend, RampStops) {
  EXPECT_EQ(heatmapLegendColor(0.0f), (Rgb8{0, 0, 0}));
  EXPECT_EQ(heatmapLegendColor(0.2f), (Rgb8{26, 51, 230}));
  EXPECT_EQ(heatmapLegendColor(0.4f), (Rgb8{26, 217, 230}));
  EXPECT_EQ(heatmapLegendColor(0.6f), (Rgb8{242, 230, 26}));
  EXPECT_EQ(heatmapLegendColor(0.8f), (Rgb8{242, 38, 13}));
  EXPECT_EQ(heatmapLegendColor(1.0f), (Rgb8{255, 255, 255}));
  EXPECT_EQ(heatmapLegendColor(2.0f), (Rgb8{255, 255, 255}));  // saturates
}

TEST(HeatmapLegend, BarPixelsAreTheRamp) {
  TestImage im(320, 240);
  const HeatmapLegend legend = *heatmapLegend(View::Steps);
  ASSERT_TRUE(drawHeatmapLegend(im.view(), legend));
  const LegendLayout l = *heatmapLegendLayout(320, 240, legend);
  EXPECT_EQ(l.barW, 256);
  EXPECT_EQ(l.boxY + l.boxH, 240 - 8);  // bottom-left corner, 8 pixels in
  EXPECT_EQ(l.boxX, 8);
  for (int x : {0, 1, 51, 102, 128, 200, 254, 255})
    for (int y : {l.barY, l.barY + l.barH - 1}) {
      SCOPED_TRACE(x);
      EXPECT_EQ(im.at(l.barX + x, y), heatmapLegendColor((float(x) + 0.5f) / float(l.barW)));
    }
  // The ends: near black at the left, near white at the right.
  EXPECT_LE(im.at(l.barX, l.barY).b, 10);
  EXPECT_GE(im.at(l.barX + l.barW - 1, l.barY).g, 240);
}

TEST(HeatmapLegend, LabelsArePresent) {
  TestImage im(320, 240);
  const HeatmapLegend legend = *heatmapLegend(View::Edits);
  ASSERT_TRUE(drawHeatmapLegend(im.view(), legend));
  const LegendLayout l = *heatmapLegendLayout(320, 240, legend);
  // "0": a 3 x 5 glyph with 12 of 15 font pixels set, each 2 x 2 pixels.
  EXPECT_EQ(whitePixels(im, l.minLabelX, l.labelY, kLegendGlyphW, kLegendGlyphH), 12 * 4);
  // "64+": 3 glyphs, right-aligned with the bar's end.
  const int maxW = 3 * kLegendGlyphW;
  EXPECT_EQ(l.maxLabelX + maxW - kLegendGlyphScale, l.barX + l.barW);
  // 6: 12 pixels, 4: 9, +: 5.
  EXPECT_EQ(whitePixels(im, l.maxLabelX, l.labelY, maxW, kLegendGlyphH), (12 + 9 + 5) * 4);
  // Between the labels: the box colour only.
  EXPECT_EQ(whitePixels(im, l.minLabelX + kLegendGlyphW, l.labelY, 100, kLegendGlyphH), 0);
}

TEST(HeatmapLegend, OnlyTheBoxChanges) {
  TestImage im(200, 100);
  const HeatmapLegend legend = *heatmapLegend(View::Steps);
  ASSERT_TRUE(drawHeatmapLegend(im.view(), legend));
  const LegendLayout l = *heatmapLegendLayout(200, 100, legend);
  EXPECT_EQ(l.barW, 200 - 16 - 8);  // narrower than 256: the image's width less the margins
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      const bool inside = x >= l.boxX && x < l.boxX + l.boxW && y >= l.boxY && y < l.boxY + l.boxH;
      if (!inside) {
        ASSERT_EQ(im.at(x, y), (Rgb8{77, 77, 77})) << x << "," << y;
      }
    }
}

TEST(HeatmapLegend, TooSmallImagesAreLeftAlone) {
  TestImage im(60, 40);
  EXPECT_FALSE(drawHeatmapLegend(im.view(), *heatmapLegend(View::Steps)));
  for (uint8_t v : im.rgba) ASSERT_EQ(v, 77);
}
