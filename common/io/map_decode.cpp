// Map file decoder (maps/README.md). Every length read from the file is checked against
// the section it lies in and the bytes really left in the file before it is used to
// allocate or read; every section and frame checksum is verified before its contents
// are trusted; the contents are then checked for plausibility (io/map_checks.hpp).
#include <zlib.h>

#include <algorithm>
#include <charconv>

#include "io/error.hpp"
#include "io/map_checks.hpp"
#include "io/map_file.hpp"
#include "io/map_format.hpp"

namespace umbra::io::detail::map_format {

std::string tag_name(std::uint32_t tag) {
  std::string s;
  for (int k = 0; k < 4; ++k) {
    const auto c = static_cast<char>((tag >> (8 * k)) & 0xFFu);
    s += (c >= 0x20 && c < 0x7f) ? c : '?';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();  // "END "
  return s;
}

std::uint32_t crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t n) {
  uLong c = crc;
  constexpr std::size_t kChunk = 1u << 30;
  while (n > 0) {
    const std::size_t k = std::min(n, kChunk);
    c = ::crc32(c, data, static_cast<uInt>(k));
    data += k;
    n -= k;
  }
  return static_cast<std::uint32_t>(c);
}

namespace {

std::string hex32(std::uint32_t v) {
  static const char* digits = "0123456789abcdef";
  std::string s = "0x";
  for (int shift = 28; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xFu];
  return s;
}

/// Bytes as text for an error message, non-printable ones as \xNN.
std::string printable(const std::uint8_t* p, std::size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    if (p[i] >= 0x20 && p[i] < 0x7f && p[i] != '"' && p[i] != '\\') s += static_cast<char>(p[i]);
    else if (p[i] == '\n') s += "\\n";
    else s += std::string("\\x") + digits[p[i] >> 4] + digits[p[i] & 0xF];
  }
  return s;
}

std::string n(std::uint64_t v) { return std::to_string(v); }

/// Whether `frames` records holding `points` points in all can fit in `bytes` (no overflow).
bool fits(std::uint64_t frames, std::uint64_t points, std::uint64_t bytes) {
  return frames <= bytes / kMinFrameRecordBytes && points <= bytes / kBytesPerPoint &&
         frames * kMinFrameRecordBytes <= bytes - points * kBytesPerPoint;
}

struct Section {
  std::uint32_t tag = 0;
  std::uint32_t flags = 0;
  std::uint64_t length = 0;  ///< payload bytes, as the file claims
  std::uint64_t start = 0;   ///< file offset of the section header
  std::uint32_t crc = 0;     ///< running CRC of what has been read of the section
  std::string name() const { return tag_name(tag); }
};

class Decoder {
 public:
  Decoder(ByteSource& source, const std::string& name, std::vector<MapFrame>* frames)
      : src_(source), name_(name), frames_(frames) {}
  MapInfo run();

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw MapFormatError(name_, 0, field, reason);
  }
  void require(std::uint64_t bytes, const std::string& where) const;
  void read(std::uint8_t* out, std::size_t bytes, const std::string& where, Section* section);

  void read_magic();
  Section read_section_header();
  std::vector<std::uint8_t> read_payload(Section& s);
  void verify_crc(Section& s);
  void skip_section(Section& s);
  void parse_head(const std::vector<std::uint8_t>& p);
  void parse_provenance(const std::vector<std::uint8_t>& p);
  void check_frames_fit(const Section& s) const;
  void read_frames(Section& s);
  MapFrame read_frame(Section& s, std::size_t index, std::uint64_t* consumed);
  MapFrame parse_frame(const std::string& where, std::size_t index) const;
  void parse_end(const Section& s, const std::vector<std::uint8_t>& p);

  ByteSource& src_;
  const std::string& name_;
  std::vector<MapFrame>* frames_;
  MapInfo info_;
  std::vector<std::uint8_t> body_;  ///< the frame being decoded
  std::uint32_t file_crc_ = 0;
  std::uint32_t file_crc_before_section_ = 0;
  bool file_crc_complete_ = true;  ///< false once something was skipped unread
  /// Set when HEAD's counts cannot fit in the rest of the file: added to a truncation
  /// found before the frames (inside them, the frame is the better answer).
  std::string overclaim_;
  bool seen_head_ = false, seen_provenance_ = false, seen_frames_ = false, seen_self_check_ = false;
  bool seen_drives_ = false, seen_fixes_ = false, seen_graph_ = false;
  std::vector<std::uint32_t> drive_of_frame_;  ///< from DRIV (version 2), else every frame drive 0
  void parse_drives(const Section& s, const std::vector<std::uint8_t>& p);
};

