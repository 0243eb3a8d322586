// The FIXS section (maps/README.md): the GPS fixes a map was anchored by, so that a
// later update anchors its frames again (optional: readers that predate it skip it).
#include <cmath>
#include <cstring>

#include "core/angles.hpp"
#include "io/error.hpp"
#include "io/map_checks.hpp"
#include "io/map_format.hpp"

namespace umbra::io::detail::map_format {
namespace {

constexpr std::size_t kFixBytes = 4 + 9 * 8;

/// Nothing when the fix is plausible, else the field and why not.
MapCheck check_fix(const MapFix& f, std::uint64_t frame_count) {
  if (f.frame >= frame_count)
    return MapProblem{"frame", std::to_string(f.frame) + " of " + std::to_string(frame_count) + " frames"};
  const double v[9] = {f.timestamp_s, f.position_m.x(), f.position_m.y(), f.covariance(0, 0), f.covariance(0, 1),
                       f.covariance(1, 1), f.offset.x, f.offset.y, f.offset.heading};
  for (double x : v)
    if (!std::isfinite(x)) return MapProblem{"value", "not finite"};
  if (std::fabs(f.position_m.x()) > map_limits::kMaxPoseCoordinate_m ||
      std::fabs(f.position_m.y()) > map_limits::kMaxPoseCoordinate_m)
    return MapProblem{"position", "outside +-1e7 m"};
  const Eigen::Matrix2d& c = f.covariance;
  if (!(c(0, 0) > 0.0 && c(1, 1) > 0.0 && c(0, 0) * c(1, 1) - c(0, 1) * c(0, 1) > 0.0) || c(0, 1) != c(1, 0))
    return MapProblem{"covariance", "not symmetric positive definite"};
  if (f.offset.heading < -kPi || f.offset.heading > kPi) return MapProblem{"offset.heading", "outside [-pi, pi]"};
  return std::nullopt;
}

}  // namespace

MapCheck check_fixes(const Map& map) {
  for (std::size_t k = 0; k < map.fixes.size(); ++k)
    if (auto c = check_fix(map.fixes[k], map.frames.size()))
      return MapProblem{"fixes[" + std::to_string(k) + "]." + c->field, c->reason};
  return std::nullopt;
}

std::vector<std::uint8_t> encode_fixes(const Map& map) {
  std::vector<std::uint8_t> out;
  out.reserve(4 + kFixBytes * map.fixes.size());
  put_u32(out, static_cast<std::uint32_t>(map.fixes.size()));
  for (const MapFix& f : map.fixes) {
    put_u32(out, f.frame);
    for (double v : {f.timestamp_s, f.position_m.x(), f.position_m.y(), f.covariance(0, 0), f.covariance(0, 1),
                     f.covariance(1, 1), f.offset.x, f.offset.y, f.offset.heading})
      put_f64(out, v);
  }
  return out;
}

std::vector<MapFix> decode_fixes(const std::vector<std::uint8_t>& p, std::uint64_t frame_count,
                                 const std::string& file) {
  if (p.size() < 4) throw MapFormatError(file, 0, "FIXS", "the section has " + std::to_string(p.size()) + " bytes");
  const std::uint32_t count = get_u32(p.data());
  if ((p.size() - 4) / kFixBytes != count || (p.size() - 4) % kFixBytes != 0)
    throw MapFormatError(file, 0, "FIXS", std::to_string(count) + " fixes need " + std::to_string(4 + kFixBytes * count) +
                                              " bytes, the section has " + std::to_string(p.size()));
  std::vector<MapFix> out(count);
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::uint8_t* b = p.data() + 4 + kFixBytes * k;
    MapFix& f = out[k];
    f.frame = get_u32(b);
    f.timestamp_s = get_f64(b + 4);
    f.position_m = {get_f64(b + 12), get_f64(b + 20)};
    f.covariance << get_f64(b + 28), get_f64(b + 36), get_f64(b + 36), get_f64(b + 44);
    f.offset = Pose2(get_f64(b + 52), get_f64(b + 60), get_f64(b + 68));
    if (auto c = check_fix(f, frame_count))
      throw MapFormatError(file, 0, "FIXS.fix " + std::to_string(k) + "." + c->field, c->reason);
  }
  return out;
}

}  // namespace umbra::io::detail::map_format
