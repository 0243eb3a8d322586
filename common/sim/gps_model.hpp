#pragma once
// GPS as in the benchmark drives: a GGA fix at a fixed rate; RTK-like fixes while the
// vehicle is inside the entry window (the first entry_m of path) or the exit window
// (the last exit_m), "no fix" lines in between, as in a tunnel or an urban canyon
// (Yang et al. 2011, sections 3.4 and 5). The antenna is at the robot origin.
// Faults change chosen fixes: a float fix (quality 5, metre-level noise), a
// multipath jump (the position off by tens of metres while the quality and HDOP look
// as good as ever) or a dropout (no fix). They draw from their own noise stream, so
// adding a fault leaves every other fix's noise as it was.
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "core/sensor_data.hpp"
#include "geo/local_frame.hpp"
#include "sim/noise.hpp"

namespace umbra::sim {

/// What the receiver reports in one state.
struct GpsFixModel {
  int quality = 4;     ///< 4 RTK fixed
  int satellites = 12;
  double hdop = 0.8;
};

struct GpsConfig {
  double rate_hz = 1.0;
  double sigma_horizontal_m = 0.02;  ///< per axis (east, north)
  double sigma_vertical_m = 0.03;
  GpsFixModel fix{4, 12, 0.8};       ///< inside a window (and what a multipath jump reports)
  GpsFixModel blocked{0, 2, 99.9};   ///< outside (and in a dropout): written with latitude/longitude 0
  int minute_decimals = 5;           ///< of the written ddmm.mmmmm
};

/// Where along the path the sky is open.
struct GpsWindows {
  double entry_m = 15.0;  ///< 0: none
  double exit_m = 15.0;   ///< 0: none
  /// A long route: windows of window_m from every every_m of path on (0: none).
  double every_m = 0.0;
  double window_m = 20.0;
};

bool gps_window_open(double s_m, double path_length_m, const GpsWindows& windows);

/// Which fixes of a drive a fault covers: an interval of arc length or of time since
/// the first scan (bounds inclusive; a negative bound counts back from the end of the
/// drive), or a list of fix indices (0 the first; negative from the end, -1 the last).
struct GpsFaultSpan {
  enum class By { kArcLength, kTime, kFixes };
  By by = By::kArcLength;
  double from = 0.0;                                   ///< m or s
  double to = std::numeric_limits<double>::infinity(); ///< m or s
  std::vector<long long> fixes;                        ///< kFixes
};

enum class GpsFaultKind { kFloat, kMultipath, kDropout };

struct GpsFault {
  GpsFaultKind kind = GpsFaultKind::kDropout;
  GpsFaultSpan span;
  GpsFixModel reported{5, 9, 1.6};       ///< kFloat: what the receiver says (RTK float)
  double sigma_horizontal_m = 0.3;       ///< kFloat: per axis; replaces the nominal noise
  double sigma_vertical_m = 0.6;         ///< kFloat
  double offset_m = 20.0;                ///< kMultipath: length of the jump (> 0)
  std::optional<double> direction_rad;   ///< kMultipath: 0 east, counter-clockwise; none: drawn once per fault
};

/// The state of one fix.
struct GpsCondition {
  enum class State { kFix, kBlocked, kFloat, kMultipath, kDropout };
  State state = State::kBlocked;
  GpsFixModel reported;                                  ///< kFloat (the others use GpsConfig's models)
  double sigma_horizontal_m = 0.0;                       ///< kFloat
  double sigma_vertical_m = 0.0;                         ///< kFloat
  Eigen::Vector2d jump_m = Eigen::Vector2d::Zero();      ///< kMultipath: east, north

  /// No fault: RTK inside a window, no fix outside.
  static GpsCondition nominal(bool window_open) {
    GpsCondition c;
    c.state = window_open ? State::kFix : State::kBlocked;
    return c;
  }
};

/// Where one fix falls in its drive.
struct GpsFixPlace {
  std::size_t index = 0;  ///< of the fix, 0 the first
  std::size_t count = 0;  ///< fixes in the drive
  double s_m = 0.0;       ///< arc length
  double path_length_m = 0.0;
  double t_s = 0.0;       ///< since the first scan
  double duration_s = 0.0;
  bool window_open = false;
};

bool gps_fault_covers(const GpsFaultSpan& span, const GpsFixPlace& at);

/// A drive's faults, resolved fix by fix: the last fault in the list that covers a fix
/// decides its state; fixes no fault covers keep the nominal one.
class GpsFaultPlan {
 public:
  /// Draws the jump direction of every multipath fault without one (in list order)
  /// from fault_noise. Throws std::invalid_argument on a fault that makes no sense
  /// (an offset or a sigma not positive, no fix indices).
  GpsFaultPlan(std::vector<GpsFault> faults, NoiseStream& fault_noise);

  GpsCondition condition(const GpsFixPlace& at) const;
  const std::vector<GpsFault>& faults() const { return faults_; }

 private:
  std::vector<GpsFault> faults_;
  std::vector<Eigen::Vector2d> jumps_m_;  ///< per fault (zero unless kMultipath)
};

/// One GGA fix at the true east/north position (map frame) of the robot in the given
/// condition. Always draws three normals (east, north, up) from `noise`; a float fix
/// draws its own three from `fault_noise` instead of using them (required then:
/// std::invalid_argument when null).
GpsFix make_gps_fix(double timestamp_s, const Eigen::Vector2d& true_east_north_m, const GpsCondition& condition,
                    const GpsConfig& config, const geo::LocalFrame& frame, NoiseStream& noise,
                    NoiseStream* fault_noise = nullptr);

/// The nominal fix: RTK inside a window, no fix outside.
GpsFix make_gps_fix(double timestamp_s, const Eigen::Vector2d& true_east_north_m, bool window_open,
                    const GpsConfig& config, const geo::LocalFrame& frame, NoiseStream& noise);

}  // namespace umbra::sim
