// One JSON object for machines. Keys are stable; see kJsonKeysHelp.
#include <cmath>
#include <cstdio>
#include <string>

#include "core/angles.hpp"
#include "report.hpp"

namespace umbra::evaluate {

const char* const kJsonKeysHelp = R"(JSON output (--json), one object:
  ground_truth: {file, poses, start_s, end_s}
  origin: {file, latitude_deg, longitude_deg, altitude_m}
  association: {time_tolerance_s, max_gap_s}
  estimates: [ one per estimate, in command-line order:
    {label, file, position_source ("latitude_longitude" | "xy"), poses,
     rows_without_latitude_longitude, rows_without_heading, matched, exact, interpolated,
     skipped_outside_span, skipped_in_gap,
     absolute: {position_m: STATS, heading_deg: STATS},
     aligned: {fit_ok, fit_status, rotation_deg, translation_east_m,
               translation_north_m, rms_before_m, rms_after_m, scale, rms_after_scaled_m,
               position_m: STATS, heading_deg: STATS},
     relative: {pairs, translation_m: STATS, rotation_deg: STATS}} ]
  STATS: {count, rmse, mean, median, p95, max} (heading: absolute wrapped error)
Numbers are plain JSON numbers (null if not finite).)";

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') out += '\\', out += ch;
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += ch;
  }
  return out + "\"";
}

/// A JSON object written key by key.
class Object {
 public:
  Object& add(const std::string& key, const std::string& raw_json) {
    text_ += (text_.empty() ? "{" : ", ") + quoted(key) + ": " + raw_json;
    return *this;
  }
  Object& num(const std::string& key, double v) { return add(key, number(v)); }
  Object& count(const std::string& key, std::size_t v) { return add(key, std::to_string(v)); }
  Object& str(const std::string& key, const std::string& v) { return add(key, quoted(v)); }
  Object& boolean(const std::string& key, bool v) { return add(key, v ? "true" : "false"); }
  std::string json() const { return text_.empty() ? "{}" : text_ + "}"; }

 private:
  std::string text_;
};

std::string stats(const eval::ErrorStats& s) {
  return Object()
      .count("count", s.count)
      .num("rmse", s.rmse)
      .num("mean", s.mean)
      .num("median", s.median)
      .num("p95", s.p95)
      .num("max", s.max)
      .json();
}

std::string aligned(const eval::TrajectoryScores& s) {
  const eval::RigidFitResult& fit = s.alignment;
  return Object()
      .boolean("fit_ok", fit.ok)
      .str("fit_status", eval::to_string(fit.status))
      .num("rotation_deg", rad_to_deg(fit.transform.heading))
      .num("translation_east_m", fit.transform.x)
      .num("translation_north_m", fit.transform.y)
      .num("rms_before_m", fit.rms_before_m)
      .num("rms_after_m", fit.rms_after_m)
      .num("scale", fit.scale)
      .num("rms_after_scaled_m", fit.rms_after_scaled_m)
      .add("position_m", stats(s.aligned.position_m))
      .add("heading_deg", stats(s.aligned.heading_deg))
      .json();
}

std::string estimate(const EstimateScore& r) {
  const auto& a = r.association;
  const auto& s = r.scores;
  return Object()
      .str("label", r.estimate.label)
      .str("file", r.estimate.path)
      .str("position_source", r.estimate.source == PositionSource::kGeodetic ? "latitude_longitude" : "xy")
      .count("poses", r.estimate.rows)
      .count("rows_without_latitude_longitude", r.estimate.rows_without_geodetic)
      .count("rows_without_heading", r.estimate.rows_without_heading)
      .count("matched", a.matched())
      .count("exact", a.exact)
      .count("interpolated", a.interpolated)
      .count("skipped_outside_span", a.skipped_outside_span)
      .count("skipped_in_gap", a.skipped_in_gap)
      .add("absolute", Object().add("position_m", stats(s.absolute.position_m)).add("heading_deg", stats(s.absolute.heading_deg)).json())
      .add("aligned", aligned(s))
      .add("relative", Object()
                           .count("pairs", s.relative.pairs)
                           .add("translation_m", stats(s.relative.translation_m))
                           .add("rotation_deg", stats(s.relative.rotation_deg))
                           .json())
      .json();
}

}  // namespace

std::string format_json(const Evaluation& e) {
  const GroundTruth& gt = e.ground_truth;
  std::string list = "[";
  for (std::size_t k = 0; k < e.results.size(); ++k) list += (k ? ",\n    " : "\n    ") + estimate(e.results[k]);
  list += "\n  ]";
  return "{\n  " +
         std::string("\"ground_truth\": ") +
         Object().str("file", gt.path).count("poses", gt.poses.size()).num("start_s", gt.start_s).num("end_s", gt.end_s).json() +
         ",\n  \"origin\": " +
         Object()
             .str("file", gt.origin_path)
             .num("latitude_deg", gt.origin.latitude_deg)
             .num("longitude_deg", gt.origin.longitude_deg)
             .num("altitude_m", gt.origin.altitude_m)
             .json() +
         ",\n  \"association\": " +
         Object().num("time_tolerance_s", e.association.time_tolerance_s).num("max_gap_s", e.association.max_gap_s).json() +
         ",\n  \"estimates\": " + list + "\n}\n";
}

}  // namespace umbra::evaluate
