// What read_map refuses, and that it says why: missing files, other formats, other
// versions, every truncation, every flipped byte, broken structure, implausible contents.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>

#include "io/error.hpp"
#include "io/map_file.hpp"
#include "mapio/map_test_util.hpp"

namespace umbra {
namespace {

using namespace mapio::test;

/// The MapFormatError message for `bytes`; a test failure if it is accepted or fails
/// any other way.
std::string rejection(const Bytes& bytes, const std::string& what) {
  try {
    io::decode_map(bytes, "t.umap");
  } catch (const MapFormatError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": not a MapFormatError: " << e.what();
    return "<other exception>";
  }
  ADD_FAILURE() << what << ": accepted";
  return "<accepted>";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Bytes sample() { return io::encode_map(make_map(4, 5)); }

Bytes with_magic(const std::string& line, const Bytes& good) {
  Bytes b(line.begin(), line.end());
  b.insert(b.end(), good.begin() + 12, good.end());
  return b;
}

TEST(MapReject, MissingFileOrDirectoryIsAFileError) {
  const std::string dir = test_dir();
  EXPECT_THROW(io::read_map(dir + "nope.umap"), FileError);
  EXPECT_THROW(io::read_map_info(dir + "nope.umap"), FileError);
  EXPECT_THROW(io::read_map(dir), FileError);
  ASSERT_EQ(::mkfifo((dir + "fifo").c_str(), 0600), 0);
  EXPECT_THROW(io::read_map(dir + "fifo"), FileError) << "a FIFO is refused, not waited on";
  try {
    io::read_map(dir + "nope.umap");
  } catch (const FileError& e) {
    EXPECT_TRUE(has(e.what(), "nope.umap")) << e.what();
    EXPECT_FALSE(dynamic_cast<const MapFormatError*>(&e));
  }
}

TEST(MapReject, OtherFilesAreNotMaps) {
  EXPECT_TRUE(has(rejection({}, "empty"), "empty file"));
  const Bytes png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  const std::string m = rejection(png, "png");
  EXPECT_TRUE(has(m, "not a umbra map")) << m;
  EXPECT_TRUE(has(m, "\\x89PNG")) << m;
  const std::string text = "timestamp,x,y,heading,latitude,longitude\n";
  EXPECT_TRUE(has(rejection(Bytes(text.begin(), text.end()), "csv"), "not a umbra map"));
  EXPECT_TRUE(has(rejection({0x1f, 0x8b, 8, 0}, "gzip"), "not a umbra map"));
  const std::string lower = "umbra-map 1\n";
  EXPECT_TRUE(has(rejection(Bytes(lower.begin(), lower.end()), "lower case"), "not a umbra map"));
  const Bytes good = sample();
  EXPECT_TRUE(has(rejection(with_magic("UMBRA-MAP x\n", good), "x"), "malformed magic line"));
  EXPECT_TRUE(has(rejection(with_magic("UMBRA-MAP \n", good), "no digits"), "malformed magic line"));
  Bytes no_newline = good;
  for (std::size_t i = 11; i < 40; ++i) no_newline[i] = '1';
  EXPECT_TRUE(has(rejection(no_newline, "no newline"), "no end of line"));
}

TEST(MapReject, OtherVersionsSayWhichVersionTheyAre) {
  const Bytes good = sample();
  const std::string v3 = rejection(with_magic("UMBRA-MAP 3\n", good), "v3");
  EXPECT_TRUE(has(v3, "format version 3")) << v3;
  EXPECT_TRUE(has(v3, "this build reads versions 1 to 2")) << v3;
  EXPECT_TRUE(has(v3, "newer")) << v3;
  const std::string v12 = rejection(with_magic("UMBRA-MAP 12\n", good), "v12");
  EXPECT_TRUE(has(v12, "format version 12")) << v12;
  const std::string v0 = rejection(with_magic("UMBRA-MAP 0\n", good), "v0");
  EXPECT_TRUE(has(v0, "format version 0")) << v0;
  EXPECT_FALSE(has(v0, "newer")) << v0;
}

TEST(MapReject, EveryTruncationIsRejectedAndNamesWhere) {
  const Bytes full = sample();
  const Layout l = layout(full);
  for (std::size_t len = 0; len < full.size(); ++len) {
    const Bytes cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(len));
    const std::string m = rejection(cut, "cut at " + std::to_string(len));
    EXPECT_TRUE(has(m, len == 0 ? "empty file" : "truncated")) << len << ": " << m;
    for (std::size_t k = 0; k < l.frames.size(); ++k)
      if (len >= l.frames[k].start && len < l.frames[k].body + l.frames[k].body_bytes + 4) {
        EXPECT_TRUE(has(m, "frame " + std::to_string(k) + " of 4")) << len << ": " << m;
      }
  }
}

TEST(MapReject, TruncatedFilesOnDiskAreRejected) {
  const std::string dir = test_dir();
  const Bytes full = sample();
  for (std::size_t len = 0; len < full.size(); len += 29) {
    write_file(dir + "cut.umap", Bytes(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(len)));
    EXPECT_THROW(io::read_map(dir + "cut.umap"), MapFormatError) << len;
    EXPECT_THROW(io::read_map_info(dir + "cut.umap"), MapFormatError) << len;
  }
}

TEST(MapReject, EveryFlippedByteIsDetected) {
  const Bytes good = sample();
  for (std::size_t at = 0; at < good.size(); ++at)
    for (const std::uint8_t mask : {0x01, 0x10, 0x80, 0xFF}) {
      Bytes b = good;
      b[at] ^= mask;
      rejection(b, "byte " + std::to_string(at) + " ^ " + std::to_string(mask));
    }
}

TEST(MapReject, RandomDamageToALargerMapIsDetected) {
  const Bytes good = io::encode_map(make_map(60, 120, 7));
  std::mt19937 rng(42);
  std::uniform_int_distribution<std::size_t> where(0, good.size() - 1);
  std::uniform_int_distribution<int> mask(1, 255), count(1, 4);
  for (int trial = 0; trial < 1500; ++trial) {
    Bytes b = good;
    for (int k = count(rng); k > 0; --k) b[where(rng)] ^= static_cast<std::uint8_t>(mask(rng));
    rejection(b, "trial " + std::to_string(trial));
  }
}

TEST(MapReject, CorruptedFrameIsNamed) {
  Bytes b = sample();
  const Layout l = layout(b);
  b[l.frames[2].points() + 9] ^= 0x04;
  const std::string m = rejection(b, "point");
  EXPECT_TRUE(has(m, "frame 2 of 4")) << m;
  EXPECT_TRUE(has(m, "checksum mismatch")) << m;

  Bytes h = sample();
  h[layout(h).head() + 10] ^= 0x01;
  EXPECT_TRUE(has(rejection(h, "head"), "HEAD: checksum mismatch"));

  Bytes f = sample();
  const SectionAt end = layout(f).section("END ");
  f[end.payload + 9] ^= 0x01;  // the stored file checksum, END's own checksum resealed
  set_u32(f, end.crc(), crc(f, end.start, end.crc()));
  EXPECT_TRUE(has(rejection(f, "file crc"), "file checksum mismatch"));
}

TEST(MapReject, StructureErrors) {
  const Bytes good = sample();
  const Layout l = layout(good);
  Bytes trailing = good;
  trailing.push_back('x');
  EXPECT_TRUE(has(rejection(trailing, "trailing"), "after the END section"));

  const Bytes before_head = insert_section(good, l.sections[0].start, "XTRA", 0, {1, 2, 3});
  EXPECT_TRUE(has(rejection(before_head, "xtra first"), "first section must be HEAD"));

  const SectionAt& prov = l.section("PROV");
  const Bytes prov_bytes(good.begin() + static_cast<std::ptrdiff_t>(prov.start),
                         good.begin() + static_cast<std::ptrdiff_t>(prov.end()));
  Bytes twice = good;
  twice.insert(twice.begin() + static_cast<std::ptrdiff_t>(prov.end()), prov_bytes.begin(), prov_bytes.end());
  reseal(twice);
  EXPECT_TRUE(has(rejection(twice, "two PROV"), "a second PROV section"));

  // No frame section at all (a map of no frames with FRMS cut out).
  const Bytes empty = io::encode_map(Map{});
  const SectionAt frms = layout(empty).section("FRMS");
  Bytes no_frames(empty.begin(), empty.begin() + static_cast<std::ptrdiff_t>(frms.start));
  no_frames.insert(no_frames.end(), empty.begin() + static_cast<std::ptrdiff_t>(frms.end()), empty.end());
  reseal(no_frames);
  EXPECT_TRUE(has(rejection(no_frames, "no FRMS"), "no FRMS section"));

  Bytes spliced = good;
  set_u64(spliced, l.section("END ").payload, 7);
  const SectionAt end = l.section("END ");
  set_u32(spliced, end.crc(), crc(spliced, end.start, end.crc()));
  EXPECT_TRUE(has(rejection(spliced, "spliced"), "cut or spliced"));
}

TEST(MapReject, UnknownOptionalSectionsAndFutureFieldsAreSkipped) {
  const Bytes good = sample();
  const Map original = io::decode_map(good);
  const Layout l = layout(good);

  const Bytes extra = insert_section(good, l.section("FRMS").start, "XTRA", 0, Bytes(1000, 7));
  const Map a = io::decode_map(extra);
  ASSERT_EQ(a.frames.size(), original.frames.size());
  EXPECT_EQ(a.provenance, original.provenance);
  const std::string dir = test_dir();
  write_file(dir + "x.umap", extra);
  EXPECT_EQ(io::read_map_info(dir + "x.umap").skipped_sections, std::vector<std::string>{"XTRA"});
  EXPECT_EQ(io::read_map(dir + "x.umap").frames.size(), 4u);

  // Damage inside the skipped section is still detected by a full read.
  Bytes damaged = extra;
  damaged[l.section("FRMS").start + 16 + 500] ^= 1;
  EXPECT_TRUE(has(rejection(damaged, "xtra damaged"), "XTRA: checksum mismatch"));

  const Bytes critical = insert_section(good, l.section("FRMS").start, "XTRA", 1, {1, 2});
  const std::string m = rejection(critical, "critical");
  EXPECT_TRUE(has(m, "'XTRA'")) << m;
  EXPECT_TRUE(has(m, "unknown to this build")) << m;

  // A longer HEAD (fields of a later minor revision) and longer frame records.
  const Bytes head = grow(good, l.head() + 72, 8, l.sections[0].start + 8);
  EXPECT_EQ(io::decode_map(head).frames.size(), 4u);
  const FrameAt& f = l.frames[1];
  const Bytes frame = grow(good, f.body + f.body_bytes, 12, l.section("FRMS").start + 8, f.start);
  const Map b = io::decode_map(frame);
  ASSERT_EQ(b.frames.size(), 4u);
  ASSERT_EQ(b.frames[1].scan.size(), original.frames[1].scan.size());
  for (std::size_t k = 0; k < b.frames[1].scan.size(); ++k)
    EXPECT_LT((b.frames[1].scan.points[k] - original.frames[1].scan.points[k]).norm(), 1e-12);
}

/// Contents changed and resealed, so that only the plausibility checks can object.
TEST(MapReject, ImplausibleContentsAreNamed) {
  const Bytes good = sample();
  const Layout l = layout(good);
  const std::size_t head = l.head();
  const auto body = [&](std::size_t frame) { return l.frames[frame].body; };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  struct Case {
    const char* name;
    const char* expect;
    std::function<void(Bytes&)> patch;
  };
  const std::vector<Case> cases = {
      {"nan point", "frame 1 (id 13), points[2].x", [&](Bytes& b) { set_f32(b, body(1) + 112 + 16, nan); }},
      {"far point", "points[0].y", [&](Bytes& b) { set_f32(b, body(0) + 112 + 4, 5e4f); }},
      {"short normal", "frame 2 (id 16), normals[1]", [&](Bytes& b) {
         set_f32(b, body(2) + 112 + 40 + 8, 0.5f);
         set_f32(b, body(2) + 112 + 40 + 12, 0.0f);
       }},
      {"nan normal", "normals[0]", [&](Bytes& b) { set_f32(b, body(3) + 112 + 40, nan); }},
      {"asymmetric", "not symmetric", [&](Bytes& b) { set_f64(b, body(0) + 40 + 8, 0.5); }},
      {"indefinite", "not positive semi-definite", [&](Bytes& b) {
         for (int k = 0; k < 9; ++k) set_f64(b, body(0) + 40 + 8 * static_cast<std::size_t>(k), 0.0);
         set_f64(b, body(0) + 40, 1.0);
         set_f64(b, body(0) + 40 + 32, -1.0);
         set_f64(b, body(0) + 40 + 64, 1.0);
       }},
      {"duplicate id", "already used by frame 0", [&](Bytes& b) { set_u32(b, body(2), 10); }},
      {"equal time", "does not increase", [&](Bytes& b) { set_f64(b, body(2) + 8, 1000.7); set_f64(b, body(1) + 8, 1000.7); }},
      {"inf time", "timestamp_s", [&](Bytes& b) { set_f64(b, body(1) + 8, HUGE_VAL); }},
      {"heading", "pose.heading", [&](Bytes& b) { set_f64(b, body(3) + 32, 4.0); }},
      {"nan pose", "pose.y", [&](Bytes& b) { set_f64(b, body(3) + 24, std::nan("")); }},
      {"latitude", "HEAD.origin.latitude_deg", [&](Bytes& b) { set_f64(b, head + 8, 95.0); }},
      {"mounting", "HEAD.mounting.laser_in_robot.x", [&](Bytes& b) { set_f64(b, head + 32, 1e3); }},
      {"points +1", "points", [&](Bytes& b) { set_u64(b, head + 64, 21); }},
      {"points -1", "HEAD.point_count: says 19 points, the frames hold 20", [&](Bytes& b) { set_u64(b, head + 64, 19); }},
      {"frames -1", "frame count", [&](Bytes& b) { set_u64(b, head + 56, 3); }},
      {"frames +1", "frames", [&](Bytes& b) { set_u64(b, head + 56, 5); }},
      {"frame claims more points", "claims 6 points, its record has room for 5", [&](Bytes& b) { set_u32(b, body(1) + 4, 6); }},
      {"frame claims fewer points", "frame 1", [&](Bytes& b) { set_u32(b, body(1) + 4, 4); }},
      {"short frame record", "at least 112", [&](Bytes& b) { set_u32(b, l.frames[0].start, 100); }},
      {"short HEAD", "HEAD: the section has 64 bytes", [&](Bytes& b) {
         b.erase(b.begin() + static_cast<std::ptrdiff_t>(head + 64), b.begin() + static_cast<std::ptrdiff_t>(head + 72));
         set_u64(b, l.sections[0].start + 8, 64);
       }},
      {"duplicate provenance key", "appears twice", [&](Bytes& b) {
         // count, "tool", "make_map", then the second key "seed" at byte 28 becomes "tool"
         const std::string tool = "tool";
         std::copy(tool.begin(), tool.end(), b.begin() + static_cast<std::ptrdiff_t>(l.section("PROV").payload + 28));
       }},
      {"provenance count", "PROV", [&](Bytes& b) { set_u32(b, l.section("PROV").payload, 3); }},
  };
  for (const Case& c : cases) {
    Bytes b = good;
    c.patch(b);
    reseal(b);
    const std::string m = rejection(b, c.name);
    EXPECT_TRUE(has(m, c.expect)) << c.name << ": " << m;
  }
}

}  // namespace
}  // namespace umbra
