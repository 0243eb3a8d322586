#include "viz/axes.hpp"

#include <algorithm>
#include <cmath>

#include "viz/palette.hpp"

namespace umbra::viz {
namespace {

constexpr int kTickLength_px = 5;

TextStyle label_style(int font_scale) { return {palette::kText, std::max(1, font_scale), false}; }
TextStyle title_style(int font_scale) { return {palette::kText, std::max(1, font_scale), true}; }

bool inside(double p, double lo, double hi) { return p >= lo - 0.5 && p <= hi + 0.5; }

}  // namespace

Ticks axis_ticks(double lo, double hi, int length_px, int font_scale, bool horizontal) {
  const int s = std::max(1, font_scale);
  Ticks t;
  for (int target = 8; target >= 2; --target) {
    t = nice_ticks(lo, hi, target);
    const int room = horizontal ? tick_label_width(t, s) + 6 * s : 3 * cap_height(label_style(s));
    if (static_cast<double>(room) * static_cast<double>(t.values.size()) <= length_px) break;
  }
  return t;
}

int tick_label_width(const Ticks& ticks, int font_scale) {
  int w = 0;
  for (double v : ticks.values) w = std::max(w, text_width(format_number(v, ticks.decimals), label_style(font_scale)));
  return w;
}

AxesLayout layout_axes(const PixelRect& area, const AxesText& text, int y_tick_width_px) {
  const int s = std::max(1, text.font_scale);
  const int top = text.title.empty() ? 4 * s : cap_height(title_style(s)) + 7 * s;
  const int y_label = text.y_label.empty() ? 0 : line_height(label_style(s)) + 2 * s;
  const int left = 3 * s + y_label + y_tick_width_px + kTickLength_px + 3 * s;
  const int x_label = text.x_label.empty() ? 0 : line_height(label_style(s)) + 2 * s;
  const int bottom = kTickLength_px + 3 * s + cap_height(label_style(s)) + 4 * s + x_label;
  const int right = 12 * s;
  AxesLayout l;
  l.area = area;
  l.plot = {area.x + left, area.y + top, std::max(1, area.width - left - right), std::max(1, area.height - top - bottom)};
  return l;
}

void draw_grid(Image& plot, const AxisMap& x, const Ticks& x_ticks, const AxisMap& y, const Ticks& y_ticks) {
  const double w = plot.width(), h = plot.height();
  for (double v : x_ticks.values) {
    const double p = std::round(x.to_pixel(v)) + 0.5;
    if (inside(p, 0.0, w)) draw_line(plot, {p, 0.0}, {p, h}, palette::kGrid, 1.0);
  }
  for (double v : y_ticks.values) {
    const double p = std::round(y.to_pixel(v)) + 0.5;
    if (inside(p, 0.0, h)) draw_line(plot, {0.0, p}, {w, p}, palette::kGrid, 1.0);
  }
}

void draw_axes_frame(Image& image, const AxesLayout& layout, const AxisMap& x, const Ticks& x_ticks, const AxisMap& y,
                     const Ticks& y_ticks, const AxesText& text) {
  const PixelRect& r = layout.plot;
  const int s = std::max(1, text.font_scale);
  const TextStyle label = label_style(s);
  draw_rect(image, r.inset(-1), palette::kAxis, 1);
  for (double v : x_ticks.values) {
    const double p = std::round(x.to_pixel(v));
    if (!inside(p, 0.0, r.width)) continue;
    const int px = r.x + static_cast<int>(p);
    fill_rect(image, {px, r.bottom() + 1, 1, kTickLength_px}, palette::kAxis);
    draw_text(image, px, r.bottom() + 1 + kTickLength_px + 3 * s, format_number(v, x_ticks.decimals), label,
              HAlign::kCenter, VAlign::kTop);
  }
  for (double v : y_ticks.values) {
    const double p = std::round(y.to_pixel(v));
    if (!inside(p, 0.0, r.height)) continue;
    const int py = r.y + static_cast<int>(p);
    fill_rect(image, {r.x - 1 - kTickLength_px, py, kTickLength_px, 1}, palette::kAxis);
    draw_text(image, r.x - 1 - kTickLength_px - 3 * s, py, format_number(v, y_ticks.decimals), label, HAlign::kRight,
              VAlign::kMiddle);
  }
  if (!text.x_label.empty())
    draw_text(image, r.x + r.width / 2, layout.area.bottom() - 2 * s, text.x_label, label, HAlign::kCenter,
              VAlign::kBottom);
  if (!text.y_label.empty())
    draw_text_vertical(image, layout.area.x + 3 * s, r.y + r.height / 2, text.y_label, label, HAlign::kCenter,
                       VAlign::kTop);
  if (!text.title.empty())
    draw_text(image, r.x, layout.area.y + 2 * s, text.title, title_style(s), HAlign::kLeft, VAlign::kTop);
}

void blit(Image& target, const Image& source, int x, int y) {
  for (int j = 0; j < source.height(); ++j)
    for (int i = 0; i < source.width(); ++i) target.set_pixel(x + i, y + j, source.pixel(i, j));
}

}  // namespace umbra::viz
