#pragma once
// A boxed legend inside a plot: one row per labelled item, a sample of its style and
// its label. kAuto puts it in the corner where it hides the least of what is drawn.
#include <string>
#include <vector>

#include "viz/image.hpp"
#include "viz/raster.hpp"
#include "viz/style.hpp"

namespace umbra::viz {

/// kAuto: the corner hiding the least; kAutoTop: the same among the top corners.
enum class LegendPlacement { kAuto, kAutoTop, kTopLeft, kTopRight, kBottomLeft, kBottomRight, kNone };

struct LegendEntry {
  enum class Kind { kLine, kPoints, kMarker };
  Kind kind = Kind::kLine;
  std::string label;
  LineStyle line;
  PointStyle points;
  MarkerStyle marker;
};

/// Where a legend goes in a plot image and what it would hide.
struct LegendLayout {
  PixelRect box;        ///< empty: nothing to draw
  long ink_under = 0;   ///< drawn pixels (not background, not grid) under the box
  bool top = true;      ///< in a top corner
};

/// Chooses the box (pixel coordinates of `plot`). kAuto takes the corner hiding the
/// least ink, never one overlapping `keep_clear` (a scale bar) unless all do.
LegendLayout place_legend(const Image& plot, const std::vector<LegendEntry>& entries, LegendPlacement placement,
                          int font_scale, Rgb background, const std::vector<PixelRect>& keep_clear = {});
/// Draws the legend into its box.
void draw_legend(Image& plot, const std::vector<LegendEntry>& entries, const LegendLayout& layout, int font_scale,
                 Rgb background);
/// Both in one; returns the box drawn (empty when there is nothing to show or kNone).
PixelRect draw_legend(Image& plot, const std::vector<LegendEntry>& entries, LegendPlacement placement, int font_scale,
                      Rgb background, const std::vector<PixelRect>& keep_clear = {});

}  // namespace umbra::viz
