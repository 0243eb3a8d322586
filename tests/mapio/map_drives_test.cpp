// Maps of several drives (format version 2, the DRIV section; maps/README.md): the drive
// of every frame round-trips, one drive stays a version-1 file byte for byte, old files
// read as drive 0, and the reader rejects drive records that do not fit the frames.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "io/error.hpp"
#include "io/map_file.hpp"
#include "map_test_util.hpp"

namespace umbra {
namespace {

using namespace mapio::test;

/// Three drives of 4, 3 and 5 frames; each drive's clock starts again at 1000 s.
Map three_drive_map() {
  Map map = make_map(12, 6);
  const int drive_of[12] = {0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 2};
  const int first_of[3] = {0, 4, 7};
  for (std::size_t i = 0; i < map.frames.size(); ++i) {
    MapFrame& f = map.frames[i];
    f.drive = static_cast<std::uint32_t>(drive_of[i]);
    f.timestamp_s = 1000.0 + static_cast<double>(static_cast<int>(i) - first_of[drive_of[i]]);
  }
  map.drives = {"a.log", "b.log.gz", "c.bag"};
  return map;
}

std::string text(const Bytes& b, std::size_t n) { return std::string(b.begin(), b.begin() + static_cast<long>(n)); }

TEST(MapDrives, DrivesRoundTripInAVersion2File) {
  const Map map = three_drive_map();
  const Bytes bytes = io::encode_map(map);
  EXPECT_EQ(text(bytes, 12), "UMBRA-MAP 2\n");
  io::MapInfo info;
  const Map back = io::decode_map(bytes, "three.umap", &info);
  EXPECT_EQ(info.format_version, 2u);
  ASSERT_EQ(back.frames.size(), map.frames.size());
  for (std::size_t i = 0; i < map.frames.size(); ++i) EXPECT_EQ(back.frames[i].drive, map.frames[i].drive) << i;
  EXPECT_EQ(back.drives, map.drives);
  ASSERT_EQ(info.drive_frames.size(), 3u);
  EXPECT_EQ(info.drive_frames[0], 4u);
  EXPECT_EQ(info.drive_frames[1], 3u);
  EXPECT_EQ(info.drive_frames[2], 5u);
  EXPECT_EQ(io::encode_map(back), bytes);  // and back again, bit for bit
}

TEST(MapDrives, OneDriveIsStillAVersion1FileByteForByte) {
  Map map = make_map(5, 4);
  const Bytes before = io::encode_map(map);
  EXPECT_EQ(text(before, 12), "UMBRA-MAP 1\n");
  map.drives = {"only.log"};  // one drive: nothing to record
  EXPECT_EQ(io::encode_map(map), before);
  const Bytes tagged = io::encode_map(three_drive_map());
  EXPECT_EQ(layout(before).sections.size() + 1, layout(tagged).sections.size());
}

TEST(MapDrives, Version1FilesReadAsDriveZero) {
  const Map back = io::decode_map(io::encode_map(make_map(6, 3)), "v1.umap");
  for (const MapFrame& f : back.frames) EXPECT_EQ(f.drive, 0u);
  EXPECT_TRUE(back.drives.empty());
}

TEST(MapDrives, HeaderOnlyReadingSeesTheDrives) {
  const std::string path = test_dir() + "three.umap";
  io::write_map(path, three_drive_map());
  const io::MapInfo info = io::read_map_info(path);
  ASSERT_EQ(info.drive_labels.size(), 3u);
  EXPECT_EQ(info.drive_labels[1], "b.log.gz");
  EXPECT_EQ(info.drive_frames[2], 5u);
}

TEST(MapDrives, TimeMayStartAgainOnlyAtANewDrive) {
  Map map = three_drive_map();
  map.frames[5].timestamp_s = map.frames[4].timestamp_s;  // within drive 1: not increasing
  EXPECT_THROW(io::encode_map(map), std::invalid_argument);
  Map interleaved = three_drive_map();
  interleaved.frames[8].drive = 1;  // drive 1 after drive 2 started
  try {
    io::encode_map(interleaved);
    FAIL() << "an interleaved drive was written";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("drive"), std::string::npos) << e.what();
  }
}

std::string rejection(const Bytes& bytes) {
  try {
    io::decode_map(bytes, "bad.umap");
  } catch (const MapFormatError& e) {
    return e.what();
  }
  return "(accepted)";
}

/// The DRIV section's payload offset in `b`.
std::size_t driv_payload(const Bytes& b) { return layout(b).section("DRIV").payload; }

std::string resealed_rejection(Bytes b) {
  reseal(b);
  return rejection(b);
}

TEST(MapDrives, ReaderRejectsDriveRecordsThatDoNotFit) {
  const Bytes good = io::encode_map(three_drive_map());
  const std::size_t at = driv_payload(good);
  // Labels: 4 + (4+5) + (4+8) + (4+5) = 34 bytes, then the frame count.
  const std::size_t frame_count_at = at + 34;
  ASSERT_EQ(u32_at(good, frame_count_at), 12u);

  Bytes bad_drive = good;  // frame 3 of drive 7 of 3
  set_u32(bad_drive, frame_count_at + 4 + 4 * 3, 7);
  const std::string r1 = resealed_rejection(bad_drive);
  EXPECT_NE(r1.find("drive 7 of 3"), std::string::npos) << r1;

  Bytes bad_count = good;
  set_u32(bad_count, frame_count_at, 11);
  const std::string r2 = resealed_rejection(bad_count);
  EXPECT_NE(r2.find("HEAD says 12"), std::string::npos) << r2;

  Bytes as_v1 = good;  // a DRIV section in a version-1 file
  as_v1.at(10) = '1';
  const std::string r3 = resealed_rejection(as_v1);
  EXPECT_NE(r3.find("version-1 file has no DRIV"), std::string::npos) << r3;

  Bytes interleaved = good;  // frame 8 (drive 2) said to be drive 1: drive 1 again after drive 2
  set_u32(interleaved, frame_count_at + 4 + 4 * 8, 1);
  const std::string r4 = resealed_rejection(interleaved);
  EXPECT_NE(r4.find("drives in increasing order"), std::string::npos) << r4;
}

TEST(MapDrives, KeptFixesRoundTripInAnOptionalSection) {
  Map map = three_drive_map();
  MapFix f;
  f.frame = 5;
  f.timestamp_s = 1001.25;
  f.position_m = {12.5, -3.25};
  f.covariance << 4e-4, 1e-5, 1e-5, 5e-4;
  f.offset = Pose2(0.3, -0.01, 0.002);
  map.fixes = {f, f};
  map.fixes[1].frame = 11;
  const Bytes bytes = io::encode_map(map);
  EXPECT_EQ(layout(bytes).section("FIXS").length, 4u + 2u * 76u);
  const Map back = io::decode_map(bytes, "fixes.umap");
  ASSERT_EQ(back.fixes.size(), 2u);
  EXPECT_EQ(back.fixes[1].frame, 11u);
  EXPECT_DOUBLE_EQ(back.fixes[0].timestamp_s, 1001.25);
  EXPECT_DOUBLE_EQ(back.fixes[0].position_m.y(), -3.25);
  EXPECT_DOUBLE_EQ(back.fixes[0].covariance(1, 0), 1e-5);
  EXPECT_DOUBLE_EQ(back.fixes[0].offset.heading, 0.002);
  // One drive with fixes: still version 1 (FIXS is optional: older readers skip it).
  Map one = make_map(4, 3);
  one.fixes = {f};
  one.fixes[0].frame = 2;
  const Bytes v1 = io::encode_map(one);
  EXPECT_EQ(text(v1, 12), "UMBRA-MAP 1\n");
  EXPECT_EQ(io::decode_map(v1, "v1.umap").fixes.size(), 1u);
  map.fixes[1].frame = 12;  // no such frame
  EXPECT_THROW(io::encode_map(map), std::invalid_argument);
}

TEST(MapDrives, TheStoredNetworkRoundTripsInAnOptionalSection) {
  Map map = three_drive_map();
  map.visitors = {{1, 12.5, Pose2(1.0, -2.0, 0.5)}, {2, 30.25, Pose2(-3.0, 4.0, -3.0)}};
  Eigen::Matrix3d c;
  c << 1e-3, 2e-4, -3e-5, 2e-4, 2e-3, 4e-6, -3e-5, 4e-6, 9e-5;
  const std::uint32_t last = static_cast<std::uint32_t>(map.frames.size()) + 1;  // the second visitor
  map.links = {{0, 1, 0, Pose2(1.0, 0.1, 0.01), c}, {last, 2, 2, Pose2(-0.5, 0.25, -0.125), 3.0 * c}};
  MapFix fix;
  fix.frame = 3;
  fix.timestamp_s = 1003.5;
  map.fixes = {fix};
  map.fix_nodes = {{last, Pose2(0.5, -0.25, 0.125)}};
  const Bytes bytes = io::encode_map(map);
  EXPECT_EQ(text(bytes, 12), "UMBRA-MAP 2\n") << "optional: no new version beyond the drives'";
  EXPECT_EQ(layout(bytes).section("GRPH").length, 4u + 2u * 36u + 4u + 2u * 84u + 4u + 28u);
  const Map back = io::decode_map(bytes, "graph.umap");
  ASSERT_EQ(back.visitors.size(), 2u);
  EXPECT_EQ(back.visitors[1].drive, 2u);
  EXPECT_DOUBLE_EQ(back.visitors[1].timestamp_s, 30.25);
  EXPECT_DOUBLE_EQ(back.visitors[1].pose.heading, -3.0);
  ASSERT_EQ(back.links.size(), 2u);
  EXPECT_EQ(back.links[1].from, last);
  EXPECT_EQ(back.links[1].to, 2u);
  EXPECT_EQ(back.links[1].kind, 2u);
  EXPECT_DOUBLE_EQ(back.links[1].measurement.y, 0.25);
  EXPECT_EQ(back.links[1].covariance, 3.0 * c) << "symmetric, f64";
  ASSERT_EQ(back.fix_nodes.size(), 1u);
  EXPECT_EQ(back.fix_nodes[0].node, last);
  EXPECT_DOUBLE_EQ(back.fix_nodes[0].offset.y, -0.25);
  Map plain = map;  // without the section the map reads as before
  plain.visitors.clear();
  plain.links.clear();
  plain.fix_nodes.clear();
  const Map plain_back = io::decode_map(io::encode_map(plain), "plain.umap");
  EXPECT_TRUE(plain_back.links.empty() && plain_back.visitors.empty());
  map.fix_nodes.clear();  // a kept fix without its node
  EXPECT_THROW(io::encode_map(map), std::invalid_argument);
  map.fix_nodes = {{last, Pose2()}};
  map.links[1].from = last + 1;  // no such node
  EXPECT_THROW(io::encode_map(map), std::invalid_argument);
  map.links[1].from = 2;  // a node joined to itself
  EXPECT_THROW(io::encode_map(map), std::invalid_argument);
  map.links[1].from = 0;
  map.links[1].kind = 4;  // no such kind
  EXPECT_THROW(io::encode_map(map), std::invalid_argument);
}

TEST(MapDrives, UmbraMapInfoListsTheDrives) {
  const std::string dir = test_dir();
  io::write_map(dir + "three.umap", three_drive_map());
  const std::string cmd = std::string(UMBRA_BIN_DIR) + "/umbra-map info " + dir + "three.umap >" + dir + "out.txt";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Bytes out = read_file(dir + "out.txt");
  const std::string s(out.begin(), out.end());
  EXPECT_NE(s.find("drives         3"), std::string::npos) << s;
  EXPECT_NE(s.find("drive 1      3 frames, b.log.gz"), std::string::npos) << s;
  const std::string json = std::string(UMBRA_BIN_DIR) + "/umbra-map info --json " + dir + "three.umap >" + dir + "j.txt";
  ASSERT_EQ(std::system(json.c_str()), 0);
  const Bytes j = read_file(dir + "j.txt");
  const std::string js(j.begin(), j.end());
  EXPECT_NE(js.find("\"drive\": 2"), std::string::npos) << js;
  EXPECT_NE(js.find("\"frames\": 5"), std::string::npos) << js;
  EXPECT_NE(js.find("\"label\": \"c.bag\""), std::string::npos) << js;
}

}  // namespace
}  // namespace umbra
