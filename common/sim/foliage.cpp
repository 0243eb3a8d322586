#include "sim/foliage.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace umbra::sim {
namespace {

Aabb box_of(const FoliagePatch& p) {
  if (p.shape == FoliagePatch::Shape::kCircle) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(p.circle.radius_m);
    return {p.circle.center - r, p.circle.center + r};
  }
  Aabb b{p.polygon.points.front(), p.polygon.points.front()};
  for (const auto& q : p.polygon.points) b.min = b.min.cwiseMin(q), b.max = b.max.cwiseMax(q);
  return b;
}

std::vector<Aabb> boxes_of(const std::vector<FoliagePatch>& patches) {
  std::vector<Aabb> boxes;
  for (const auto& p : patches) {
    if (p.shape == FoliagePatch::Shape::kPolygon && p.polygon.points.size() < 3)
      throw std::invalid_argument("a foliage polygon needs at least 3 points");
    boxes.push_back(box_of(p));
  }
  return boxes;
}

void push_clipped(double a, double b, double max_t, std::size_t index, std::vector<FoliageInterval>* out) {
  a = std::max(a, 0.0);
  b = std::min(b, max_t);
  if (b > a) out->push_back({a, b, index});
}

void circle_intervals(const Circle& c, std::size_t index, const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                      double max_t, std::vector<FoliageInterval>* out) {
  const Eigen::Vector2d m = origin - c.center;
  const double b = m.dot(dir);
  const double disc = b * b - (m.squaredNorm() - c.radius_m * c.radius_m);
  if (disc <= 0.0) return;
  const double root = std::sqrt(disc);
  push_clipped(-b - root, -b + root, max_t, index, out);
}

void polygon_intervals(const Polygon& poly, std::size_t index, const Eigen::Vector2d& origin,
                       const Eigen::Vector2d& dir, double max_t, std::vector<FoliageInterval>* out) {
  // Every crossing of the boundary at t > 0 toggles inside/outside.
  std::vector<double> crossings;
  const std::size_t n = poly.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly.points[i];
    const Eigen::Vector2d& e = poly.points[(i + 1) % n] - a;
    const double denom = dir.x() * e.y() - dir.y() * e.x();
    if (denom == 0.0) continue;
    const Eigen::Vector2d w = a - origin;
    const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
    const double u = (w.x() * dir.y() - w.y() * dir.x()) / denom;
    if (t > 0.0 && u >= 0.0 && u < 1.0) crossings.push_back(t);  // half-open: a vertex counts once
  }
  std::sort(crossings.begin(), crossings.end());
  bool inside = point_in_polygon(poly, origin);
  double start = 0.0;
  for (double t : crossings) {
    if (inside) push_clipped(start, t, max_t, index, out);
    inside = !inside;
    start = t;
  }
  if (inside) push_clipped(start, max_t, max_t, index, out);
}

}  // namespace

void patch_intervals(const FoliagePatch& patch, std::size_t index, const Eigen::Vector2d& origin,
                     const Eigen::Vector2d& dir, double max_t, std::vector<FoliageInterval>* out) {
  if (patch.shape == FoliagePatch::Shape::kCircle) circle_intervals(patch.circle, index, origin, dir, max_t, out);
  else polygon_intervals(patch.polygon, index, origin, dir, max_t, out);
}

FoliageField::FoliageField(std::vector<FoliagePatch> patches, GridConfig grid)
    : patches_(std::move(patches)), grid_(boxes_of(patches_), grid) {}

std::vector<FoliageInterval> FoliageField::intervals(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                                     double max_t) const {
  std::vector<FoliageInterval> out;
  if (patches_.empty()) return out;
  std::vector<std::uint32_t> seen;
  grid_.traverse(origin, dir, max_t, [&](const std::uint32_t* items, std::size_t n, double, double) {
    for (std::size_t k = 0; k < n; ++k) {
      if (std::find(seen.begin(), seen.end(), items[k]) != seen.end()) continue;
      seen.push_back(items[k]);
      patch_intervals(patches_[items[k]], items[k], origin, dir, max_t, &out);
    }
    return false;
  });
  std::sort(out.begin(), out.end(), [](const FoliageInterval& a, const FoliageInterval& b) {
    return a.enter_m < b.enter_m || (a.enter_m == b.enter_m && a.patch < b.patch);
  });
  return out;
}

std::optional<double> FoliageField::sample_return(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                                  double max_t, NoiseStream& noise) const {
  std::optional<double> nearest;
  for (const auto& iv : intervals(origin, dir, max_t)) {
    const double t = iv.enter_m + noise.exponential(patches_[iv.patch].return_rate_per_m);
    if (t < iv.exit_m && (!nearest || t < *nearest)) nearest = t;
  }
  return nearest;
}

}  // namespace umbra::sim
