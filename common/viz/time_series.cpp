#include "viz/time_series.hpp"

#include <algorithm>
#include <cmath>

#include "viz/ticks.hpp"

namespace umbra::viz {
namespace {

/// [lo, hi] widened so that hi > lo.
std::pair<double, double> non_empty(double lo, double hi) {
  if (!(lo <= hi)) return {0.0, 1.0};
  if (hi > lo) return {lo, hi};
  const double d = std::max(1.0, std::abs(lo) * 0.1);
  return {lo - d, hi + d};
}

}  // namespace

TimeSeriesPlot::TimeSeriesPlot(TimeSeriesOptions options) : options_(std::move(options)) {}

void TimeSeriesPlot::add_series(std::vector<double> x, std::vector<double> value, const LineStyle& style,
                                std::string label) {
  const std::size_t n = std::min(x.size(), value.size());
  x.resize(n), value.resize(n);
  series_.push_back({std::move(x), std::move(value), style, std::move(label)});
}

void TimeSeriesPlot::add_horizontal_line(double value, const LineStyle& style, std::string label) {
  levels_.push_back({value, style, std::move(label)});
}

std::pair<double, double> TimeSeriesPlot::x_limits() const {
  if (x_range_) return non_empty(x_range_->first, x_range_->second);
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const auto& s : series_)
    for (double x : s.x)
      if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  return non_empty(lo, hi);
}

TimeSeriesPlot::YLimits TimeSeriesPlot::y_limits() const {
  double lo = options_.y_from_zero ? 0.0 : HUGE_VAL, hi = options_.y_from_zero ? 0.0 : -HUGE_VAL;
  for (const auto& s : series_)
    for (std::size_t k = 0; k < s.value.size(); ++k)
      if (std::isfinite(s.value[k]) && std::isfinite(s.x[k])) lo = std::min(lo, s.value[k]), hi = std::max(hi, s.value[k]);
  for (const auto& l : levels_)
    if (std::isfinite(l.value)) lo = std::min(lo, l.value), hi = std::max(hi, l.value);
  if (y_range_) {
    const auto [a, b] = non_empty(y_range_->first, y_range_->second);
    return {a, b, hi};
  }
  if (options_.y_from_zero && lo == 0.0 && hi == 0.0) hi = 1.0;  // all zero: show 0 .. 1
  const auto [a, b] = non_empty(lo, hi);
  const double room = options_.headroom_fraction * (b - a);
  return {options_.y_from_zero && a >= 0.0 ? a : a - room, b + room, b};
}

std::vector<LegendEntry> TimeSeriesPlot::legend_entries() const {
  std::vector<LegendEntry> out;
  for (const auto& s : series_)
    if (!s.label.empty()) out.push_back({LegendEntry::Kind::kLine, s.label, s.style, {}, {}});
  for (const auto& l : levels_)
    if (!l.label.empty()) out.push_back({LegendEntry::Kind::kLine, l.label, l.style, {}, {}});
  return out;
}

TimeSeriesPlot::Frame TimeSeriesPlot::frame_for(const PixelRect& area, std::pair<double, double> x,
                                                std::pair<double, double> y) const {
  const AxesText text{options_.title, options_.x_label, options_.y_label, options_.font_scale};
  const int fs = options_.font_scale;
  Frame f;
  // The y ticks need the plot height, which barely depends on them: lay out with a guess.
  f.layout = layout_axes(area, text, tick_label_width(nice_ticks(y.first, y.second, 5), fs));
  f.y_ticks = axis_ticks(y.first, y.second, f.layout.plot.height, fs, false);
  f.layout = layout_axes(area, text, tick_label_width(f.y_ticks, fs));
  f.x_ticks = axis_ticks(x.first, x.second, f.layout.plot.width, fs, true);
  f.x_map = {x.first, x.second, 0.0, static_cast<double>(f.layout.plot.width)};
  f.y_map = {y.first, y.second, static_cast<double>(f.layout.plot.height), 0.0};
  return f;
}

Image TimeSeriesPlot::draw_data(const Frame& f) const {
  Image plot(f.layout.plot.width, f.layout.plot.height, options_.background);
  if (options_.grid) draw_grid(plot, f.x_map, f.x_ticks, f.y_map, f.y_ticks);
  for (const auto& l : levels_) {
    const double p = f.y_map.to_pixel(l.value);
    draw_line(plot, {0.0, p}, {static_cast<double>(plot.width()), p}, l.style.color, l.style.width_px, l.style.alpha);
  }
  for (const auto& s : series_) {
    std::vector<Eigen::Vector2d> px;
    px.reserve(s.x.size());
    for (std::size_t k = 0; k < s.x.size(); ++k) px.emplace_back(f.x_map.to_pixel(s.x[k]), f.y_map.to_pixel(s.value[k]));
    draw_polyline(plot, px, s.style.color, s.style.width_px, s.style.alpha);
  }
  return plot;
}

void TimeSeriesPlot::render(Image& image, const PixelRect& area) const {
  const int fs = options_.font_scale;
  const auto x = x_limits();
  YLimits y = y_limits();
  const std::vector<LegendEntry> legend = legend_entries();
  Frame f = frame_for(area, x, {y.lo, y.hi});
  Image plot = draw_data(f);
  LegendLayout where = place_legend(plot, legend, options_.legend, fs, options_.background);
  // The legend hides data: raise the top so that a band as tall as the legend stays empty.
  const bool automatic = options_.legend == LegendPlacement::kAuto || options_.legend == LegendPlacement::kAutoTop;
  if (!y_range_ && automatic && where.ink_under > 0 && where.top) {
    const double band = static_cast<double>(where.box.bottom() + 4 * fs) / std::max(1, plot.height());
    if (band < 0.6) {
      y.hi = (y.data_hi - band * y.lo) / (1.0 - band);
      f = frame_for(area, x, {y.lo, y.hi});
      plot = draw_data(f);
      where = place_legend(plot, legend, options_.legend, fs, options_.background);
    }
  }
  draw_legend(plot, legend, where, fs, options_.background);
  fill_rect(image, area, options_.background);
  blit(image, plot, f.layout.plot.x, f.layout.plot.y);
  draw_axes_frame(image, f.layout, f.x_map, f.x_ticks, f.y_map, f.y_ticks,
                  {options_.title, options_.x_label, options_.y_label, fs});
}

int TimeSeriesPlot::preferred_height(int width_px) const { return std::clamp(width_px / 3, 160, 420); }

Image TimeSeriesPlot::render(int width_px, int height_px) const {
  Image image(width_px, height_px, options_.background);
  render(image, {0, 0, width_px, height_px});
  return image;
}

}  // namespace umbra::viz
