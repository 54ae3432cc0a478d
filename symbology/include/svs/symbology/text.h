// svs/symbology/text.h — text for the symbology: a font rasterised once by
// FreeType into a glyph atlas (printable ASCII, which is all a PFD writes), and
// layout of strings into glyph quads in pixels. Pure CPU; the display uploads
// the atlas as a texture and draws the quads.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "svs/core/result.h"
#include "svs/symbology/overlay.h"

namespace svs::symbology {

// The B612 family (Airbus' cockpit font, Debian fonts-b612).
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/opentype/b612/B612Mono-Regular.otf";

enum class Anchor { kLeft, kCentre, kRight };

struct GlyphMetrics {
  int atlas_x = 0, atlas_y = 0;      // top-left of the bitmap in the atlas
  int width_px = 0, height_px = 0;   // bitmap size
  int bearing_x_px = 0;              // pen to bitmap left
  int bearing_y_px = 0;              // baseline to bitmap top (up positive)
  float advance_px = 0.0f;
};

class Font {
 public:
  // Rasterises the printable ASCII glyphs of the font file at pixel_size and
  // releases FreeType; a missing or unreadable file is an error value.
  static Result<Font> load(const std::string& path, int pixel_size);

  int pixel_size() const { return pixel_size_; }
  float ascender_px() const { return ascender_px_; }      // baseline to the top of capitals
  const std::shared_ptr<const GlyphAtlas>& atlas() const { return atlas_; }
  const GlyphMetrics* glyph(char c) const;

  // Width of the string in pixels at scale (1 = the rasterised size).
  float measure(std::string_view text, float scale = 1.0f) const;
  // Quads for text whose baseline passes through baseline_y; x is the left end,
  // centre or right end per anchor. Characters outside the atlas are skipped.
  std::vector<GlyphQuad> layout(std::string_view text, float x, float baseline_y, Anchor anchor,
                                float scale = 1.0f) const;
  // Same, placed so that capitals are centred vertically on centre_y.
  std::vector<GlyphQuad> layout_centred(std::string_view text, float x, float centre_y, Anchor anchor,
                                        float scale = 1.0f) const;

 private:
  int pixel_size_ = 0;
  float ascender_px_ = 0.0f;
  std::vector<GlyphMetrics> glyphs_;  // index c - 32
  std::shared_ptr<const GlyphAtlas> atlas_;
};

}  // namespace svs::symbology
