#include "sim/gps_model.hpp"

#include <cmath>
#include <stdexcept>

#include "core/angles.hpp"

namespace umbra::sim {
namespace {

/// A bound of an interval: negative counts back from the end.
double resolve(double bound, double end) { return bound < 0.0 ? end + bound : bound; }

void check_fault(const GpsFault& f) {
  if (f.span.by == GpsFaultSpan::By::kFixes && f.span.fixes.empty())
    throw std::invalid_argument("a GPS fault by fixes needs at least one fix index");
  if (f.kind == GpsFaultKind::kMultipath && !(f.offset_m > 0.0))
    throw std::invalid_argument("a multipath fault's offset_m must be positive");
  if (f.kind == GpsFaultKind::kFloat && !(f.sigma_horizontal_m >= 0.0 && f.sigma_vertical_m >= 0.0))
    throw std::invalid_argument("a float fault's sigmas must not be negative");
}

const GpsFixModel& model_of(const GpsCondition& c, const GpsConfig& config) {
  switch (c.state) {
    case GpsCondition::State::kFix:
    case GpsCondition::State::kMultipath:
      return config.fix;  // a multipath jump looks like any good fix
    case GpsCondition::State::kFloat:
      return c.reported;
    case GpsCondition::State::kBlocked:
    case GpsCondition::State::kDropout:
      break;
  }
  return config.blocked;
}

}  // namespace

bool gps_window_open(double s_m, double path_length_m, const GpsWindows& w) {
  if (w.every_m > 0.0 && s_m >= w.every_m && std::fmod(s_m, w.every_m) <= w.window_m) return true;
  return (w.entry_m > 0.0 && s_m <= w.entry_m) || (w.exit_m > 0.0 && s_m >= path_length_m - w.exit_m);
}

bool gps_fault_covers(const GpsFaultSpan& span, const GpsFixPlace& at) {
  switch (span.by) {
    case GpsFaultSpan::By::kFixes:
      for (const long long i : span.fixes) {
        const long long index = i < 0 ? static_cast<long long>(at.count) + i : i;
        if (index == static_cast<long long>(at.index)) return true;
      }
      return false;
    case GpsFaultSpan::By::kArcLength:
      return at.s_m >= resolve(span.from, at.path_length_m) && at.s_m <= resolve(span.to, at.path_length_m);
    case GpsFaultSpan::By::kTime:
      return at.t_s >= resolve(span.from, at.duration_s) && at.t_s <= resolve(span.to, at.duration_s);
  }
  return false;
}

GpsFaultPlan::GpsFaultPlan(std::vector<GpsFault> faults, NoiseStream& fault_noise) : faults_(std::move(faults)) {
  for (const GpsFault& f : faults_) {
    check_fault(f);
    Eigen::Vector2d jump = Eigen::Vector2d::Zero();
    if (f.kind == GpsFaultKind::kMultipath) {
      const double direction = f.direction_rad ? *f.direction_rad : 2.0 * kPi * fault_noise.uniform();
      jump = f.offset_m * Eigen::Vector2d(std::cos(direction), std::sin(direction));
    }
    jumps_m_.push_back(jump);
  }
}

GpsCondition GpsFaultPlan::condition(const GpsFixPlace& at) const {
  for (std::size_t k = faults_.size(); k-- > 0;) {
    const GpsFault& f = faults_[k];
    if (!gps_fault_covers(f.span, at)) continue;
    GpsCondition c;
    switch (f.kind) {
      case GpsFaultKind::kFloat:
        c.state = GpsCondition::State::kFloat;
        c.reported = f.reported;
        c.sigma_horizontal_m = f.sigma_horizontal_m;
        c.sigma_vertical_m = f.sigma_vertical_m;
        break;
      case GpsFaultKind::kMultipath:
        c.state = GpsCondition::State::kMultipath;
        c.jump_m = jumps_m_[k];
        break;
      case GpsFaultKind::kDropout:
        c.state = GpsCondition::State::kDropout;
        break;
    }
    return c;
  }
  return GpsCondition::nominal(at.window_open);
}

GpsFix make_gps_fix(double timestamp_s, const Eigen::Vector2d& true_en, const GpsCondition& condition,
                    const GpsConfig& config, const geo::LocalFrame& frame, NoiseStream& noise,
                    NoiseStream* fault_noise) {
  Eigen::Vector3d error(noise.gaussian(config.sigma_horizontal_m), noise.gaussian(config.sigma_horizontal_m),
                        noise.gaussian(config.sigma_vertical_m));
  GpsFix fix;
  fix.timestamp_s = timestamp_s;
  fix.utc_s = std::fmod(timestamp_s, 86400.0);
  const double resolution_deg = std::pow(10.0, -config.minute_decimals) / 60.0;
  fix.latitude_resolution_deg = resolution_deg;
  fix.longitude_resolution_deg = resolution_deg;
  const GpsFixModel& model = model_of(condition, config);
  fix.quality = model.quality;
  fix.satellites = model.satellites;
  fix.hdop = model.hdop;
  using State = GpsCondition::State;
  if (condition.state == State::kBlocked || condition.state == State::kDropout)
    return fix;  // no position: latitude, longitude, altitude 0
  if (condition.state == State::kFloat) {
    if (!fault_noise) throw std::invalid_argument("a float fix needs the fault noise stream");
    // One statement per draw: east, north, up in this order on every compiler.
    error.x() = fault_noise->gaussian(condition.sigma_horizontal_m);
    error.y() = fault_noise->gaussian(condition.sigma_horizontal_m);
    error.z() = fault_noise->gaussian(condition.sigma_vertical_m);
  }
  if (condition.state == State::kMultipath) error.head<2>() += condition.jump_m;
  const Eigen::Vector3d enu = Eigen::Vector3d(true_en.x(), true_en.y(), 0.0) + error;
  const GeodeticPoint p = frame.to_geodetic(enu);
  fix.latitude_deg = p.latitude_deg;
  fix.longitude_deg = p.longitude_deg;
  fix.altitude_m = p.altitude_m;
  return fix;
}

GpsFix make_gps_fix(double timestamp_s, const Eigen::Vector2d& true_en, bool window_open, const GpsConfig& config,
                    const geo::LocalFrame& frame, NoiseStream& noise) {
  return make_gps_fix(timestamp_s, true_en, GpsCondition::nominal(window_open), config, frame, noise, nullptr);
}

}  // namespace umbra::sim
