#pragma once
// Anti-aliased drawing in pixel coordinates: x right, y down, pixel (i, j) covers
// [i, i + 1) x [j, j + 1). Shapes are rendered as coverage and blended once, so a
// semi-transparent polyline has even opacity along its whole length, joints included.
// Everything clips to the image; non-finite coordinates are skipped.
#include <Eigen/Core>
#include <vector>

#include "viz/image.hpp"
#include "viz/style.hpp"

namespace umbra::viz {

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  int right() const { return x + width; }
  int bottom() const { return y + height; }
  bool empty() const { return width <= 0 || height <= 0; }
  /// Shrunk by d on every side (grown for negative d).
  PixelRect inset(int d) const { return {x + d, y + d, width - 2 * d, height - 2 * d}; }
};

void draw_line(Image& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgb color, double width_px = 1.0,
               double alpha = 1.0);
/// Consecutive points joined with round joins; a non-finite point breaks the line.
void draw_polyline(Image& image, const std::vector<Eigen::Vector2d>& points, Rgb color, double width_px = 1.0,
                   double alpha = 1.0, bool closed = false);
void fill_disc(Image& image, const Eigen::Vector2d& centre, double radius_px, Rgb color, double alpha = 1.0);
void draw_ring(Image& image, const Eigen::Vector2d& centre, double radius_px, Rgb color, double width_px = 1.0,
               double alpha = 1.0);
/// Even-odd fill, 4x4 supersampled edges.
void fill_polygon(Image& image, const std::vector<Eigen::Vector2d>& corners, Rgb color, double alpha = 1.0);
/// One point of a cloud: a blended disc, or a single blended pixel when radius_px < 0.75.
void draw_dot(Image& image, const Eigen::Vector2d& centre, double radius_px, Rgb color, double alpha);

/// A marker MarkerStyle::size_px across, centred on `centre`.
void draw_marker(Image& image, const Eigen::Vector2d& centre, const MarkerStyle& style);

/// Integer rectangles (no anti-aliasing needed).
void fill_rect(Image& image, const PixelRect& rect, Rgb color, double alpha = 1.0);
void draw_rect(Image& image, const PixelRect& rect, Rgb color, int width_px = 1);

}  // namespace umbra::viz