void Decoder::require(std::uint64_t bytes, const std::string& where) const {
  if (bytes > src_.remaining())
    fail(where, "truncated: " + n(bytes) + " bytes needed at byte " + n(src_.offset()) + ", the file ends at byte " +
                    n(src_.size()) + overclaim_);
}

void Decoder::read(std::uint8_t* out, std::size_t bytes, const std::string& where, Section* section) {
  require(bytes, where);
  if (bytes == 0) return;  // an empty payload (out may be null: memcpy and fread want a buffer)
  src_.read(out, bytes);
  file_crc_ = crc32(file_crc_, out, bytes);
  if (section) section->crc = crc32(section->crc, out, bytes);
}

void Decoder::read_magic() {
  const std::string expected = std::string(kMagicPrefix) + std::to_string(kMinMapFormatVersion);
  if (src_.size() == 0) fail("magic", "empty file: not a umbra map");
  std::uint8_t buf[kMaxMagicLineBytes];
  const std::size_t got = static_cast<std::size_t>(std::min<std::uint64_t>(src_.size(), kMaxMagicLineBytes));
  src_.read(buf, got);
  if (std::memcmp(buf, kMagicPrefix, std::min(got, kMagicPrefixBytes)) != 0)
    fail("magic", "not a umbra map: the file starts with \"" + printable(buf, std::min<std::size_t>(got, 16)) +
                      "\", a map with \"" + expected + "\"");
  const std::uint8_t* end = std::find(buf + std::min(got, kMagicPrefixBytes), buf + got, '\n');
  if (end == buf + got) {
    if (got < kMaxMagicLineBytes) fail("magic", "truncated: the file ends inside the magic line");
    fail("magic", "malformed magic line (no end of line within " + n(kMaxMagicLineBytes) + " bytes)");
  }
  const std::string digits(reinterpret_cast<const char*>(buf) + kMagicPrefixBytes, reinterpret_cast<const char*>(end));
  std::uint32_t version = 0;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), version);
  if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size())
    fail("magic", "malformed magic line \"" + printable(buf, static_cast<std::size_t>(end - buf)) + "\"");
  info_.format_version = version;
  if (version < kMinMapFormatVersion || version > kMapFormatVersion)
    fail("format version", "the file is format version " + n(version) + "; this build reads versions " +
                               n(kMinMapFormatVersion) + " to " + n(kMapFormatVersion) +
                               (version > kMapFormatVersion ? " (written by a newer umbra)" : ""));
  const std::size_t line = static_cast<std::size_t>(end - buf) + 1;
  src_.seek(line);
  file_crc_ = crc32(0, buf, line);
}

Section Decoder::read_section_header() {
  Section s;
  s.start = src_.offset();
  file_crc_before_section_ = file_crc_;
  std::uint8_t h[kSectionHeaderBytes];
  read(h, sizeof h, "section header at byte " + n(s.start), nullptr);
  s.tag = get_u32(h);
  s.flags = get_u32(h + 4);
  s.length = get_u64(h + 8);
  s.crc = crc32(0, h, sizeof h);
  return s;
}

std::vector<std::uint8_t> Decoder::read_payload(Section& s) {
  if (s.length > src_.remaining())
    fail(s.name(), "truncated (or a corrupted length): the section at byte " + n(s.start) + " claims " + n(s.length) +
                       " bytes, only " + n(src_.remaining()) + " follow" + overclaim_);
  std::vector<std::uint8_t> payload(static_cast<std::size_t>(s.length));
  read(payload.data(), payload.size(), s.name(), &s);
  verify_crc(s);
  return payload;
}

void Decoder::verify_crc(Section& s) {
  const std::uint32_t computed = s.crc;
  std::uint8_t c[kCrcBytes];
  read(c, sizeof c, s.name() + " checksum", nullptr);
  if (get_u32(c) != computed)
    fail(s.name(), "checksum mismatch (stored " + hex32(get_u32(c)) + ", computed " + hex32(computed) +
                       "): the section at byte " + n(s.start) + " is corrupted");
}

