#include "viz/canvas2d.hpp"

#include <algorithm>
#include <utility>

#include "viz/axes.hpp"
#include "viz/ticks.hpp"

namespace umbra::viz {
namespace {

bool finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

/// The content box grown by padding and to the minimum extent, centred.
Bounds padded(const Bounds& b, double padding_fraction, double min_extent_m) {
  Bounds out;
  if (!b.valid()) {
    out.extend(Eigen::Vector2d(-0.5 * min_extent_m, -0.5 * min_extent_m));
    out.extend(Eigen::Vector2d(0.5 * min_extent_m, 0.5 * min_extent_m));
    return out;
  }
  const Eigen::Vector2d size = b.size();
  const double pad = padding_fraction * std::max(size.x(), size.y());
  const Eigen::Vector2d half = (0.5 * size.array() + pad).max(0.5 * min_extent_m).matrix();
  out.extend(b.centre() - half);
  out.extend(b.centre() + half);
  return out;
}

}  // namespace

// ---- Bounds, Viewport -------------------------------------------------------------

void Bounds::extend(const Eigen::Vector2d& p) {
  if (!finite(p)) return;
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void Bounds::extend(const Bounds& b) {
  if (!b.valid()) return;
  extend(b.min);
  extend(b.max);
}

Eigen::Vector2d Viewport::to_pixel(const Eigen::Vector2d& w) const {
  return {pixel_centre.x() + (w.x() - world_centre.x()) * px_per_m,
          pixel_centre.y() - (w.y() - world_centre.y()) * px_per_m};
}

Eigen::Vector2d Viewport::to_world(const Eigen::Vector2d& p) const {
  return {world_centre.x() + (p.x() - pixel_centre.x()) / px_per_m,
          world_centre.y() - (p.y() - pixel_centre.y()) / px_per_m};
}

Bounds Viewport::visible(int width_px, int height_px) const {
  Bounds b;
  b.extend(to_world({0.0, static_cast<double>(height_px)}));
  b.extend(to_world({static_cast<double>(width_px), 0.0}));
  return b;
}

Viewport Viewport::fit(const Bounds& world, int width_px, int height_px) {
  Viewport v;
  const Eigen::Vector2d size = world.size();
  const double sx = size.x() > 0.0 ? width_px / size.x() : HUGE_VAL;
  const double sy = size.y() > 0.0 ? height_px / size.y() : HUGE_VAL;
  v.px_per_m = std::isfinite(std::min(sx, sy)) ? std::min(sx, sy) : 1.0;
  v.world_centre = world.centre();
  v.pixel_centre = Eigen::Vector2d(0.5 * width_px, 0.5 * height_px);
  return v;
}

// ---- Canvas2D: content --------------------------------------------------------------

Canvas2D::Canvas2D(Canvas2DOptions options) : options_(std::move(options)) {}

void Canvas2D::add_polyline(std::vector<Eigen::Vector2d> points, const LineStyle& style, std::string label) {
  Item it;
  it.kind = Item::Kind::kPolyline;
  for (const auto& p : points) content_.extend(p);
  it.points = std::move(points), it.line = style, it.label = std::move(label);
  items_.push_back(std::move(it));
}

void Canvas2D::add_points(std::vector<Eigen::Vector2d> points, const PointStyle& style, std::string label) {
  Item it;
  it.kind = Item::Kind::kPoints;
  for (const auto& p : points) content_.extend(p);
  it.points = std::move(points), it.cloud = style, it.label = std::move(label);
  items_.push_back(std::move(it));
}

void Canvas2D::add_marker(const Eigen::Vector2d& at, const MarkerStyle& style, std::string label) {
  Item it;
  it.kind = Item::Kind::kMarker;
  content_.extend(at);
  it.points = {at}, it.marker = style, it.label = std::move(label);
  items_.push_back(std::move(it));
}

void Canvas2D::add_circle(const Eigen::Vector2d& centre, double radius_m, const LineStyle& style, std::string label) {
  Item it;
  it.kind = Item::Kind::kCircle;
  content_.extend(centre - Eigen::Vector2d::Constant(radius_m));
  content_.extend(centre + Eigen::Vector2d::Constant(radius_m));
  it.points = {centre}, it.radius_m = radius_m, it.line = style, it.label = std::move(label);
  items_.push_back(std::move(it));
}

void Canvas2D::add_text(const Eigen::Vector2d& at, std::string text, const TextStyle& style,
                        const Eigen::Vector2i& offset_px) {
  Item it;
  it.kind = Item::Kind::kText;
  content_.extend(at);
  it.points = {at}, it.text = std::move(text), it.text_style = style, it.offset_px = offset_px;
  items_.push_back(std::move(it));
}

// ---- Canvas2D: drawing --------------------------------------------------------------

Bounds Canvas2D::view_bounds() const {
  if (view_ && view_->valid()) return padded(*view_, 0.0, 1e-9);
  return padded(content_, options_.padding_fraction, options_.min_extent_m);
}

void Canvas2D::draw_items(Image& plot, const Viewport& view) const {
  for (const Item& it : items_) {
    switch (it.kind) {
      case Item::Kind::kPolyline: {
        std::vector<Eigen::Vector2d> px;
        px.reserve(it.points.size());
        for (const auto& p : it.points) px.push_back(view.to_pixel(p));
        draw_polyline(plot, px, it.line.color, it.line.width_px, it.line.alpha);
        break;
      }
      case Item::Kind::kPoints:
        for (const auto& p : it.points) draw_dot(plot, view.to_pixel(p), it.cloud.radius_px, it.cloud.color, it.cloud.alpha);
        break;
      case Item::Kind::kMarker: draw_marker(plot, view.to_pixel(it.points[0]), it.marker); break;
      case Item::Kind::kCircle:
        draw_ring(plot, view.to_pixel(it.points[0]), it.radius_m * view.px_per_m, it.line.color, it.line.width_px,
                  it.line.alpha);
        break;
      case Item::Kind::kText: {
        const Eigen::Vector2d p = view.to_pixel(it.points[0]);
        if (!finite(p) || std::abs(p.x()) > 1e6 || std::abs(p.y()) > 1e6) break;
        draw_text(plot, static_cast<int>(std::lround(p.x())) + it.offset_px.x(),
                  static_cast<int>(std::lround(p.y())) + it.offset_px.y(), it.text, it.text_style, HAlign::kLeft,
                  VAlign::kMiddle);
        break;
      }
    }
  }
}

namespace {
struct ScaleBar {
  double length_m = 0.0;
  int length_px = 0;
  std::string label;
};

ScaleBar scale_bar_for(int plot_width_px, const Viewport& view) {
  ScaleBar b;
  b.length_m = nice_length_at_most(0.2 * plot_width_px / view.px_per_m);
  b.length_px = static_cast<int>(std::lround(b.length_m * view.px_per_m));
  b.label = format_length_m(b.length_m);
  return b;
}
}  // namespace

PixelRect Canvas2D::scale_bar_box(const Image& plot, const Viewport& view, bool right) const {
  if (!options_.scale_bar) return {};
  const int s = std::max(1, options_.font_scale);
  const ScaleBar bar = scale_bar_for(plot.width(), view);
  if (bar.length_px <= 0) return {};
  const TextStyle text{palette::kText, s};
  const int margin = 5 * s, bar_h = std::max(3, s + 1);
  const int w = std::max(bar.length_px, text_width(bar.label, text)) + 2 * margin;
  const int h = cap_height(text) + 3 * s + bar_h + 2 * margin;
  return {right ? plot.width() - margin - w : margin, plot.height() - margin - h, w, h};
}

void Canvas2D::draw_scale_bar(Image& plot, const Viewport& view, const PixelRect& box) const {
  if (box.empty()) return;
  const int s = std::max(1, options_.font_scale);
  const ScaleBar bar = scale_bar_for(plot.width(), view);
  const TextStyle text{palette::kText, s};
  const int margin = 5 * s, bar_h = std::max(3, s + 1), tick_w = std::max(1, s / 2 + 1);
  fill_rect(plot, box, options_.background, 0.8);
  const int x0 = box.x + (box.width - bar.length_px) / 2, y_bar = box.bottom() - margin - bar_h;
  fill_rect(plot, {x0, y_bar, bar.length_px, bar_h}, palette::kText);
  fill_rect(plot, {x0, y_bar - 2 * s, tick_w, bar_h + 2 * s}, palette::kText);
  fill_rect(plot, {x0 + bar.length_px - tick_w, y_bar - 2 * s, tick_w, bar_h + 2 * s}, palette::kText);
  draw_text(plot, x0 + bar.length_px / 2, y_bar - 3 * s, bar.label, text, HAlign::kCenter, VAlign::kBaseline);
}

std::vector<LegendEntry> Canvas2D::legend_entries() const {
  std::vector<LegendEntry> out;
  for (const Item& it : items_) {
    if (it.label.empty()) continue;
    LegendEntry e;
    e.label = it.label;
    if (it.kind == Item::Kind::kPoints) e.kind = LegendEntry::Kind::kPoints, e.points = it.cloud;
    else if (it.kind == Item::Kind::kMarker) e.kind = LegendEntry::Kind::kMarker, e.marker = it.marker;
    else e.kind = LegendEntry::Kind::kLine, e.line = it.line;
    out.push_back(e);
  }
  return out;
}

Canvas2D::Frame Canvas2D::frame_for(const PixelRect& area, const Bounds& world) const {
  const AxesText text{options_.title, options_.x_label, options_.y_label, options_.font_scale};
  const int fs = options_.font_scale;
  // Tick labels depend on the view, which depends on the room they leave: estimate, lay out, refine once.
  const int guess_w = tick_label_width(nice_ticks(world.min.y(), world.max.y(), 8), fs);
  Frame f;
  Bounds seen;
  for (const int y_tick_w : {guess_w, -1}) {
    f.layout = layout_axes(area, text, y_tick_w < 0 ? tick_label_width(f.y_ticks, fs) : y_tick_w);
    f.view = Viewport::fit(world, f.layout.plot.width, f.layout.plot.height);
    seen = f.view.visible(f.layout.plot.width, f.layout.plot.height);
    f.y_ticks = axis_ticks(seen.min.y(), seen.max.y(), f.layout.plot.height, fs, false);
    if (y_tick_w >= 0 && tick_label_width(f.y_ticks, fs) <= y_tick_w) break;
  }
  f.x_ticks = axis_ticks(seen.min.x(), seen.max.x(), f.layout.plot.width, fs, true);
  f.x_map = {seen.min.x(), seen.max.x(), 0.0, static_cast<double>(f.layout.plot.width)};
  f.y_map = {seen.min.y(), seen.max.y(), static_cast<double>(f.layout.plot.height), 0.0};
  return f;
}

void Canvas2D::render(Image& image, const PixelRect& area) const {
  Bounds world = view_bounds();
  const bool may_grow = !view_ && content_.valid() &&
                        (options_.legend == LegendPlacement::kAuto || options_.legend == LegendPlacement::kAutoTop);
  const std::vector<LegendEntry> legend = legend_entries();
  for (int pass = 0;; ++pass) {
    const Frame f = frame_for(area, world);
    Image plot(f.layout.plot.width, f.layout.plot.height, options_.background);
    if (options_.grid) draw_grid(plot, f.x_map, f.x_ticks, f.y_map, f.y_ticks);
    draw_items(plot, f.view);
    // The scale bar sits bottom left unless the legend was asked to; the legend keeps clear of it.
    const PixelRect bar = scale_bar_box(plot, f.view, options_.legend == LegendPlacement::kBottomLeft);
    std::vector<PixelRect> keep_clear;
    if (!bar.empty()) keep_clear.push_back(bar);
    const LegendLayout where =
        place_legend(plot, legend, options_.legend, options_.font_scale, options_.background, keep_clear);
    // The legend would hide content: widen the view on its side until the content clears it.
    if (may_grow && pass < 3 && where.ink_under > 0) {
      const int margin = 4 * std::max(1, options_.font_scale);
      const double content_edge_px = f.view.to_pixel(where.top ? content_.max : content_.min).y();
      const double deficit_px = where.top ? where.box.bottom() + margin - content_edge_px
                                          : content_edge_px - (where.box.y - margin);
      if (deficit_px > 0.0) {
        const double grow_m = 2.0 * deficit_px / f.view.px_per_m;  // x2: the fit re-centres
        (where.top ? world.max.y() : world.min.y()) += where.top ? grow_m : -grow_m;
        continue;
      }
    }
    draw_legend(plot, legend, where, options_.font_scale, options_.background);
    draw_scale_bar(plot, f.view, bar);
    fill_rect(image, area, options_.background);
    blit(image, plot, f.layout.plot.x, f.layout.plot.y);
    draw_axes_frame(image, f.layout, f.x_map, f.x_ticks, f.y_map, f.y_ticks,
                    {options_.title, options_.x_label, options_.y_label, options_.font_scale});
    return;
  }
}

int Canvas2D::preferred_height(int width_px) const {
  const Bounds b = view_bounds();
  const AxesLayout probe = layout_axes({0, 0, width_px, width_px}, {options_.title, options_.x_label,
                                                                    options_.y_label, options_.font_scale},
                                       8 * 6 * std::max(1, options_.font_scale));
  const double aspect = b.size().x() > 0.0 ? b.size().y() / b.size().x() : 1.0;
  const int plot_h = static_cast<int>(std::lround(probe.plot.width * std::clamp(aspect, 0.3, 1.5)));
  return plot_h + (width_px - probe.plot.height);
}

Image Canvas2D::render(int width_px, int height_px) const {
  Image image(width_px, height_px, options_.background);
  render(image, {0, 0, width_px, height_px});
  return image;
}

}  // namespace umbra::viz
