#include "viz/raster.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/angles.hpp"

namespace umbra::viz {
namespace {

constexpr double kPieceLength_px = 32.0;  // long segments are rendered in pieces (small boxes)

bool finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

/// Opacity of a pixel whose centre lies d from the spine of a stroke of half-width r.
double stroke_coverage(double d, double r) {
  if (r >= 0.5) return std::clamp(r + 0.5 - d, 0.0, 1.0);
  return std::clamp(1.0 - d, 0.0, 1.0) * 2.0 * r;  // hairlines: fainter, not thicker
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// Pixel index range [lo, hi) covering [a, b] clipped to [0, n).
std::pair<int, int> pixel_span(double a, double b, int n) {
  const double lo = std::max(0.0, std::floor(std::min(a, b)));
  const double hi = std::min(static_cast<double>(n), std::ceil(std::max(a, b)) + 1.0);
  if (!(hi > lo)) return {0, 0};
  return {static_cast<int>(lo), static_cast<int>(hi)};
}

/// Liang-Barsky: clips segment ab to the box [x0, x1] x [y0, y1]; false when outside.
bool clip_segment(Eigen::Vector2d& a, Eigen::Vector2d& b, double x0, double y0, double x1, double y1) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - x0, x1 - a.x(), a.y() - y0, y1 - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Eigen::Vector2d a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

/// Per-pixel coverage of strokes over a box of the image, blended once (max, not sum,
/// where strokes overlap).
class Coverage {
 public:
  /// Box [x0, x1) x [y0, y1) in pixels, clipped to the image.
  Coverage(const Image& image, double x0, double y0, double x1, double y1) {
    std::tie(x0_, x1_) = pixel_span(x0, x1, image.width());
    std::tie(y0_, y1_) = pixel_span(y0, y1, image.height());
    cover_.assign(static_cast<std::size_t>(x1_ - x0_) * static_cast<std::size_t>(y1_ - y0_), 0.0F);
  }

  void add_segment(Eigen::Vector2d a, Eigen::Vector2d b, double r) {
    const double pad = r + 2.0;
    if (!clip_segment(a, b, x0_ - pad, y0_ - pad, x1_ + pad, y1_ + pad)) return;
    const double length = (b - a).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / kPieceLength_px)));
    for (int k = 0; k < pieces; ++k)
      add_piece(a + (b - a) * (static_cast<double>(k) / pieces), a + (b - a) * (static_cast<double>(k + 1) / pieces),
                r);
  }

  void blend_into(Image& image, Rgb color, double alpha) const {
    for (int y = y0_; y < y1_; ++y)
      for (int x = x0_; x < x1_; ++x) {
        const float c = cover_[index(x, y)];
        if (c > 0.0F) image.blend_pixel(x, y, color, alpha * static_cast<double>(c));
      }
  }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - y0_) * static_cast<std::size_t>(x1_ - x0_) + static_cast<std::size_t>(x - x0_);
  }

  void add_piece(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r) {
    const int x0 = std::max(x0_, static_cast<int>(std::floor(std::min(a.x(), b.x()) - r - 1.0)));
    const int x1 = std::min(x1_, static_cast<int>(std::ceil(std::max(a.x(), b.x()) + r + 1.0)));
    const int y0 = std::max(y0_, static_cast<int>(std::floor(std::min(a.y(), b.y()) - r - 1.0)));
    const int y1 = std::min(y1_, static_cast<int>(std::ceil(std::max(a.y(), b.y()) + r + 1.0)));
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const double c = stroke_coverage(distance_to_segment({x + 0.5, y + 0.5}, a, b), r);
        float& cell = cover_[index(x, y)];
        cell = std::max(cell, static_cast<float>(c));
      }
  }

  int x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0;
  std::vector<float> cover_;
};

