#include "io/map_checks.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <unordered_set>

#include "core/angles.hpp"
#include "io/text_format.hpp"

namespace umbra::io::detail {
namespace {

using namespace map_limits;

std::string num(double v) {
  std::string s;
  append_exact(&s, v);
  return s;
}

MapCheck problem(std::string field, std::string reason) { return MapProblem{std::move(field), std::move(reason)}; }

/// Nothing when v is finite and |v| <= limit, else why not (no strings built when fine:
/// this runs for every point of a map).
std::optional<std::string> out_of_bounds(double v, double limit, const char* unit) {
  if (!std::isfinite(v)) return "not finite (" + num(v) + ")";
  if (std::fabs(v) > limit) return num(v) + " " + unit + " is outside +-" + num(limit) + " " + unit;
  return std::nullopt;
}

MapCheck check_bounded(const std::string& field, double v, double limit, const char* unit) {
  if (auto why = out_of_bounds(v, limit, unit)) return problem(field, *why);
  return std::nullopt;
}

MapCheck check_heading(const std::string& field, double heading_rad) {
  if (!std::isfinite(heading_rad)) return problem(field, "not finite (" + num(heading_rad) + ")");
  if (heading_rad < -kPi || heading_rad > kPi) return problem(field, num(heading_rad) + " rad is outside [-pi, pi]");
  return std::nullopt;
}

MapCheck check_pose(const std::string& prefix, const Pose2& p, double max_coordinate_m) {
  if (auto c = check_bounded(prefix + ".x", p.x, max_coordinate_m, "m")) return c;
  if (auto c = check_bounded(prefix + ".y", p.y, max_coordinate_m, "m")) return c;
  return check_heading(prefix + ".heading", p.heading);
}

MapCheck check_points(const ScanPoints& scan) {
  if (scan.points.size() != scan.normals.size())
    return problem("normals", std::to_string(scan.normals.size()) + " normals for " +
                                  std::to_string(scan.points.size()) + " points");
  const auto at = [](std::size_t i) { return "[" + std::to_string(i) + "]"; };
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const Eigen::Vector2d& p = scan.points[i];
    if (auto why = out_of_bounds(p.x(), kMaxPointCoordinate_m, "m")) return problem("points" + at(i) + ".x", *why);
    if (auto why = out_of_bounds(p.y(), kMaxPointCoordinate_m, "m")) return problem("points" + at(i) + ".y", *why);
    const Eigen::Vector2d& n = scan.normals[i];
    if (!n.allFinite()) return problem("normals" + at(i), "not finite (" + num(n.x()) + ", " + num(n.y()) + ")");
    if (std::fabs(n.norm() - 1.0) > kNormalLengthTolerance)
      return problem("normals" + at(i), "length " + num(n.norm()) + " is not 1 (tolerance " +
                                            num(kNormalLengthTolerance) + ")");
  }
  return std::nullopt;
}

bool control_character(unsigned char c) { return c < 0x20 || c == 0x7f; }

}  // namespace

MapCheck check_origin(const GeodeticPoint& o) {
  if (!std::isfinite(o.latitude_deg) || o.latitude_deg < -90.0 || o.latitude_deg > 90.0)
    return problem("origin.latitude_deg", num(o.latitude_deg) + " is not in [-90, 90]");
  if (!std::isfinite(o.longitude_deg) || o.longitude_deg < -180.0 || o.longitude_deg > 180.0)
    return problem("origin.longitude_deg", num(o.longitude_deg) + " is not in [-180, 180]");
  return check_bounded("origin.altitude_m", o.altitude_m, kMaxAltitude_m, "m");
}

MapCheck check_mounting(const SensorMounting& m) {
  return check_pose("mounting.laser_in_robot", m.laser_in_robot, kMaxMountingOffset_m);
}

