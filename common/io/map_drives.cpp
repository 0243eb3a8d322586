// The DRIV section of map format version 2 (maps/README.md): which drive every frame
// came from.
//   u32 drive count D (>= 1), D x (u32 length, UTF-8 label), u32 frame count F, F x u32 drive
#include <algorithm>
#include <limits>

#include "io/error.hpp"
#include "io/map_checks.hpp"
#include "io/map_format.hpp"

namespace umbra::io::detail::map_format {
namespace {

std::size_t drive_count(const Map& map) {
  std::size_t d = map.drives.size();
  for (const MapFrame& f : map.frames) d = std::max<std::size_t>(d, std::size_t{f.drive} + 1);
  return std::max<std::size_t>(d, 1);
}

}  // namespace

bool has_drives(const Map& map) {
  return map.drives.size() > 1 || std::any_of(map.frames.begin(), map.frames.end(),
                                              [](const MapFrame& f) { return f.drive != 0; });
}

MapCheck check_drives(const Map& map) {
  if (map.drives.size() > std::numeric_limits<std::uint32_t>::max() / 8)
    return MapProblem{"drives", "too many drives"};
  for (std::size_t d = 0; d < map.drives.size(); ++d) {
    if (!valid_utf8(map.drives[d])) return MapProblem{"drives[" + std::to_string(d) + "]", "not valid UTF-8"};
    if (map.drives[d].size() > std::numeric_limits<std::uint32_t>::max())
      return MapProblem{"drives[" + std::to_string(d) + "]", "longer than 4 GiB"};
  }
  return std::nullopt;
}

std::vector<std::uint8_t> encode_drives(const Map& map) {
  std::vector<std::uint8_t> out;
  const std::size_t d = drive_count(map);
  put_u32(out, static_cast<std::uint32_t>(d));
  for (std::size_t k = 0; k < d; ++k) {
    const std::string label = k < map.drives.size() ? map.drives[k] : std::string();
    put_u32(out, static_cast<std::uint32_t>(label.size()));
    out.insert(out.end(), label.begin(), label.end());
  }
  put_u32(out, static_cast<std::uint32_t>(map.frames.size()));
  for (const MapFrame& f : map.frames) put_u32(out, f.drive);
  return out;
}

DecodedDrives decode_drives(const std::vector<std::uint8_t>& p, std::uint64_t frame_count, const std::string& file) {
  const auto fail = [&](const std::string& field, const std::string& reason) {
    throw MapFormatError(file, 0, "DRIV." + field, reason);
  };
  std::size_t at = 0;
  const auto u32 = [&](const std::string& what) {
    if (p.size() - at < 4) fail(what, "runs past the end of the section");
    const std::uint32_t v = get_u32(&p[at]);
    at += 4;
    return v;
  };
  DecodedDrives out;
  const std::uint32_t drives = u32("count");
  if (drives == 0) fail("count", "0 drives (a map has at least one)");
  if (drives > (p.size() - at) / 4) fail("count", std::to_string(drives) + " drives cannot fit in the section");
  for (std::uint32_t d = 0; d < drives; ++d) {
    const std::string what = "label " + std::to_string(d);
    const std::uint32_t len = u32(what + " length");
    if (len > p.size() - at) fail(what, "runs past the end of the section");
    out.labels.emplace_back(p.begin() + static_cast<std::ptrdiff_t>(at), p.begin() + static_cast<std::ptrdiff_t>(at + len));
    at += len;
    if (!valid_utf8(out.labels.back())) fail(what, "not valid UTF-8");
  }
  const std::uint32_t frames = u32("frame count");
  if (frames != frame_count)
    fail("frame count", "says " + std::to_string(frames) + " frames, HEAD says " + std::to_string(frame_count));
  if (p.size() - at != 4 * std::size_t{frames})
    fail("frames", "the section holds " + std::to_string(p.size() - at) + " bytes for " + std::to_string(frames) +
                       " frames (4 each)");
  out.drive_of_frame.reserve(frames);
  for (std::uint32_t k = 0; k < frames; ++k) {
    const std::uint32_t d = get_u32(&p[at + 4 * std::size_t{k}]);
    if (d >= drives)
      fail("frame " + std::to_string(k), "drive " + std::to_string(d) + " of " + std::to_string(drives) + " drives");
    out.drive_of_frame.push_back(d);
  }
  return out;
}

}  // namespace umbra::io::detail::map_format