/// Unknown optional sections (and, header only, the frames): by length, unread when
/// only the header is wanted, else read in pieces so that the checksums still hold.
void Decoder::skip_section(Section& s) {
  if (s.length > src_.remaining() || src_.remaining() - s.length < kCrcBytes)
    fail(s.name(), "truncated (or a corrupted length): the section at byte " + n(s.start) + " claims " + n(s.length) +
                       " bytes, only " + n(src_.remaining()) + " follow");
  if (!frames_) {
    src_.seek(src_.offset() + s.length + kCrcBytes);
    file_crc_complete_ = false;
    return;
  }
  std::uint8_t chunk[1 << 16];
  for (std::uint64_t left = s.length; left > 0;) {
    const std::size_t k = static_cast<std::size_t>(std::min<std::uint64_t>(left, sizeof chunk));
    read(chunk, k, s.name(), &s);
    left -= k;
  }
  verify_crc(s);
}

void Decoder::parse_head(const std::vector<std::uint8_t>& p) {
  if (p.size() < kHeadBytes)
    fail("HEAD", "the section has " + n(p.size()) + " bytes, format 1 needs at least " + n(kHeadBytes));
  info_.georeferenced = (get_u32(p.data()) & kHeadGeoreferenced) != 0;
  info_.origin = {get_f64(&p[8]), get_f64(&p[16]), get_f64(&p[24])};
  info_.mounting.laser_in_robot = Pose2(get_f64(&p[32]), get_f64(&p[40]), get_f64(&p[48]));
  info_.frame_count = get_u64(&p[56]);
  info_.point_count = get_u64(&p[64]);
  if (auto c = check_origin(info_.origin)) fail("HEAD." + c->field, c->reason);
  if (auto c = check_mounting(info_.mounting)) fail("HEAD." + c->field, c->reason);
  if (!fits(info_.frame_count, info_.point_count, src_.remaining()))
    overclaim_ = " (HEAD's " + n(info_.frame_count) + " frames and " + n(info_.point_count) +
                 " points cannot fit in the " + n(src_.remaining()) + " bytes after it)";
  seen_head_ = true;
}

void Decoder::parse_provenance(const std::vector<std::uint8_t>& p) {
  std::size_t at = 0;
  const auto take = [&](std::size_t bytes, const std::string& what) {
    if (bytes > p.size() - at) fail("PROV." + what, "runs past the end of the section");
    const std::size_t from = at;
    at += bytes;
    return from;
  };
  const auto text = [&](const std::string& what) {
    const std::size_t len = get_u32(&p[take(4, what + " length")]);
    const std::size_t from = take(len, what);
    return std::string(p.begin() + static_cast<std::ptrdiff_t>(from), p.begin() + static_cast<std::ptrdiff_t>(at));
  };
  const std::uint32_t count = get_u32(&p[take(4, "count")]);
  if (count > (p.size() - at) / 8) fail("PROV.count", n(count) + " entries cannot fit in " + n(p.size()) + " bytes");
  info_.provenance.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::string entry = "entry " + n(i);
    std::string key = text(entry + " key");
    std::string value = text(entry + " value");
    info_.provenance.emplace_back(std::move(key), std::move(value));
  }
  if (at != p.size()) fail("PROV", n(p.size() - at) + " bytes after the last entry");
  if (auto c = check_provenance(info_.provenance)) fail("PROV." + c->field, c->reason);
  seen_provenance_ = true;
}

/// HEAD's counts against the frame section's length (both already bounded by the file).
void Decoder::check_frames_fit(const Section& s) const {
  if (!fits(info_.frame_count, info_.point_count, s.length))
    fail("FRMS", "the section has " + n(s.length) + " bytes, too few for HEAD's " + n(info_.frame_count) +
                     " frames and " + n(info_.point_count) + " points");
}

