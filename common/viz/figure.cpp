#include "viz/figure.hpp"

#include <algorithm>

#include "viz/font.hpp"
#include "viz/palette.hpp"

namespace umbra::viz {
namespace {
constexpr int kMargin_px = 10;
constexpr int kGap_px = 8;
}  // namespace

Figure::Figure(int width_px, std::string title) : width_(std::max(64, width_px)), title_(std::move(title)) {}

Canvas2D& Figure::add_canvas(Canvas2DOptions options, int height_px) {
  return static_cast<Canvas2D&>(add_panel(std::make_unique<Canvas2D>(std::move(options)), height_px));
}

TimeSeriesPlot& Figure::add_time_series(TimeSeriesOptions options, int height_px) {
  return static_cast<TimeSeriesPlot&>(add_panel(std::make_unique<TimeSeriesPlot>(std::move(options)), height_px));
}

Panel& Figure::add_panel(std::unique_ptr<Panel> panel, int height_px) {
  rows_.push_back({std::move(panel), height_px});
  return *rows_.back().panel;
}

Image Figure::render() const {
  const int inner = width_ - 2 * kMargin_px;
  const TextStyle title{palette::kText, font_scale_ + 1, true};
  const TextStyle footer{palette::kAxis, std::max(1, font_scale_), false};
  std::vector<int> heights;
  for (const auto& r : rows_) heights.push_back(r.height_px > 0 ? r.height_px : r.panel->preferred_height(inner));
  const int title_h = title_.empty() ? 0 : line_height(title) + kGap_px;
  const int footer_h = footer_.empty() ? 0 : line_height(footer) + kGap_px;
  int height = 2 * kMargin_px + title_h + footer_h;
  for (int h : heights) height += h + kGap_px;
  Image image(width_, height, palette::kWhite);
  int y = kMargin_px;
  if (!title_.empty()) draw_text(image, kMargin_px, y, title_, title, HAlign::kLeft, VAlign::kTop);
  y += title_h;
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    rows_[k].panel->render(image, {kMargin_px, y, inner, heights[k]});
    y += heights[k] + kGap_px;
  }
  if (!footer_.empty()) draw_text(image, kMargin_px, y, footer_, footer, HAlign::kLeft, VAlign::kTop);
  return image;
}

}  // namespace umbra::viz
