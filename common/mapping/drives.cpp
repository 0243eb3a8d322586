#include "mapping/drives.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace umbra::mapping {

DriveLayout drive_layout(const std::vector<KeyFrame>& frames) {
  DriveLayout out;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const int drive = frames[k].drive, previous = k == 0 ? -1 : frames[k - 1].drive;
    const std::string where = "frame " + std::to_string(k) + " (drive " + std::to_string(drive) + ")";
    if (drive == previous + 1) {
      out.spans.push_back({drive, static_cast<int>(k), static_cast<int>(k)});
    } else if (drive != previous) {
      out.message = where + " follows drive " + std::to_string(previous) +
                    ": drives must be numbered 0, 1, ... in order, each drive's frames together";
      return out;
    } else if (!(frames[k].timestamp_s > frames[k - 1].timestamp_s)) {
      out.message = where + ": the time does not increase within the drive";
      return out;
    }
    out.spans.back().end = static_cast<int>(k) + 1;
  }
  out.ok = true;
  return out;
}

DriveTimeline make_timeline(const std::vector<KeyFrame>& frames, const std::vector<GpsObservation>& gps, int drives,
                            double gap_s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> first(static_cast<std::size_t>(drives), kInf), last(static_cast<std::size_t>(drives), -kInf);
  auto extend = [&](int d, double t) {
    if (d < 0 || d >= drives) return;
    first[static_cast<std::size_t>(d)] = std::min(first[static_cast<std::size_t>(d)], t);
    last[static_cast<std::size_t>(d)] = std::max(last[static_cast<std::size_t>(d)], t);
  };
  for (const auto& f : frames) extend(f.drive, f.timestamp_s);
  for (const auto& g : gps) extend(g.drive, g.timestamp_s);
  return make_timeline(first, last, gap_s);
}

double timeline_gap_s(const GpsAnchorConfig& config) {
  return 10.0 * std::max(config.window_gap_s, config.max_time_to_frame_s) + 1000.0;
}

DriveTimeline make_timeline(const std::vector<double>& first, const std::vector<double>& last, double gap_s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  DriveTimeline out;
  out.offset_s.assign(first.size(), 0.0);
  double end = -kInf;  // end of the previous drive on the timeline
  for (std::size_t d = 0; d < out.offset_s.size(); ++d) {
    if (first[d] == kInf) continue;
    if (d > 0 && end != -kInf) out.offset_s[d] = std::max(0.0, end + gap_s - first[d]);
    end = last[d] + out.offset_s[d];
  }
  return out;
}

std::vector<KeyFrame> on_timeline(const std::vector<KeyFrame>& frames, const DriveTimeline& timeline) {
  std::vector<KeyFrame> out = frames;
  for (auto& f : out) f.timestamp_s += timeline.shift(f.drive);
  return out;
}

std::vector<GpsObservation> on_timeline(const std::vector<GpsObservation>& gps, const DriveTimeline& timeline) {
  std::vector<GpsObservation> out = gps;
  for (auto& g : out) g.timestamp_s += timeline.shift(g.drive);
  std::stable_sort(out.begin(), out.end(),
                   [](const GpsObservation& a, const GpsObservation& b) { return a.timestamp_s < b.timestamp_s; });
  return out;
}

DriveAlignment align_drive(const std::vector<GpsObservation>& gps, int drive, const GpsAnchorConfig& config) {
  DriveAlignment out;
  for (const GpsWindow& w : split_windows(gps, config.window_gap_s)) {
    if (gps[w.begin].drive != drive) continue;
    out.has_gps = true;
    out.fit = align_odometry(gps, w, config);
    if (out.fit.ok) {
      out.odometry_to_map = out.fit.odometry_to_map;
    } else {
      // Too short a window for a heading: place the first fix, keep the odometry heading.
      const auto& g = gps[w.begin];
      const Eigen::Vector2d a = g.odometry.transform(config.antenna_in_robot_m);
      out.odometry_to_map = Pose2(g.position_m.x() - a.x(), g.position_m.y() - a.y(), 0.0);
    }
    break;
  }
  return out;
}

Eigen::Matrix3d prior_covariance(const Eigen::Matrix3d& stored, double min_sigma_m, double min_sigma_rad) {
  Eigen::Matrix3d c = 0.5 * (stored + stored.transpose());
  const double floor[3] = {min_sigma_m * min_sigma_m, min_sigma_m * min_sigma_m, min_sigma_rad * min_sigma_rad};
  for (int i = 0; i < 3; ++i) c(i, i) += floor[i];
  return c;
}

bool DriveParts::all_anchored() const {
  return std::all_of(anchored.begin(), anchored.end(), [](bool a) { return a; });
}

namespace {

int find_root(std::vector<int>& parent, int d) {
  while (parent[static_cast<std::size_t>(d)] != d) {
    parent[static_cast<std::size_t>(d)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(d)])];
    d = parent[static_cast<std::size_t>(d)];
  }
  return d;
}

}  // namespace

DriveParts drive_parts(const std::vector<KeyFrame>& frames, const std::vector<Link>& links,
                       const std::vector<bool>& anchored_drive, int drives) {
  DriveParts out;
  std::vector<int> parent(static_cast<std::size_t>(std::max(drives, 0)));
  std::iota(parent.begin(), parent.end(), 0);
  for (const Link& l : links) {
    const int a = frames[static_cast<std::size_t>(l.from)].drive, b = frames[static_cast<std::size_t>(l.to)].drive;
    if (a == b) continue;
    ++out.links_between;
    parent[static_cast<std::size_t>(find_root(parent, a))] = find_root(parent, b);
  }
  std::vector<int> part_of_root(parent.size(), -1);
  for (int d = 0; d < drives; ++d) {
    const int r = find_root(parent, d);
    int& p = part_of_root[static_cast<std::size_t>(r)];
    if (p < 0) p = static_cast<int>(out.parts.size()), out.parts.emplace_back(), out.anchored.push_back(false);
    out.parts[static_cast<std::size_t>(p)].push_back(d);
    if (static_cast<std::size_t>(d) < anchored_drive.size() && anchored_drive[static_cast<std::size_t>(d)])
      out.anchored[static_cast<std::size_t>(p)] = true;
  }
  return out;
}

std::string name_drives(const std::vector<int>& drives) {
  std::string s = drives.size() == 1 ? "drive " : "drives ";
  for (std::size_t k = 0; k < drives.size(); ++k) {
    if (k > 0) s += k + 1 == drives.size() ? " and " : ", ";
    s += std::to_string(drives[k]);
  }
  return s;
}

}  // namespace umbra::mapping
