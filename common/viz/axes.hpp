#pragma once
// The frame the plot panels share: a title above, y tick labels and y label on the
// left, x tick labels and x label below, grid lines under the data, frame and ticks
// over it. Panels draw their data into a separate image of the plot rectangle (so it
// clips there) and blit it in between.
#include <string>

#include "viz/font.hpp"
#include "viz/image.hpp"
#include "viz/raster.hpp"
#include "viz/ticks.hpp"

namespace umbra::viz {

struct AxesText {
  std::string title, x_label, y_label;
  int font_scale = 2;
};

/// Linear value -> pixel map along one axis (pixels of the plot image).
struct AxisMap {
  double v0 = 0.0, v1 = 1.0;  ///< values at the two ends
  double p0 = 0.0, p1 = 1.0;  ///< pixels at the two ends
  double to_pixel(double v) const { return p0 + (v - v0) * (p1 - p0) / (v1 - v0); }
};

struct AxesLayout {
  PixelRect area;  ///< the whole panel
  PixelRect plot;  ///< the data rectangle, inside the frame
};

/// Nice ticks over [lo, hi] with as many labels as fit along `length_px` (at most 8):
/// horizontal labels need their width plus a gap, vertical ones three capital heights.
Ticks axis_ticks(double lo, double hi, int length_px, int font_scale, bool horizontal);
/// Widest tick label of `ticks` in pixels.
int tick_label_width(const Ticks& ticks, int font_scale);
/// Room for title, labels and ticks around the data rectangle.
AxesLayout layout_axes(const PixelRect& area, const AxesText& text, int y_tick_width_px);
/// Grid lines at the ticks, into the plot image (before the data).
void draw_grid(Image& plot, const AxisMap& x, const Ticks& x_ticks, const AxisMap& y, const Ticks& y_ticks);
/// Frame, tick marks, tick labels, axis labels and title around layout.plot (after the data).
void draw_axes_frame(Image& image, const AxesLayout& layout, const AxisMap& x, const Ticks& x_ticks, const AxisMap& y,
                     const Ticks& y_ticks, const AxesText& text);
/// Copies `source` into `target` with its top-left corner at (x, y), clipped.
void blit(Image& target, const Image& source, int x, int y);

}  // namespace umbra::viz
