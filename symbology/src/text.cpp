#include "svs/symbology/text.h"

#include <algorithm>
#include <cmath>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace svs::symbology {
namespace {

constexpr char kFirst = 32;
constexpr char kLast = 126;
// Empty texels between glyphs: bilinear sampling does not bleed, and a quad grown
// by kGlyphMarginPx and dilated by the halo (the overlay pass) samples no neighbour.
constexpr int kPaddingPx = 2 * static_cast<int>(kGlyphMarginPx) + 2;

// FreeType's handles, released on every path out of load().
struct FreeType {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~FreeType() {
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

}  // namespace

Result<Font> Font::load(const std::string& path, int pixel_size) {
  if (pixel_size < 4 || pixel_size > 256) {
    return make_error(ErrorCode::kRange, "font pixel size " + std::to_string(pixel_size) + " outside [4, 256]");
  }
  FreeType ft;
  if (FT_Init_FreeType(&ft.library) != 0) return make_error(ErrorCode::kIo, "FreeType did not initialise");
  if (FT_New_Face(ft.library, path.c_str(), 0, &ft.face) != 0) {
    return make_error(ErrorCode::kIo, "cannot load font " + path);
  }
  if (FT_Set_Pixel_Sizes(ft.face, 0, static_cast<FT_UInt>(pixel_size)) != 0) {
    return make_error(ErrorCode::kFormat, "font " + path + " has no size " + std::to_string(pixel_size));
  }

  // Shelf packing into a fixed-width atlas: glyphs left to right, a new row
  // when one is full. 95 glyphs fit in a few rows at PFD sizes.
  const int cell = pixel_size * 2;
  const int atlas_w = 16 * (cell / 2 + 2 * kPaddingPx) + 64;
  struct Bitmap {
    std::vector<std::uint8_t> pixels;
    int w = 0, h = 0;
  };
  std::vector<Bitmap> bitmaps;
  Font font;
  font.pixel_size_ = pixel_size;
  int pen_x = kPaddingPx, pen_y = kPaddingPx, row_h = 0;
  for (char c = kFirst; c <= kLast; ++c) {
    if (FT_Load_Char(ft.face, static_cast<FT_ULong>(c), FT_LOAD_RENDER) != 0) {
      return make_error(ErrorCode::kFormat, std::string("font ") + path + " cannot render '" + c + "'");
    }
    const FT_GlyphSlot g = ft.face->glyph;
    Bitmap bm;
    bm.w = static_cast<int>(g->bitmap.width);
    bm.h = static_cast<int>(g->bitmap.rows);
    bm.pixels.resize(static_cast<std::size_t>(bm.w) * static_cast<std::size_t>(bm.h));
    for (int y = 0; y < bm.h; ++y) {
      const unsigned char* row = g->bitmap.buffer + static_cast<std::ptrdiff_t>(y) * g->bitmap.pitch;
      std::copy(row, row + bm.w, bm.pixels.begin() + static_cast<std::ptrdiff_t>(y) * bm.w);
    }
    if (pen_x + bm.w + kPaddingPx > atlas_w) {
      pen_x = kPaddingPx;
      pen_y += row_h + kPaddingPx;
      row_h = 0;
    }
    GlyphMetrics m;
    m.atlas_x = pen_x;
    m.atlas_y = pen_y;
    m.width_px = bm.w;
    m.height_px = bm.h;
    m.bearing_x_px = g->bitmap_left;
    m.bearing_y_px = g->bitmap_top;
    m.advance_px = static_cast<float>(g->advance.x) / 64.0f;
    font.glyphs_.push_back(m);
    pen_x += bm.w + kPaddingPx;
    row_h = std::max(row_h, bm.h);
    bitmaps.push_back(std::move(bm));
  }
  auto atlas = std::make_shared<GlyphAtlas>();
  atlas->width_px = atlas_w;
  atlas->height_px = pen_y + row_h + kPaddingPx;
  atlas->coverage.assign(static_cast<std::size_t>(atlas->width_px) * static_cast<std::size_t>(atlas->height_px), 0);
  for (std::size_t i = 0; i < bitmaps.size(); ++i) {
    const GlyphMetrics& m = font.glyphs_[i];
    for (int y = 0; y < m.height_px; ++y) {
      std::copy_n(bitmaps[i].pixels.begin() + static_cast<std::ptrdiff_t>(y) * m.width_px, m.width_px,
                  atlas->coverage.begin() + static_cast<std::ptrdiff_t>(m.atlas_y + y) * atlas->width_px + m.atlas_x);
    }
  }
  font.atlas_ = std::move(atlas);
  const GlyphMetrics* h = font.glyph('H');
  font.ascender_px_ = h != nullptr ? static_cast<float>(h->bearing_y_px) : static_cast<float>(pixel_size) * 0.7f;
  return font;
}

const GlyphMetrics* Font::glyph(char c) const {
  if (c < kFirst || c > kLast || glyphs_.empty()) return nullptr;
  return &glyphs_[static_cast<std::size_t>(c - kFirst)];
}

float Font::measure(std::string_view text, float scale) const {
  float w = 0.0f;
  for (char c : text) {
    if (const GlyphMetrics* m = glyph(c)) w += m->advance_px;
  }
  return w * scale;
}

std::vector<GlyphQuad> Font::layout(std::string_view text, float x, float baseline_y, Anchor anchor,
                                    float scale) const {
  std::vector<GlyphQuad> quads;
  if (!atlas_) return quads;
  float pen = x;
  if (anchor == Anchor::kCentre) pen -= measure(text, scale) / 2.0f;
  if (anchor == Anchor::kRight) pen -= measure(text, scale);
  pen = std::round(pen);  // whole pixels keep unscaled glyphs crisp
  baseline_y = std::round(baseline_y);
  const float aw = static_cast<float>(atlas_->width_px), ah = static_cast<float>(atlas_->height_px);
  for (char c : text) {
    const GlyphMetrics* m = glyph(c);
    if (m == nullptr) continue;
    if (m->width_px > 0 && m->height_px > 0) {
      GlyphQuad q;
      q.x0 = pen + static_cast<float>(m->bearing_x_px) * scale;
      q.y0 = baseline_y - static_cast<float>(m->bearing_y_px) * scale;
      q.x1 = q.x0 + static_cast<float>(m->width_px) * scale;
      q.y1 = q.y0 + static_cast<float>(m->height_px) * scale;
      q.u0 = static_cast<float>(m->atlas_x) / aw;
      q.v0 = static_cast<float>(m->atlas_y) / ah;
      q.u1 = static_cast<float>(m->atlas_x + m->width_px) / aw;
      q.v1 = static_cast<float>(m->atlas_y + m->height_px) / ah;
      quads.push_back(q);
    }
    pen += m->advance_px * scale;
  }
  return quads;
}

std::vector<GlyphQuad> Font::layout_centred(std::string_view text, float x, float centre_y, Anchor anchor,
                                            float scale) const {
  return layout(text, x, centre_y + ascender_px_ * scale / 2.0f, anchor, scale);
}

}  // namespace svs::symbology
