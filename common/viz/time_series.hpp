#pragma once
// A time-series panel: x = time (or any abscissa), y = value, with ticks, grid, axis
// labels and a legend. A non-finite value breaks its line (e.g. no estimate there).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "viz/axes.hpp"
#include "viz/legend.hpp"
#include "viz/panel.hpp"
#include "viz/style.hpp"

namespace umbra::viz {

struct TimeSeriesOptions {
  std::string title;
  std::string x_label = "time [s]";
  std::string y_label;
  bool grid = true;
  bool y_from_zero = true;  ///< include 0 in the automatic y range (errors, distances)
  double headroom_fraction = 0.06;  ///< empty space above the largest value
  /// With kAuto / kAutoTop (and no fixed y range) the top is raised when the legend
  /// would hide data.
  LegendPlacement legend = LegendPlacement::kAutoTop;
  int font_scale = 2;
  Rgb background = palette::kWhite;
};

class TimeSeriesPlot : public Panel {
 public:
  explicit TimeSeriesPlot(TimeSeriesOptions options = {});

  TimeSeriesOptions& options() { return options_; }
  const TimeSeriesOptions& options() const { return options_; }

  /// x and value must have the same length (the shorter length is used otherwise).
  void add_series(std::vector<double> x, std::vector<double> value, const LineStyle& style, std::string label = {});
  /// A horizontal reference line across the plot (thresholds, targets).
  void add_horizontal_line(double value, const LineStyle& style, std::string label = {});
  /// Fixes an axis range instead of fitting it to the data.
  void set_x_range(double lo, double hi) { x_range_ = std::make_pair(lo, hi); }
  void set_y_range(double lo, double hi) { y_range_ = std::make_pair(lo, hi); }

  void render(Image& image, const PixelRect& area) const override;
  int preferred_height(int width_px) const override;
  Image render(int width_px, int height_px) const;

 private:
  struct Series {
    std::vector<double> x, value;
    LineStyle style;
    std::string label;
  };
  struct Level {
    double value;
    LineStyle style;
    std::string label;
  };
  struct YLimits {
    double lo, hi;   ///< the axis
    double data_hi;  ///< the largest value drawn
  };
  /// Layout, ticks and maps for given axis ranges.
  struct Frame {
    AxesLayout layout;
    Ticks x_ticks, y_ticks;
    AxisMap x_map, y_map;
  };
  std::pair<double, double> x_limits() const;
  YLimits y_limits() const;
  Frame frame_for(const PixelRect& area, std::pair<double, double> x, std::pair<double, double> y) const;
  Image draw_data(const Frame& f) const;
  std::vector<LegendEntry> legend_entries() const;

  TimeSeriesOptions options_;
  std::vector<Series> series_;
  std::vector<Level> levels_;
  std::optional<std::pair<double, double>> x_range_, y_range_;
};

}  // namespace umbra::viz