/// Blends coverage(pixel centre) over the box [x0, x1] x [y0, y1] (continuous bounds).
template <class CoverageAt>
void blend_shape(Image& image, double x0, double y0, double x1, double y1, Rgb color, double alpha,
                 CoverageAt coverage_at) {
  const auto [px0, px1] = pixel_span(x0 - 1.0, x1, image.width());
  const auto [py0, py1] = pixel_span(y0 - 1.0, y1, image.height());
  for (int y = py0; y < py1; ++y)
    for (int x = px0; x < px1; ++x) {
      const double c = coverage_at(Eigen::Vector2d(x + 0.5, y + 0.5));
      if (c > 0.0) image.blend_pixel(x, y, color, alpha * c);
    }
}

bool inside_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d &a = poly[i], &b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

/// Regular polygon with n sides and inradius rho; first vertex at angle `start` (image
/// coordinates, y down).
std::vector<Eigen::Vector2d> regular_polygon(const Eigen::Vector2d& c, int n, double rho, double start_rad) {
  const double circumradius = rho / std::cos(kPi / n);
  std::vector<Eigen::Vector2d> corners;
  for (int k = 0; k < n; ++k) {
    const double a = start_rad + 2.0 * kPi * k / n;
    corners.push_back(c + circumradius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return corners;
}

/// The polygon of a filled marker shape, shrunk by `inset_px` (for the outline).
std::vector<Eigen::Vector2d> marker_polygon(MarkerShape shape, const Eigen::Vector2d& c, double size_px,
                                            double inset_px) {
  const double half = 0.5 * size_px;
  switch (shape) {
    case MarkerShape::kSquare: return regular_polygon(c, 4, half - inset_px, kPi / 4);
    case MarkerShape::kDiamond: return regular_polygon(c, 4, 1.25 * half * std::cos(kPi / 4) - inset_px, 0.0);
    case MarkerShape::kTriangle:
      return regular_polygon(c + Eigen::Vector2d(0.0, 0.15 * half), 3, 0.65 * half - inset_px, -kPi / 2);
    default: return {};
  }
}

void draw_stroke_marker(Image& image, const Eigen::Vector2d& c, const MarkerStyle& s) {
  const double half = 0.5 * s.size_px, w = std::max(s.outline_px, s.size_px / 5.0);
  const double d = s.shape == MarkerShape::kCross ? half * std::sqrt(0.5) : half;
  const Eigen::Vector2d u = s.shape == MarkerShape::kCross ? Eigen::Vector2d(d, d) : Eigen::Vector2d(d, 0.0);
  const Eigen::Vector2d v(-u.y(), u.x());
  draw_line(image, c - u, c + u, s.fill, w, s.alpha);
  draw_line(image, c - v, c + v, s.fill, w, s.alpha);
}

}  // namespace

void draw_line(Image& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgb color, double width_px,
               double alpha) {
  draw_polyline(image, {a, b}, color, width_px, alpha);
}

void draw_polyline(Image& image, const std::vector<Eigen::Vector2d>& points, Rgb color, double width_px, double alpha,
                   bool closed) {
  if (points.empty() || image.empty() || !(width_px > 0.0)) return;
  const double r = 0.5 * width_px;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(HUGE_VAL), hi = -lo;
  for (const auto& p : points)
    if (finite(p)) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (!(lo.x() <= hi.x())) return;  // no finite point
  Coverage cover(image, lo.x() - r - 1.0, lo.y() - r - 1.0, hi.x() + r + 1.0, hi.y() + r + 1.0);
  const std::size_t n = points.size();
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    const Eigen::Vector2d &a = points[k], &b = points[(k + 1) % n];
    if (finite(a) && finite(b)) cover.add_segment(a, b, r);
  }
  if (n == 1) cover.add_segment(points[0], points[0], r);
  cover.blend_into(image, color, alpha);
}

void fill_disc(Image& image, const Eigen::Vector2d& c, double radius_px, Rgb color, double alpha) {
  if (!finite(c) || !(radius_px > 0.0)) return;
  const double r = radius_px;
  blend_shape(image, c.x() - r, c.y() - r, c.x() + r, c.y() + r, color, alpha, [&](const Eigen::Vector2d& p) {
    const double d = (p - c).norm();
    return r >= 0.5 ? std::clamp(r + 0.5 - d, 0.0, 1.0) : std::clamp(1.0 - d, 0.0, 1.0) * 4.0 * r * r;
  });
}

