// The readable table: one column per estimate, one row per score.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "core/angles.hpp"
#include "report.hpp"

namespace umbra::evaluate {
namespace {

std::string fixed(double v, int decimals = 3) {
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.000"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

using Cell = std::function<std::string(const EstimateScore&)>;

class Table {
 public:
  explicit Table(const Evaluation& e) : e_(e) {
    for (const auto& r : e.results) width_ = std::max(width_, r.estimate.label.size() + 2);
  }
  void heading(const std::string& text) { out_ << text << "\n"; }
  void row(const std::string& name, const Cell& cell) {
    std::string line = "  " + name;
    line.resize(std::max(line.size() + 1, kNameWidth), ' ');
    for (const auto& r : e_.results) line += pad(cell(r));
    out_ << trim_right(line) << "\n";
  }
  void labels() {
    std::string line(kNameWidth, ' ');
    for (const auto& r : e_.results) line += pad(r.estimate.label);
    out_ << trim_right(line) << "\n";
  }
  std::ostringstream& stream() { return out_; }
  std::string str() const { return out_.str(); }

 private:
  static constexpr std::size_t kNameWidth = 34;
  std::string pad(const std::string& s) const {
    std::string p = s;
    p.resize(std::max(s.size() + 2, width_), ' ');
    return p;
  }
  static std::string trim_right(std::string s) {
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
  }
  const Evaluation& e_;
  std::size_t width_ = 14;
  std::ostringstream out_;
};

void stats_rows(Table& t, const char* what, const char* unit,
                const std::function<const eval::ErrorStats&(const EstimateScore&)>& get, bool full) {
  const std::string u = std::string(" [") + unit + "]";
  t.row(std::string(what) + " RMSE" + u, [&](const EstimateScore& r) { return fixed(get(r).rmse); });
  if (full) {
    t.row(std::string(what) + " mean" + u, [&](const EstimateScore& r) { return fixed(get(r).mean); });
    t.row(std::string(what) + " median" + u, [&](const EstimateScore& r) { return fixed(get(r).median); });
    t.row(std::string(what) + " p95" + u, [&](const EstimateScore& r) { return fixed(get(r).p95); });
  }
  t.row(std::string(what) + " max" + u, [&](const EstimateScore& r) { return fixed(get(r).max); });
}

void header(Table& t, const Evaluation& e) {
  const GroundTruth& gt = e.ground_truth;
  auto& out = t.stream();
  out << "ground truth  " << gt.path << "  (" << gt.poses.size() << " poses, " << fixed(gt.start_s) << " .. "
      << fixed(gt.end_s) << " s)\n";
  out << "origin        " << gt.origin_path << "  (" << fixed(gt.origin.latitude_deg, 8) << " "
      << fixed(gt.origin.longitude_deg, 8) << " " << fixed(gt.origin.altitude_m, 2) << " m)\n";
  out << "association   exact within " << fixed(1e3 * e.association.time_tolerance_s, 1)
      << " ms, else interpolated between ground truth poses at most " << fixed(e.association.max_gap_s, 2)
      << " s apart\n\n";
}

void notes(Table& t, const Evaluation& e) {
  auto& out = t.stream();
  for (const auto& r : e.results) {
    if (r.estimate.source == PositionSource::kLocalXY)
      out << "note: " << r.estimate.label << " (" << r.estimate.path
          << ") has no latitude/longitude: its x,y were taken as east/north of the origin.\n";
    if (r.estimate.rows_without_geodetic > 0)
      out << "note: " << r.estimate.label << ": " << r.estimate.rows_without_geodetic
          << " rows without latitude/longitude were left out.\n";
    if (r.estimate.rows_without_heading > 0)
      out << "note: " << r.estimate.label << ": " << r.estimate.rows_without_heading
          << " rows with status initializing (no heading yet) count for position only.\n";
    if (!r.scores.alignment.ok)
      out << "note: " << r.estimate.label << ": rigid fit " << eval::to_string(r.scores.alignment.status) << ".\n";
  }
}

}  // namespace

std::string format_table(const Evaluation& e) {
  Table t(e);
  header(t, e);
  t.labels();
  t.row("position from", [](const EstimateScore& r) {
    return r.estimate.source == PositionSource::kGeodetic ? std::string("lat/lon") : std::string("x,y");
  });
  t.row("poses", [](const EstimateScore& r) { return std::to_string(r.estimate.rows); });
  t.row("matched (exact+interpolated)", [](const EstimateScore& r) {
    return std::to_string(r.association.matched()) + " (" + std::to_string(r.association.exact) + "+" +
           std::to_string(r.association.interpolated) + ")";
  });
  t.row("skipped (outside span/in gap)", [](const EstimateScore& r) {
    return std::to_string(r.association.skipped_outside_span) + "/" + std::to_string(r.association.skipped_in_gap);
  });
  t.heading("absolute, in the origin's east/north frame, no alignment");
  stats_rows(t, "position", "m", [](const EstimateScore& r) -> const eval::ErrorStats& { return r.scores.absolute.position_m; }, true);
  stats_rows(t, "heading", "deg", [](const EstimateScore& r) -> const eval::ErrorStats& { return r.scores.absolute.heading_deg; }, false);
  t.heading("aligned: after the best 2D rigid fit (rotation + translation, no scale)");
  t.row("fit rotation [deg]", [](const EstimateScore& r) { return fixed(rad_to_deg(r.scores.alignment.transform.heading)); });
  t.row("fit translation east [m]", [](const EstimateScore& r) { return fixed(r.scores.alignment.transform.x); });
  t.row("fit translation north [m]", [](const EstimateScore& r) { return fixed(r.scores.alignment.transform.y); });
  t.row("with a scale too: scale", [](const EstimateScore& r) { return fixed(r.scores.alignment.scale, 5); });
  t.row("with a scale too: RMSE [m]", [](const EstimateScore& r) { return fixed(r.scores.alignment.rms_after_scaled_m); });
  stats_rows(t, "position", "m", [](const EstimateScore& r) -> const eval::ErrorStats& { return r.scores.aligned.position_m; }, true);
  stats_rows(t, "heading", "deg", [](const EstimateScore& r) -> const eval::ErrorStats& { return r.scores.aligned.heading_deg; }, false);
  t.heading("relative: motion between consecutive matched poses");
  t.row("pairs", [](const EstimateScore& r) { return std::to_string(r.scores.relative.pairs); });
  stats_rows(t, "translation", "m", [](const EstimateScore& r) -> const eval::ErrorStats& { return r.scores.relative.translation_m; }, false);
  stats_rows(t, "rotation", "deg", [](const EstimateScore& r) -> const eval::ErrorStats& { return r.scores.relative.rotation_deg; }, false);
  notes(t, e);
  return t.str();
}

}  // namespace umbra::evaluate