void Decoder::read_frames(Section& s) {
  check_frames_fit(s);
  overclaim_.clear();
  frames_->clear();
  // Never more than the bytes really there could hold.
  frames_->reserve(static_cast<std::size_t>(std::min(info_.frame_count, src_.remaining() / kMinFrameRecordBytes)));
  FrameSequenceCheck sequence;
  std::uint64_t consumed = 0, points = 0;
  for (std::size_t i = 0; i < info_.frame_count; ++i) {
    MapFrame f = read_frame(s, i, &consumed);
    if (auto c = sequence.add(f, i)) fail(frame_label(i, f.id) + ", " + c->field, c->reason);
    points += f.scan.size();
    frames_->push_back(std::move(f));
  }
  if (consumed != s.length)
    fail("FRMS", "the section claims " + n(s.length) + " bytes but its " + n(info_.frame_count) + " frames fill " +
                     n(consumed) + ": the section length or the frame count is corrupted");
  verify_crc(s);
  if (points != info_.point_count)
    fail("HEAD.point_count", "says " + n(info_.point_count) + " points, the frames hold " + n(points));
}

MapFrame Decoder::read_frame(Section& s, std::size_t index, std::uint64_t* consumed) {
  const std::string where = "frame " + n(index) + " of " + n(info_.frame_count) + " (byte " + n(src_.offset()) + ")";
  const std::uint64_t room = s.length - *consumed;
  if (room < kMinFrameRecordBytes)
    fail(where, "runs past the end of the FRMS section: the section length or the frame count is corrupted");
  std::uint8_t length_bytes[4];
  read(length_bytes, sizeof length_bytes, where, &s);
  const std::uint32_t body_bytes = get_u32(length_bytes);
  if (body_bytes < kFrameFixedBytes)
    fail(where, "a record of " + n(body_bytes) + " bytes; a frame needs at least " + n(kFrameFixedBytes));
  if (kFrameFramingBytes + std::uint64_t{body_bytes} > room)
    fail(where, "its record of " + n(body_bytes) + " bytes runs past the end of the FRMS section (corrupted length)");
  require(std::uint64_t{body_bytes} + kCrcBytes, where);  // before allocating
  body_.resize(body_bytes);
  read(body_.data(), body_.size(), where, &s);
  const std::uint32_t computed = crc32(crc32(0, length_bytes, 4), body_.data(), body_.size());
  std::uint8_t stored[kCrcBytes];
  read(stored, sizeof stored, where, &s);
  if (get_u32(stored) != computed)
    fail(where, "checksum mismatch (stored " + hex32(get_u32(stored)) + ", computed " + hex32(computed) +
                    "): the frame is corrupted");
  *consumed += kFrameFramingBytes + body_bytes;
  return parse_frame(where, index);
}

MapFrame Decoder::parse_frame(const std::string& where, std::size_t index) const {
  const std::uint8_t* b = body_.data();
  MapFrame f;
  f.id = get_u32(b);
  const std::uint32_t count = get_u32(b + 4);
  if (count > (body_.size() - kFrameFixedBytes) / kBytesPerPoint)
    fail(where, "claims " + n(count) + " points, its record has room for " +
                    n((body_.size() - kFrameFixedBytes) / kBytesPerPoint));
  f.timestamp_s = get_f64(b + 8);
  if (!drive_of_frame_.empty()) f.drive = drive_of_frame_[index];
  f.pose = Pose2(get_f64(b + 16), get_f64(b + 24), get_f64(b + 32));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) f.covariance(r, c) = get_f64(b + 40 + 8 * (3 * r + c));
  const std::uint8_t* points = b + kFrameFixedBytes;
  const std::uint8_t* normals = points + 8 * std::size_t{count};
  f.scan.points.resize(count);
  f.scan.normals.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    f.scan.points[k] = {double{get_f32(points + 8 * k)}, double{get_f32(points + 8 * k + 4)}};
    f.scan.normals[k] = {double{get_f32(normals + 8 * k)}, double{get_f32(normals + 8 * k + 4)}};
  }
  if (auto c = check_frame(f)) fail(frame_label(index, f.id) + ", " + c->field, c->reason);
  return f;
}

