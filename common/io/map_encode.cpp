// Map file encoder (maps/README.md): magic line, HEAD, PROV, QUAL (when the map has a
// self-check), FRMS, END.
#include <cstring>
#include <limits>
#include <stdexcept>

#include "io/map_checks.hpp"
#include "io/map_file.hpp"
#include "io/map_format.hpp"

namespace umbra::io {
namespace {

using namespace detail::map_format;

[[noreturn]] void reject(const std::string& where, const detail::MapProblem& p) {
  throw std::invalid_argument("map " + where + (where.empty() ? "" : ": ") + p.field + ": " + p.reason +
                              " (refusing to write a map the reader would reject)");
}

/// Never write what read_map would refuse.
void validate_for_writing(const Map& map) {
  if (auto c = detail::check_origin(map.origin)) reject("", *c);
  if (auto c = detail::check_mounting(map.mounting)) reject("", *c);
  if (auto c = detail::check_provenance(map.provenance)) reject("", *c);
  if (map.provenance.size() > std::numeric_limits<std::uint32_t>::max())
    reject("", {"provenance", "more than 2^32 - 1 entries"});
  for (const auto& [key, value] : map.provenance)
    if (value.size() > std::numeric_limits<std::uint32_t>::max())
      reject("", {"provenance value", "'" + key + "' is longer than 4 GiB"});
  if (map.self_check)
    if (auto c = check_self_check(*map.self_check)) reject("", *c);
  if (auto c = check_drives(map)) reject("", *c);
  if (auto c = check_fixes(map)) reject("", *c);
  if (auto c = check_graph(map)) reject("", *c);
  detail::FrameSequenceCheck sequence;
  for (std::size_t i = 0; i < map.frames.size(); ++i) {
    const MapFrame& f = map.frames[i];
    if (auto c = detail::check_frame(f)) reject(detail::frame_label(i, f.id), *c);
    if (auto c = sequence.add(f, i)) reject(detail::frame_label(i, f.id), *c);
    constexpr std::size_t kMaxPoints = (std::numeric_limits<std::uint32_t>::max() - kFrameFixedBytes) / kBytesPerPoint;
    if (f.scan.size() > kMaxPoints)
      reject(detail::frame_label(i, f.id), {"points", "more than " + std::to_string(kMaxPoints) + " points"});
  }
}

std::size_t provenance_bytes(const Map& map) {
  std::size_t bytes = 4;
  for (const auto& [key, value] : map.provenance) bytes += 8 + key.size() + value.size();
  return bytes;
}

std::size_t frames_bytes(const Map& map) {
  std::size_t bytes = 0;
  for (const MapFrame& f : map.frames) bytes += kMinFrameRecordBytes + kBytesPerPoint * f.scan.size();
  return bytes;
}

/// Writes little-endian values into a buffer sized beforehand (the encoding's exact size).
class Cursor {
 public:
  explicit Cursor(std::vector<std::uint8_t>& out) : out_(out) {}
  std::size_t at() const { return at_; }
  void u32(std::uint32_t v) {
    patch_u32(out_, at_, v);
    at_ += 4;
  }
  void u64(std::uint64_t v) {
    patch_u64(out_, at_, v);
    at_ += 8;
  }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void f32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
  }
  void raw(const std::string& s) {
    std::memcpy(out_.data() + at_, s.data(), s.size());
    at_ += s.size();
  }
  void text(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s);
  }
  /// CRC-32 of the bytes from `from` to here, appended.
  void crc_since(std::size_t from) { u32(crc32(0, out_.data() + from, at_ - from)); }

 private:
  std::vector<std::uint8_t>& out_;
  std::size_t at_ = 0;
};

/// A section: header (tag, flags, payload length), payload, CRC of header and payload.
template <typename Payload>
void put_section(Cursor& c, std::uint32_t tag, std::uint32_t flags, std::size_t length, Payload&& payload) {
  const std::size_t start = c.at();
  c.u32(tag);
  c.u32(flags);
  c.u64(length);
  payload();
  if (c.at() != start + kSectionHeaderBytes + length) throw std::logic_error("map encoder: section size mismatch");
  c.crc_since(start);
}

void put_head(Cursor& c, const Map& map, std::uint64_t point_count) {
  c.u32(map.georeferenced ? kHeadGeoreferenced : 0u);
  c.u32(0u);  // reserved
  c.f64(map.origin.latitude_deg);
  c.f64(map.origin.longitude_deg);
  c.f64(map.origin.altitude_m);
  c.f64(map.mounting.laser_in_robot.x);
  c.f64(map.mounting.laser_in_robot.y);
  c.f64(map.mounting.laser_in_robot.heading);
  c.u64(map.frames.size());
  c.u64(point_count);
}

