#pragma once
// How things look: strokes, point clouds, markers. Plain structs with defaults.
#include "viz/image.hpp"
#include "viz/palette.hpp"

namespace umbra::viz {

struct LineStyle {
  Rgb color = palette::series(0);
  double width_px = 2.0;
  double alpha = 1.0;  ///< opacity in [0, 1]
};

/// A point cloud: many small discs blended over each other (density shows as darkness).
struct PointStyle {
  Rgb color = palette::kMapPoints;
  double radius_px = 1.0;  ///< below 0.75 a point is a single pixel
  double alpha = 0.5;
};

enum class MarkerShape { kDisc, kSquare, kDiamond, kTriangle, kCross, kPlus };

/// A marker `size_px` across, filled, with an outline (outline_px = 0 for none).
/// kCross and kPlus are strokes of width max(outline_px, size_px / 5) in the fill colour.
struct MarkerStyle {
  MarkerShape shape = MarkerShape::kDisc;
  double size_px = 10.0;
  Rgb fill = palette::series(0);
  Rgb outline = palette::kWhite;
  double outline_px = 1.5;
  double alpha = 1.0;
};

}  // namespace umbra::viz
