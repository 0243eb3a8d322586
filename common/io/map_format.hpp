#pragma once
// The byte layout of map files (maps/README.md), private to io/: section tags, sizes,
// little-endian encoding, CRC-32, and the byte source the decoder reads from.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/map.hpp"
#include "io/map_checks.hpp"

namespace umbra::io {
struct MapInfo;
}

namespace umbra::io::detail::map_format {

inline constexpr char kMagicPrefix[] = "UMBRA-MAP ";  ///< then the decimal version and '\n'
inline constexpr std::size_t kMagicPrefixBytes = sizeof(kMagicPrefix) - 1;
inline constexpr std::size_t kMaxMagicLineBytes = 32;

constexpr std::uint32_t make_tag(const char (&s)[5]) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(s[0])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[3])) << 24;
}
inline constexpr std::uint32_t kTagHead = make_tag("HEAD");
inline constexpr std::uint32_t kTagProvenance = make_tag("PROV");
inline constexpr std::uint32_t kTagFrames = make_tag("FRMS");
inline constexpr std::uint32_t kTagEnd = make_tag("END ");
inline constexpr std::uint32_t kTagSelfCheck = make_tag("QUAL");  ///< optional: the map's self-check
inline constexpr std::uint32_t kTagDrives = make_tag("DRIV");  ///< version 2: the drive of every frame
inline constexpr std::uint32_t kTagFixes = make_tag("FIXS");   ///< optional: the GPS fixes of the map
inline constexpr std::uint32_t kTagGraph = make_tag("GRPH");   ///< optional: the stored network

/// Section flag bit 0: a reader that does not know the tag must reject the file.
inline constexpr std::uint32_t kSectionCritical = 1;
inline constexpr std::uint32_t kHeadGeoreferenced = 1;  ///< HEAD flags bit 0

inline constexpr std::size_t kSectionHeaderBytes = 16;  ///< tag u32, flags u32, length u64
inline constexpr std::size_t kCrcBytes = 4;
inline constexpr std::size_t kHeadBytes = 72;           ///< HEAD payload in version 1
inline constexpr std::size_t kFrameFixedBytes = 112;    ///< frame body before the points
inline constexpr std::size_t kFrameFramingBytes = 8;    ///< body length u32 + CRC u32
inline constexpr std::size_t kMinFrameRecordBytes = kFrameFixedBytes + kFrameFramingBytes;
inline constexpr std::size_t kBytesPerPoint = 16;       ///< point and normal, 2 float32 each
inline constexpr std::size_t kEndBytes = 12;            ///< bytes before u64, file CRC u32

/// Four printable characters, others as '?'.
std::string tag_name(std::uint32_t tag);

/// zlib CRC-32 (ISO-HDLC), continued from `crc` (0 to start).
std::uint32_t crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t n);

// Little-endian appenders (the optional sections' payloads).
inline void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}
inline void put_f64(std::vector<std::uint8_t>& out, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<std::uint8_t>(bits >> (8 * k)));
}

// Little-endian writers into a buffer sized beforehand.
inline void patch_u32(std::vector<std::uint8_t>& out, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(v >> (8 * k));
}
inline void patch_u64(std::vector<std::uint8_t>& out, std::size_t at, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) out[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(v >> (8 * k));
}

// Little-endian readers.
inline std::uint32_t get_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
inline std::uint64_t get_u64(const std::uint8_t* p) {
  return static_cast<std::uint64_t>(get_u32(p)) | static_cast<std::uint64_t>(get_u32(p + 4)) << 32;
}
inline double get_f64(const std::uint8_t* p) {
  const std::uint64_t bits = get_u64(p);
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
inline float get_f32(const std::uint8_t* p) {
  const std::uint32_t bits = get_u32(p);
  float v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

/// The QUAL section's payload (io/map_self_check.cpp); decoding throws MapFormatError
/// naming `file` and the field.
std::string encode_self_check(const MapSelfCheck& check);
MapSelfCheck decode_self_check(const std::vector<std::uint8_t>& payload, const std::string& file);
MapCheck check_self_check(const MapSelfCheck& check);

/// The DRIV section (io/map_drives.cpp): the drive labels, then the drive of every frame.
/// Written when the map has several drives (or a frame of a drive other than 0).
bool has_drives(const Map& map);
std::vector<std::uint8_t> encode_drives(const Map& map);
struct DecodedDrives {
  std::vector<std::string> labels;
  std::vector<std::uint32_t> drive_of_frame;
};
DecodedDrives decode_drives(const std::vector<std::uint8_t>& payload, std::uint64_t frame_count,
                            const std::string& file);
MapCheck check_drives(const Map& map);

/// The FIXS section (io/map_fixes.cpp): u32 count, then per fix u32 frame index and f64
/// timestamp, east, north, covariance xx, xy, yy, offset x, y, heading (76 bytes).
std::vector<std::uint8_t> encode_fixes(const Map& map);
std::vector<MapFix> decode_fixes(const std::vector<std::uint8_t>& payload, std::uint64_t frame_count,
                                 const std::string& file);
MapCheck check_fixes(const Map& map);

/// The GRPH section (io/map_graph.cpp): u32 visitor count, per visitor u32 drive, f64
/// timestamp, f64 x, y, heading (36 bytes); u32 link count, per link u32 from, u32 to,
/// u32 kind, f64 x, y, heading of the measurement and its covariance's upper triangle as
/// 6 f64 (xx xy xh yy yh hh): 84 bytes; u32 fix count, per kept fix u32 node, f64 x, y,
/// heading of its offset (28 bytes).
std::vector<std::uint8_t> encode_graph(const Map& map);
void decode_graph(const std::vector<std::uint8_t>& payload, std::uint64_t frame_count, const std::string& file,
                  std::vector<MapVisitor>* visitors, std::vector<MapLink>* links, std::vector<MapFixNode>* fix_nodes);
MapCheck check_graph(const Map& map);

/// What the decoder reads from: a file or memory, of a size known up front so that every
/// length in the file can be checked against the bytes really there before allocating.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  std::uint64_t size() const { return size_; }
  std::uint64_t offset() const { return offset_; }
  std::uint64_t remaining() const { return size_ - offset_; }
  /// Reads exactly n <= remaining() bytes; throws FileError when the read fails.
  virtual void read(std::uint8_t* out, std::size_t n) = 0;
  /// Moves to `offset` <= size().
  virtual void seek(std::uint64_t offset) = 0;

 protected:
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
};

class MemorySource : public ByteSource {
 public:
  explicit MemorySource(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) { size_ = bytes.size(); }
  void read(std::uint8_t* out, std::size_t n) override {
    std::memcpy(out, bytes_.data() + offset_, n);
    offset_ += n;
  }
  void seek(std::uint64_t offset) override { offset_ = offset; }

 private:
  const std::vector<std::uint8_t>& bytes_;
};

/// Decodes the file in `source` (named `name` in errors) and returns its header. With
/// `frames` the frame section is read and validated and the whole-file CRC verified;
/// without, the frame section and unknown sections are skipped by their length.
MapInfo decode(ByteSource& source, const std::string& name, std::vector<MapFrame>* frames);

}  // namespace umbra::io::detail::map_format