void Decoder::parse_drives(const Section& s, const std::vector<std::uint8_t>& p) {
  if (info_.format_version < 2)
    fail("DRIV", "a version-" + n(info_.format_version) + " file has no DRIV section (drives came in version 2)");
  if (seen_frames_) fail("DRIV", "the section at byte " + n(s.start) + " follows FRMS; it must precede it");
  DecodedDrives d = decode_drives(p, info_.frame_count, name_);
  info_.drive_frames.assign(d.labels.size(), 0);
  for (std::uint32_t drive : d.drive_of_frame) ++info_.drive_frames[drive];
  info_.drive_labels = std::move(d.labels);
  drive_of_frame_ = std::move(d.drive_of_frame);
  seen_drives_ = true;
}

void Decoder::parse_end(const Section& s, const std::vector<std::uint8_t>& p) {
  if (!seen_frames_) fail("FRMS", "the map has no FRMS section");
  if (p.size() < kEndBytes) fail("END", "the section has " + n(p.size()) + " bytes, it needs " + n(kEndBytes));
  const std::uint64_t bytes_before = get_u64(p.data());
  const std::uint32_t stored = get_u32(&p[8]);
  if (bytes_before != s.start)
    fail("END", "says " + n(bytes_before) + " bytes precede it, there are " + n(s.start) +
                    ": the file was cut or spliced");
  if (file_crc_complete_ && stored != file_crc_before_section_)
    fail("END", "file checksum mismatch (stored " + hex32(stored) + ", computed " + hex32(file_crc_before_section_) +
                    "): the file is corrupted");
}

MapInfo Decoder::run() {
  info_.file_bytes = src_.size();
  read_magic();
  for (;;) {
    if (src_.remaining() == 0)
      fail("END", "truncated: the file ends at byte " + n(src_.size()) + " before the END section" + overclaim_);
    Section s = read_section_header();
    if (!seen_head_ && s.tag != kTagHead)
      fail("section at byte " + n(s.start), "the first section must be HEAD, found '" + s.name() + "'");
    const bool known = s.tag == kTagHead || s.tag == kTagProvenance || s.tag == kTagFrames || s.tag == kTagEnd ||
                       s.tag == kTagSelfCheck || s.tag == kTagDrives || s.tag == kTagFixes || s.tag == kTagGraph;
    if ((s.tag == kTagHead && seen_head_) || (s.tag == kTagProvenance && seen_provenance_) ||
        (s.tag == kTagFrames && seen_frames_) || (s.tag == kTagSelfCheck && seen_self_check_) ||
        (s.tag == kTagDrives && seen_drives_) || (s.tag == kTagFixes && seen_fixes_) ||
        (s.tag == kTagGraph && seen_graph_))
      fail(s.name(), "a second " + s.name() + " section at byte " + n(s.start));
    if (s.tag == kTagHead) {
      parse_head(read_payload(s));
    } else if (s.tag == kTagProvenance) {
      parse_provenance(read_payload(s));
    } else if (s.tag == kTagSelfCheck) {
      info_.self_check = decode_self_check(read_payload(s), name_);
      seen_self_check_ = true;
    } else if (s.tag == kTagFixes) {
      info_.fixes = decode_fixes(read_payload(s), info_.frame_count, name_);
      seen_fixes_ = true;
    } else if (s.tag == kTagGraph) {
      decode_graph(read_payload(s), info_.frame_count, name_, &info_.visitors, &info_.links, &info_.fix_nodes);
      seen_graph_ = true;
    } else if (s.tag == kTagDrives) {
      parse_drives(s, read_payload(s));
    } else if (s.tag == kTagFrames) {
      if (frames_) {
        read_frames(s);
      } else {
        check_frames_fit(s);
        skip_section(s);
      }
      seen_frames_ = true;
    } else if (s.tag == kTagEnd) {
      parse_end(s, read_payload(s));
      break;
    } else if (!known && (s.flags & kSectionCritical)) {
      fail("section '" + s.name() + "' at byte " + n(s.start),
           "required by the writer and unknown to this build (format " + n(kMapFormatVersion) + ")");
    } else {
      skip_section(s);
      info_.skipped_sections.push_back(s.name());
    }
  }
  if (src_.remaining() != 0)
    fail("END", n(src_.remaining()) + " bytes of unexpected data after the END section");
  return info_;
}

}  // namespace

MapInfo decode(ByteSource& source, const std::string& name, std::vector<MapFrame>* frames) {
  return Decoder(source, name, frames).run();
}

}  // namespace umbra::io::detail::map_format