void draw_ring(Image& image, const Eigen::Vector2d& c, double radius_px, Rgb color, double width_px, double alpha) {
  if (!finite(c) || !(radius_px > 0.0) || !(width_px > 0.0)) return;
  const double half = 0.5 * width_px, r = radius_px + half;
  blend_shape(image, c.x() - r, c.y() - r, c.x() + r, c.y() + r, color, alpha, [&](const Eigen::Vector2d& p) {
    return stroke_coverage(std::abs((p - c).norm() - radius_px), half);
  });
}

void fill_polygon(Image& image, const std::vector<Eigen::Vector2d>& corners, Rgb color, double alpha) {
  if (corners.size() < 3 || !std::all_of(corners.begin(), corners.end(), finite)) return;
  Eigen::Vector2d lo = corners[0], hi = corners[0];
  for (const auto& p : corners) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  blend_shape(image, lo.x(), lo.y(), hi.x(), hi.y(), color, alpha, [&](const Eigen::Vector2d& centre) {
    int hits = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        hits += inside_polygon(corners, centre + Eigen::Vector2d((i - 1.5) / 4.0, (j - 1.5) / 4.0)) ? 1 : 0;
    return hits / 16.0;
  });
}

void draw_dot(Image& image, const Eigen::Vector2d& c, double radius_px, Rgb color, double alpha) {
  if (!finite(c)) return;
  if (radius_px >= 0.75) return fill_disc(image, c, radius_px, color, alpha);
  const double fx = std::floor(c.x()), fy = std::floor(c.y());
  if (fx < 0.0 || fy < 0.0 || fx >= image.width() || fy >= image.height()) return;
  image.blend_pixel(static_cast<int>(fx), static_cast<int>(fy), color, alpha);
}

void draw_marker(Image& image, const Eigen::Vector2d& c, const MarkerStyle& s) {
  if (!finite(c) || !(s.size_px > 0.0)) return;
  if (s.shape == MarkerShape::kCross || s.shape == MarkerShape::kPlus) {
    if (s.outline_px > 0.0) {
      MarkerStyle halo = s;
      halo.fill = s.outline;
      halo.size_px = s.size_px + 2.0 * s.outline_px;
      halo.outline_px = std::max(s.outline_px, s.size_px / 5.0) + 2.0 * s.outline_px;
      draw_stroke_marker(image, c, halo);
    }
    return draw_stroke_marker(image, c, s);
  }
  const double outline = std::max(0.0, s.outline_px);
  if (s.shape == MarkerShape::kDisc) {
    if (outline > 0.0) fill_disc(image, c, 0.5 * s.size_px, s.outline, s.alpha);
    return fill_disc(image, c, 0.5 * s.size_px - outline, s.fill, s.alpha);
  }
  if (outline > 0.0) fill_polygon(image, marker_polygon(s.shape, c, s.size_px, 0.0), s.outline, s.alpha);
  fill_polygon(image, marker_polygon(s.shape, c, s.size_px, outline), s.fill, s.alpha);
}

void fill_rect(Image& image, const PixelRect& rect, Rgb color, double alpha) {
  const int x0 = std::max(0, rect.x), x1 = std::min(image.width(), rect.right());
  const int y0 = std::max(0, rect.y), y1 = std::min(image.height(), rect.bottom());
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (alpha >= 1.0) image.set_pixel(x, y, color);
      else image.blend_pixel(x, y, color, alpha);
}

void draw_rect(Image& image, const PixelRect& rect, Rgb color, int width_px) {
  const int w = std::max(1, width_px);
  fill_rect(image, {rect.x, rect.y, rect.width, w}, color);
  fill_rect(image, {rect.x, rect.bottom() - w, rect.width, w}, color);
  fill_rect(image, {rect.x, rect.y, w, rect.height}, color);
  fill_rect(image, {rect.right() - w, rect.y, w, rect.height}, color);
}

}  // namespace umbra::viz
