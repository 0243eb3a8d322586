#pragma once
// A figure: a title, panels stacked top to bottom, an optional footer line (source,
// tool, version). The usual way to make a picture:
//
//   viz::Figure fig(1200, "intel-map: mapper vs ground truth");
//   auto& map = fig.add_canvas();
//   map.add_points(scan_points, {palette::kMapPoints, 0.6, 0.35});
//   map.add_polyline(path, {palette::series(0), 2.0}, "mapper");
//   viz::TimeSeriesOptions eo;
//   eo.y_label = "error [m]";
//   auto& err = fig.add_time_series(eo);
//   err.add_series(t, e, {palette::series(0)}, "mapper");
//   io::write_png("map.png", fig.render());
#include <memory>
#include <string>
#include <vector>

#include "viz/canvas2d.hpp"
#include "viz/image.hpp"
#include "viz/panel.hpp"
#include "viz/time_series.hpp"

namespace umbra::viz {

class Figure {
 public:
  explicit Figure(int width_px = 1200, std::string title = {});

  /// height_px <= 0: the panel's preferred height at the figure's width.
  Canvas2D& add_canvas(Canvas2DOptions options = {}, int height_px = 0);
  TimeSeriesPlot& add_time_series(TimeSeriesOptions options = {}, int height_px = 0);
  Panel& add_panel(std::unique_ptr<Panel> panel, int height_px = 0);
  void set_title(std::string title) { title_ = std::move(title); }
  void set_footer(std::string footer) { footer_ = std::move(footer); }
  /// Text size of the figure title and footer (panels have their own).
  void set_font_scale(int scale) { font_scale_ = scale; }

  int width() const { return width_; }
  Image render() const;

 private:
  struct Row {
    std::unique_ptr<Panel> panel;
    int height_px;
  };
  int width_;
  std::string title_, footer_;
  int font_scale_ = 2;
  std::vector<Row> rows_;
};

}  // namespace umbra::viz