void put_provenance(Cursor& c, const Map& map) {
  c.u32(static_cast<std::uint32_t>(map.provenance.size()));
  for (const auto& [key, value] : map.provenance) {
    c.text(key);
    c.text(value);
  }
}

/// Body length, body (fixed fields, points, normals), CRC of both.
void put_frame(Cursor& c, const MapFrame& f) {
  const std::size_t start = c.at();
  const std::size_t n = f.scan.size();
  c.u32(static_cast<std::uint32_t>(kFrameFixedBytes + kBytesPerPoint * n));
  c.u32(f.id);
  c.u32(static_cast<std::uint32_t>(n));
  c.f64(f.timestamp_s);
  c.f64(f.pose.x);
  c.f64(f.pose.y);
  c.f64(f.pose.heading);
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) c.f64(f.covariance(r, col));
  for (const Eigen::Vector2d& p : f.scan.points) {
    c.f32(static_cast<float>(p.x()));
    c.f32(static_cast<float>(p.y()));
  }
  for (const Eigen::Vector2d& d : f.scan.normals) {
    c.f32(static_cast<float>(d.x()));
    c.f32(static_cast<float>(d.y()));
  }
  c.crc_since(start);
}

}  // namespace

std::vector<std::uint8_t> encode_map(const Map& map) {
  validate_for_writing(map);
  std::uint64_t point_count = 0;
  for (const MapFrame& f : map.frames) point_count += f.scan.size();
  // One drive: version 1, byte for byte as before drives existed.
  const bool drives = has_drives(map);
  const std::uint32_t version = drives ? kMapFormatVersion : kMinMapFormatVersion;
  const std::string magic = std::string(kMagicPrefix) + std::to_string(version) + "\n";
  const std::size_t prov = provenance_bytes(map), frames = frames_bytes(map);
  const std::string quality = map.self_check ? encode_self_check(*map.self_check) : std::string();
  const std::vector<std::uint8_t> drive_bytes = drives ? encode_drives(map) : std::vector<std::uint8_t>();
  const std::vector<std::uint8_t> fix_bytes = map.fixes.empty() ? std::vector<std::uint8_t>() : encode_fixes(map);
  const bool graph = !map.links.empty();
  const std::vector<std::uint8_t> graph_bytes = graph ? encode_graph(map) : std::vector<std::uint8_t>();
  const std::size_t sections = 4 + (map.self_check ? 1 : 0) + (drives ? 1 : 0) + (map.fixes.empty() ? 0 : 1) +
                               (graph ? 1 : 0);
  std::vector<std::uint8_t> out(magic.size() + sections * (kSectionHeaderBytes + kCrcBytes) + kHeadBytes + prov +
                                quality.size() + drive_bytes.size() + fix_bytes.size() + graph_bytes.size() + frames +
                                kEndBytes);
  Cursor c(out);
  c.raw(magic);
  put_section(c, kTagHead, kSectionCritical, kHeadBytes, [&] { put_head(c, map, point_count); });
  put_section(c, kTagProvenance, 0, prov, [&] { put_provenance(c, map); });
  if (map.self_check) put_section(c, kTagSelfCheck, 0, quality.size(), [&] { c.raw(quality); });
  if (drives)
    put_section(c, kTagDrives, kSectionCritical, drive_bytes.size(), [&] {
      c.raw(std::string(drive_bytes.begin(), drive_bytes.end()));
    });
  if (!map.fixes.empty())
    put_section(c, kTagFixes, 0, fix_bytes.size(), [&] { c.raw(std::string(fix_bytes.begin(), fix_bytes.end())); });
  if (graph)
    put_section(c, kTagGraph, 0, graph_bytes.size(), [&] { c.raw(std::string(graph_bytes.begin(), graph_bytes.end())); });
  put_section(c, kTagFrames, kSectionCritical, frames, [&] {
    for (const MapFrame& f : map.frames) put_frame(c, f);
  });
  const std::size_t end_start = c.at();
  const std::uint32_t file_crc = crc32(0, out.data(), end_start);
  put_section(c, kTagEnd, kSectionCritical, kEndBytes, [&] {
    c.u64(end_start);
    c.u32(file_crc);
  });
  if (c.at() != out.size()) throw std::logic_error("map encoder: size mismatch");
  return out;
}

}  // namespace umbra::io
