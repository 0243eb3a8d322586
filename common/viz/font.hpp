#pragma once
// A tiny built-in bitmap font (5x9 glyph cells: 7 rows above the baseline, 2 below;
// printable ASCII and the degree sign), drawn at an integer scale. Enough for titles,
// legends, axis ticks and scale bars without any font file.
#include <string>

#include "viz/image.hpp"
#include "viz/palette.hpp"

namespace umbra::viz {

struct TextStyle {
  Rgb color = palette::kText;
  int scale = 2;      ///< pixels per font pixel (>= 1)
  bool bold = false;  ///< each glyph drawn twice, one pixel apart
  bool halo = false;  ///< a one-pixel outline in halo_color first (labels over busy maps)
  Rgb halo_color = palette::kWhite;
};

enum class HAlign { kLeft, kCenter, kRight };
/// kTop: top of the capitals; kMiddle: middle of the capitals; kBaseline; kBottom: below descenders.
enum class VAlign { kTop, kMiddle, kBaseline, kBottom };

/// Width of `text` in pixels (UTF-8; unknown characters count as one glyph).
int text_width(const std::string& text, const TextStyle& style = {});
/// Capital height (7 font pixels) and full line height (9 font pixels + 2 spacing).
int cap_height(const TextStyle& style = {});
int line_height(const TextStyle& style = {});

/// Draws `text` anchored at (x, y). Characters outside the font draw as '?'.
void draw_text(Image& image, int x, int y, const std::string& text, const TextStyle& style = {},
               HAlign h = HAlign::kLeft, VAlign v = VAlign::kTop);
/// The same turned 90 degrees counter-clockwise (reads bottom to top), for y-axis labels.
/// h aligns along the text (kLeft: starts at y and runs up; kCenter: centred on y), v across
/// it (kTop: the tops of the letters, which face left, at x; kBottom: the descenders at x).
void draw_text_vertical(Image& image, int x, int y, const std::string& text, const TextStyle& style = {},
                        HAlign h = HAlign::kCenter, VAlign v = VAlign::kTop);

}  // namespace umbra::viz
