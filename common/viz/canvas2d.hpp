#pragma once
// A world-coordinate 2D canvas (x east, y north, metres) drawn with equal aspect:
// paths, point clouds, markers, circles and labels, fitted automatically to what was
// added (or to fixed bounds), with grid, metre ticks, a scale bar and a legend.
// Items draw in the order they were added: add clouds first, paths on top.
#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "viz/axes.hpp"
#include "viz/font.hpp"
#include "viz/legend.hpp"
#include "viz/panel.hpp"
#include "viz/style.hpp"

namespace umbra::viz {

/// An axis-aligned box in world coordinates; invalid (empty) until extended.
struct Bounds {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(HUGE_VAL);
  Eigen::Vector2d max = Eigen::Vector2d::Constant(-HUGE_VAL);

  bool valid() const { return min.x() <= max.x() && min.y() <= max.y(); }
  void extend(const Eigen::Vector2d& p);
  void extend(const Bounds& b);
  Eigen::Vector2d size() const { return valid() ? Eigen::Vector2d(max - min) : Eigen::Vector2d::Zero(); }
  Eigen::Vector2d centre() const { return 0.5 * (min + max); }
};

/// World -> pixel map with equal scale on both axes (world y up, image y down).
struct Viewport {
  double px_per_m = 1.0;
  Eigen::Vector2d world_centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d pixel_centre = Eigen::Vector2d::Zero();

  Eigen::Vector2d to_pixel(const Eigen::Vector2d& world) const;
  Eigen::Vector2d to_world(const Eigen::Vector2d& pixel) const;
  /// The world box that maps onto a width x height pixel image.
  Bounds visible(int width_px, int height_px) const;
  /// Fits `world` (centred) into a width x height image.
  static Viewport fit(const Bounds& world, int width_px, int height_px);
};

struct Canvas2DOptions {
  std::string title;
  std::string x_label = "east [m]";
  std::string y_label = "north [m]";
  bool grid = true;
  bool scale_bar = true;
  LegendPlacement legend = LegendPlacement::kAuto;
  double padding_fraction = 0.04;  ///< empty border around the content, of its larger extent
  double min_extent_m = 1.0;       ///< the view never shows less than this across
  int font_scale = 2;
  Rgb background = palette::kWhite;
};

class Canvas2D : public Panel {
 public:
  explicit Canvas2D(Canvas2DOptions options = {});

  Canvas2DOptions& options() { return options_; }
  const Canvas2DOptions& options() const { return options_; }

  void add_polyline(std::vector<Eigen::Vector2d> points, const LineStyle& style, std::string label = {});
  void add_points(std::vector<Eigen::Vector2d> points, const PointStyle& style, std::string label = {});
  void add_marker(const Eigen::Vector2d& at, const MarkerStyle& style, std::string label = {});
  /// A circle of radius_m in world units (e.g. an uncertainty or a search radius).
  void add_circle(const Eigen::Vector2d& centre, double radius_m, const LineStyle& style, std::string label = {});
  /// Text anchored at a world point (left, middle of the capitals), offset by pixels.
  void add_text(const Eigen::Vector2d& at, std::string text, const TextStyle& style = {},
                const Eigen::Vector2i& offset_px = Eigen::Vector2i(6, 0));

  /// Fixes the view instead of fitting it to the content.
  void set_view(const Bounds& world) { view_ = world; }
  /// The box of everything added (non-finite points ignored).
  const Bounds& content_bounds() const { return content_; }
  bool empty() const { return items_.empty(); }

  void render(Image& image, const PixelRect& area) const override;
  int preferred_height(int width_px) const override;
  /// Renders alone into a new image.
  Image render(int width_px, int height_px) const;

 private:
  struct Item {
    enum class Kind { kPolyline, kPoints, kMarker, kCircle, kText };
    Kind kind = Kind::kPolyline;
    std::vector<Eigen::Vector2d> points;  ///< world; one for markers, circles and text
    LineStyle line;
    PointStyle cloud;
    MarkerStyle marker;
    TextStyle text_style;
    double radius_m = 0.0;
    std::string text, label;
    Eigen::Vector2i offset_px = Eigen::Vector2i::Zero();
  };
  Bounds view_bounds() const;
  /// Layout, view and ticks for drawing `world` into `area`.
  struct Frame {
    AxesLayout layout;
    Viewport view;
    Ticks x_ticks, y_ticks;
    AxisMap x_map, y_map;
  };
  Frame frame_for(const PixelRect& area, const Bounds& world) const;
  void draw_items(Image& plot, const Viewport& view) const;
  /// The scale bar's box in the bottom-left (or bottom-right) corner; empty if none.
  PixelRect scale_bar_box(const Image& plot, const Viewport& view, bool right) const;
  void draw_scale_bar(Image& plot, const Viewport& view, const PixelRect& box) const;
  std::vector<LegendEntry> legend_entries() const;

  Canvas2DOptions options_;
  std::vector<Item> items_;
  Bounds content_;
  std::optional<Bounds> view_;
};

}  // namespace umbra::viz