MapCheck check_covariance(const Eigen::Matrix3d& c) {
  if (!c.allFinite()) return problem("covariance", "has a non-finite entry");
  const double scale = c.cwiseAbs().maxCoeff();
  const double asymmetry = (c - c.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > kSymmetryTolerance * scale)
    return problem("covariance", "not symmetric (largest |C_ij - C_ji| = " + num(asymmetry) + ")");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (c + c.transpose()), Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) return problem("covariance", "eigen decomposition failed");
  const Eigen::Vector3d& values = eig.eigenvalues();  // ascending
  const double largest = values.cwiseAbs().maxCoeff();
  if (values(0) < -kEigenvalueTolerance * largest)
    return problem("covariance", "not positive semi-definite (eigenvalue " + num(values(0)) + ")");
  return std::nullopt;
}

MapCheck check_frame(const MapFrame& f) {
  if (!std::isfinite(f.timestamp_s)) return problem("timestamp_s", "not finite (" + num(f.timestamp_s) + ")");
  if (auto c = check_pose("pose", f.pose, kMaxPoseCoordinate_m)) return c;
  if (auto c = check_covariance(f.covariance)) return c;
  return check_points(f.scan);
}

bool valid_utf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t extra = 0;
    std::uint32_t code = 0;
    if (c < 0x80) extra = 0, code = c;
    else if ((c & 0xE0) == 0xC0) extra = 1, code = c & 0x1Fu;
    else if ((c & 0xF0) == 0xE0) extra = 2, code = c & 0x0Fu;
    else if ((c & 0xF8) == 0xF0) extra = 3, code = c & 0x07u;
    else return false;
    if (i + extra >= text.size() && extra > 0) return false;  // sequence cut short
    for (std::size_t k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(text[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      code = (code << 6) | (cc & 0x3Fu);
    }
    static constexpr std::uint32_t kMinCode[] = {0, 0x80, 0x800, 0x10000};
    if (code < kMinCode[extra] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += extra + 1;
  }
  return true;
}

MapCheck check_provenance(const std::vector<std::pair<std::string, std::string>>& provenance) {
  std::unordered_set<std::string> keys;
  for (std::size_t i = 0; i < provenance.size(); ++i) {
    const auto& [key, value] = provenance[i];
    const std::string field = "provenance[" + std::to_string(i) + "]";
    if (key.empty()) return problem(field + ".key", "empty");
    if (key.size() > kMaxProvenanceKeyBytes)
      return problem(field + ".key", "longer than " + std::to_string(kMaxProvenanceKeyBytes) + " bytes");
    for (const char ch : key)
      if (control_character(static_cast<unsigned char>(ch)))
        return problem(field + ".key", "contains a control character");
    if (!valid_utf8(key)) return problem(field + ".key", "not valid UTF-8");
    if (!valid_utf8(value)) return problem(field + ".value", "not valid UTF-8 (key '" + key + "')");
    if (!keys.insert(key).second) return problem(field + ".key", "'" + key + "' appears twice");
  }
  return std::nullopt;
}

MapCheck FrameSequenceCheck::add(const MapFrame& f, std::size_t index) {
  const auto [it, inserted] = index_of_id_.emplace(f.id, index);
  if (!inserted) return problem("id", std::to_string(f.id) + " is already used by frame " + std::to_string(it->second));
  if (any_ && f.drive < last_drive_)
    return problem("drive", std::to_string(f.drive) + " after drive " + std::to_string(last_drive_) +
                                ": each drive's frames must be together, drives in increasing order");
  if (any_ && f.drive == last_drive_ && !(f.timestamp_s > last_timestamp_s_))
    return problem("timestamp_s", num(f.timestamp_s) + " s does not increase (previous frame: " +
                                      num(last_timestamp_s_) + " s)");
  any_ = true;
  last_timestamp_s_ = f.timestamp_s;
  last_drive_ = f.drive;
  return std::nullopt;
}

std::string frame_label(std::size_t index, std::uint32_t id) {
  return "frame " + std::to_string(index) + " (id " + std::to_string(id) + ")";
}

}  // namespace umbra::io::detail
