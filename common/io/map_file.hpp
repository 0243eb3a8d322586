#pragma once
// Map files: the umbra::Map another vehicle loads (Yang et al. 2011, section 3.3), as a
// versioned little-endian binary file with a text magic line ("UMBRA-MAP 1"), a CRC-32
// per section, per frame and for the whole file. Layout, validity rules and forward
// compatibility: maps/README.md.
//
// Writing is atomic (temporary file beside the target, fsync, rename, fsync of the
// directory): a crash or a kill mid-write never leaves half a map and never damages a
// map already at that path. Reading validates everything and names what is wrong.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/map.hpp"

namespace umbra::io {

/// The newest format version this build writes and reads: version 2 adds the drives
/// (DRIV section). A map of one drive is written as version 1, byte for byte as before.
inline constexpr std::uint32_t kMapFormatVersion = 2;
/// The oldest version this build reads.
inline constexpr std::uint32_t kMinMapFormatVersion = 1;

/// What a map file says about itself, without its frames.
struct MapInfo {
  std::uint32_t format_version = 0;
  std::uint64_t file_bytes = 0;
  bool georeferenced = false;
  GeodeticPoint origin;
  SensorMounting mounting;
  std::uint64_t frame_count = 0;
  std::uint64_t point_count = 0;
  std::vector<std::pair<std::string, std::string>> provenance;
  std::optional<MapSelfCheck> self_check;  ///< the QUAL section, when the file has one
  /// Tags of optional sections this build does not know and skipped (newer writers).
  std::vector<std::string> skipped_sections;
  /// The DRIV section (version 2): a label and the frame count per drive; empty for a map
  /// of one drive.
  std::vector<std::string> drive_labels;
  std::vector<std::uint64_t> drive_frames;
  std::vector<MapFix> fixes;  ///< the FIXS section, when the file has one
  std::vector<MapVisitor> visitors;  ///< the GRPH section, when the file has one
  std::vector<MapLink> links;
  std::vector<MapFixNode> fix_nodes;
};

/// The complete file in memory. Throws std::invalid_argument naming the frame and field
/// when `map` is one the reader would reject (non-finite numbers, normals not unit,
/// covariance not symmetric PSD, duplicate ids, timestamps not increasing, point and
/// normal counts that differ, duplicate or empty provenance keys, ...). Points and
/// normals are stored as float32.
std::vector<std::uint8_t> encode_map(const Map& map);

/// Decodes and validates a complete file held in memory; `name` stands for the file in
/// error messages. Throws MapFormatError as read_map does.
Map decode_map(const std::vector<std::uint8_t>& bytes, const std::string& name = "<memory>", MapInfo* info = nullptr);

/// Writes `map` atomically (see above). Throws std::invalid_argument for an invalid map
/// (nothing is written) and FileError naming `path` when the file cannot be written (the
/// temporary file is removed and a previous file at `path` is left as it was).
void write_map(const std::string& path, const Map& map);

/// Reads and validates a map. Throws FileError when the file cannot be opened or read,
/// MapFormatError naming the section, frame and field when it is not a umbra map, of
/// another format version, truncated, corrupted or implausible. Every size in the file
/// is checked against the bytes really present before anything is allocated. With
/// `info`, also returns what read_map_info would (version, size, skipped sections).
Map read_map(const std::string& path, MapInfo* info = nullptr);

/// Reads only the header sections (HEAD, PROV, END) and checks that the frame section
/// fits in the file, without reading points: checksums of those sections are verified,
/// the frames and the whole-file checksum are not (use read_map to validate fully).
MapInfo read_map_info(const std::string& path);

}  // namespace umbra::io
