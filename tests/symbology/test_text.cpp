// Text: FreeType + B612 rasterised into one atlas, laid out as pixel quads.
#include <gtest/gtest.h>

#include <cmath>

#include "svs/symbology/text.h"

using namespace svs::symbology;

namespace {
const Font& font18() {
  static const Font font = [] {
    auto f = Font::load(kDefaultFontPath, 18);
    if (!f) ADD_FAILURE() << f.error().message;
    return std::move(*f);
  }();
  return font;
}
}  // namespace

TEST(Text, LoadsB612AndPacksEveryPrintableGlyphIntoTheAtlas) {
  const Font& font = font18();
  ASSERT_TRUE(font.atlas());
  const GlyphAtlas& atlas = *font.atlas();
  EXPECT_GT(atlas.width_px, 0);
  EXPECT_EQ(atlas.coverage.size(), static_cast<std::size_t>(atlas.width_px * atlas.height_px));
  for (char c = '!'; c <= '~'; ++c) {
    const GlyphMetrics* m = font.glyph(c);
    ASSERT_NE(m, nullptr) << c;
    ASSERT_GT(m->width_px, 0) << c;
    ASSERT_LE(m->atlas_x + m->width_px, atlas.width_px) << c;
    ASSERT_LE(m->atlas_y + m->height_px, atlas.height_px) << c;
    int inked = 0;
    for (int y = 0; y < m->height_px; ++y)
      for (int x = 0; x < m->width_px; ++x)
        inked += atlas.coverage[static_cast<std::size_t>((m->atlas_y + y) * atlas.width_px + m->atlas_x + x)] > 128;
    EXPECT_GT(inked, 0) << "glyph '" << c << "' has no ink in its atlas rectangle";
  }
  EXPECT_EQ(font.glyph('\n'), nullptr);
  // Capitals of an 18 px font stand about 13 px tall.
  EXPECT_NEAR(font.ascender_px(), 13.0f, 2.5f);
}

TEST(Text, MissingFontFileIsAnErrorValue) {
  auto f = Font::load("/nonexistent/font.otf", 18);
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().message.find("/nonexistent/font.otf"), std::string::npos);
  EXPECT_FALSE(Font::load(kDefaultFontPath, 1).ok());
}

TEST(Text, MonospaceDigitsAdvanceEquallyAndAnchorsPlaceTheString) {
  const Font& font = font18();
  EXPECT_FLOAT_EQ(font.measure("1111"), font.measure("8888"));
  const float w = font.measure("1234");
  EXPECT_GT(w, 30.0f);
  const auto left = font.layout("1234", 100.0f, 50.0f, Anchor::kLeft);
  const auto centre = font.layout("1234", 100.0f, 50.0f, Anchor::kCentre);
  const auto right = font.layout("1234", 100.0f, 50.0f, Anchor::kRight);
  ASSERT_EQ(left.size(), 4u);
  ASSERT_EQ(centre.size(), 4u);
  for (std::size_t i = 1; i < left.size(); ++i) EXPECT_GT(left[i].x0, left[i - 1].x0);
  EXPECT_NEAR(left.front().x0, 100.0f, 3.0f);
  EXPECT_NEAR(right.back().x1, 100.0f, 3.0f);
  EXPECT_NEAR((centre.front().x0 + centre.back().x1) / 2.0f, 100.0f, 3.0f);
  // Digits sit on the baseline: bottoms at y = 50, tops a capital height above.
  for (const auto& q : left) {
    EXPECT_NEAR(q.y1, 50.0f, 1.5f);
    EXPECT_LT(q.y0, 40.0f);
  }
  EXPECT_TRUE(font.layout(" ", 0, 0, Anchor::kLeft).empty());  // a space has no ink
}

TEST(Text, QuadsSampleTheirGlyphsAtlasRectangleAndScale) {
  const Font& font = font18();
  const auto quads = font.layout("A", 10.0f, 30.0f, Anchor::kLeft);
  ASSERT_EQ(quads.size(), 1u);
  const GlyphMetrics* m = font.glyph('A');
  const auto& atlas = *font.atlas();
  EXPECT_FLOAT_EQ(quads[0].u0 * static_cast<float>(atlas.width_px), static_cast<float>(m->atlas_x));
  EXPECT_FLOAT_EQ(quads[0].v1 * static_cast<float>(atlas.height_px), static_cast<float>(m->atlas_y + m->height_px));
  EXPECT_FLOAT_EQ(quads[0].x1 - quads[0].x0, static_cast<float>(m->width_px));
  const auto doubled = font.layout("A", 10.0f, 30.0f, Anchor::kLeft, 2.0f);
  EXPECT_FLOAT_EQ(doubled[0].x1 - doubled[0].x0, 2.0f * static_cast<float>(m->width_px));
  // Centred layout puts the capital's middle on the given line.
  const auto c = font.layout_centred("H", 10.0f, 100.0f, Anchor::kLeft);
  EXPECT_NEAR((c[0].y0 + c[0].y1) / 2.0f, 100.0f, 1.5f);
}
