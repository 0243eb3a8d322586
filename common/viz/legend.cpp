#include "viz/legend.hpp"

#include <algorithm>
#include <cstdlib>

#include "viz/font.hpp"
#include "viz/palette.hpp"

namespace umbra::viz {
namespace {

/// Pixels in `r` that differ clearly from the background (grid lines do not count).
long ink_in(const Image& plot, const PixelRect& r, Rgb background) {
  long n = 0;
  for (int y = std::max(0, r.y); y < std::min(plot.height(), r.bottom()); ++y)
    for (int x = std::max(0, r.x); x < std::min(plot.width(), r.right()); ++x) {
      const Rgb c = plot.pixel(x, y);
      const int d = std::max({std::abs(c.r - background.r), std::abs(c.g - background.g), std::abs(c.b - background.b)});
      if (d > 40) ++n;
    }
  return n;
}

PixelRect at_corner(LegendPlacement p, const Image& plot, int w, int h, int margin) {
  const bool left = p == LegendPlacement::kTopLeft || p == LegendPlacement::kBottomLeft;
  const bool top = p == LegendPlacement::kTopLeft || p == LegendPlacement::kTopRight;
  return {left ? margin : plot.width() - margin - w, top ? margin : plot.height() - margin - h, w, h};
}

bool overlaps(const PixelRect& a, const PixelRect& b) {
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

/// The candidate corner with the least ink (keep_clear overlaps count as full).
LegendPlacement least_covered(const Image& plot, int w, int h, int margin, Rgb background,
                              const std::vector<PixelRect>& keep_clear, bool top_only) {
  const LegendPlacement order[] = {LegendPlacement::kTopRight, LegendPlacement::kTopLeft,
                                   LegendPlacement::kBottomRight, LegendPlacement::kBottomLeft};
  LegendPlacement best = order[0];
  long best_ink = -1;
  for (LegendPlacement p : order) {
    if (top_only && p != LegendPlacement::kTopRight && p != LegendPlacement::kTopLeft) continue;
    const PixelRect box = at_corner(p, plot, w, h, margin);
    long ink = ink_in(plot, box, background);
    for (const PixelRect& r : keep_clear)
      if (overlaps(box, r)) ink += static_cast<long>(plot.width()) * plot.height();
    if (best_ink < 0 || ink < best_ink) best = p, best_ink = ink;
  }
  return best;
}

std::vector<const LegendEntry*> labelled(const std::vector<LegendEntry>& entries) {
  std::vector<const LegendEntry*> shown;
  for (const auto& e : entries)
    if (!e.label.empty()) shown.push_back(&e);
  return shown;
}

TextStyle legend_text(int font_scale) { return {palette::kText, std::max(1, font_scale)}; }

void draw_sample(Image& plot, const LegendEntry& e, int x0, int x1, int y_mid) {
  const double y = y_mid + 0.5;
  switch (e.kind) {
    case LegendEntry::Kind::kLine:
      draw_line(plot, {x0, y}, {x1, y}, e.line.color, std::clamp(e.line.width_px, 1.0, 6.0),
                std::max(e.line.alpha, 0.6));
      break;
    case LegendEntry::Kind::kPoints:
      for (int k = 0; k < 3; ++k)
        fill_disc(plot, {x0 + (x1 - x0) * (k + 0.5) / 3.0, y}, std::max(1.5, e.points.radius_px), e.points.color,
                  std::max(e.points.alpha, 0.8));
      break;
    case LegendEntry::Kind::kMarker: {
      MarkerStyle m = e.marker;
      m.size_px = std::min(m.size_px, 14.0);
      draw_marker(plot, {0.5 * (x0 + x1), y}, m);
      break;
    }
  }
}

}  // namespace

LegendLayout place_legend(const Image& plot, const std::vector<LegendEntry>& entries, LegendPlacement placement,
                          int font_scale, Rgb background, const std::vector<PixelRect>& keep_clear) {
  const auto shown = labelled(entries);
  if (shown.empty() || placement == LegendPlacement::kNone) return {};
  const TextStyle text = legend_text(font_scale);
  const int s = text.scale, pad = 4 * s, sample = 14 * s, row = line_height(text);
  int label_w = 0;
  for (const auto* e : shown) label_w = std::max(label_w, text_width(e->label, text));
  const int w = pad + sample + 3 * s + label_w + pad;
  const int h = pad + row * static_cast<int>(shown.size()) - 2 * s + pad;
  const int margin = 4 * s;
  if (placement == LegendPlacement::kAuto || placement == LegendPlacement::kAutoTop)
    placement = least_covered(plot, w, h, margin, background, keep_clear, placement == LegendPlacement::kAutoTop);
  LegendLayout l;
  l.box = at_corner(placement, plot, w, h, margin);
  l.ink_under = ink_in(plot, l.box, background);
  l.top = placement == LegendPlacement::kTopLeft || placement == LegendPlacement::kTopRight;
  return l;
}

void draw_legend(Image& plot, const std::vector<LegendEntry>& entries, const LegendLayout& layout, int font_scale,
                 Rgb background) {
  const auto shown = labelled(entries);
  if (shown.empty() || layout.box.empty()) return;
  const TextStyle text = legend_text(font_scale);
  const int s = text.scale, pad = 4 * s, sample = 14 * s, row = line_height(text);
  const PixelRect& box = layout.box;
  fill_rect(plot, box, background, 0.88);
  draw_rect(plot, box, palette::mix(palette::kAxis, background, 0.5), 1);
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const int top = box.y + pad + static_cast<int>(k) * row;
    const int mid = top + cap_height(text) / 2;
    draw_sample(plot, *shown[k], box.x + pad, box.x + pad + sample, mid);
    draw_text(plot, box.x + pad + sample + 3 * s, top, shown[k]->label, text, HAlign::kLeft, VAlign::kTop);
  }
}

PixelRect draw_legend(Image& plot, const std::vector<LegendEntry>& entries, LegendPlacement placement, int font_scale,
                      Rgb background, const std::vector<PixelRect>& keep_clear) {
  const LegendLayout l = place_legend(plot, entries, placement, font_scale, background, keep_clear);
  draw_legend(plot, entries, l, font_scale, background);
  return l.box;
}

}  // namespace umbra::viz
