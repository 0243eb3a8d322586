// Map files: round trips, provenance, header-only reading, the writer's own checks and
// the layout of maps/README.md.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>

#include "io/error.hpp"
#include "io/map_file.hpp"
#include "mapio/map_test_util.hpp"

namespace umbra {
namespace {

using namespace mapio::test;

void expect_same_header(const Map& a, const Map& b) {
  EXPECT_EQ(a.georeferenced, b.georeferenced);
  EXPECT_TRUE(same_bits(a.origin.latitude_deg, b.origin.latitude_deg));
  EXPECT_TRUE(same_bits(a.origin.longitude_deg, b.origin.longitude_deg));
  EXPECT_TRUE(same_bits(a.origin.altitude_m, b.origin.altitude_m));
  EXPECT_TRUE(same_bits(a.mounting.laser_in_robot.x, b.mounting.laser_in_robot.x));
  EXPECT_TRUE(same_bits(a.mounting.laser_in_robot.y, b.mounting.laser_in_robot.y));
  EXPECT_TRUE(same_bits(a.mounting.laser_in_robot.heading, b.mounting.laser_in_robot.heading));
  EXPECT_EQ(a.provenance, b.provenance);
}

/// Doubles bit for bit, points and normals exactly their float32 rounding.
void expect_same_frames(const Map& a, const Map& b) {
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    const MapFrame& x = a.frames[i];
    const MapFrame& y = b.frames[i];
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_EQ(x.id, y.id);
    EXPECT_TRUE(same_bits(x.timestamp_s, y.timestamp_s));
    EXPECT_TRUE(same_bits(x.pose.x, y.pose.x));
    EXPECT_TRUE(same_bits(x.pose.y, y.pose.y));
    EXPECT_TRUE(same_bits(x.pose.heading, y.pose.heading));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(same_bits(x.covariance(r, c), y.covariance(r, c))) << r << c;
    ASSERT_EQ(x.scan.size(), y.scan.size());
    ASSERT_EQ(y.scan.normals.size(), y.scan.points.size());
    for (std::size_t k = 0; k < x.scan.size(); ++k) {
      for (int d = 0; d < 2; ++d) {
        EXPECT_TRUE(same_bits(as_float(x.scan.points[k](d)), y.scan.points[k](d))) << k;
        EXPECT_TRUE(same_bits(as_float(x.scan.normals[k](d)), y.scan.normals[k](d))) << k;
      }
      EXPECT_LT((x.scan.points[k] - y.scan.points[k]).norm(), 5e-6);  // sub-mm: float32 at <= 30 m
    }
  }
}

TEST(MapFile, RoundTripIsExactForDoublesAndFloat32ForPoints) {
  const std::string path = test_dir() + "a.umap";
  const Map map = make_map(20, 50);
  io::write_map(path, map);
  const Map back = io::read_map(path);
  expect_same_header(map, back);
  expect_same_frames(map, back);
}

TEST(MapFile, FileBytesAreTheEncoding) {
  const std::string path = test_dir() + "a.umap";
  const Map map = make_map(5, 7);
  io::write_map(path, map);
  const Bytes bytes = io::encode_map(map);
  EXPECT_EQ(read_file(path), bytes);
  EXPECT_EQ(io::encode_map(map), bytes) << "encoding must be deterministic";
  const Map back = io::decode_map(bytes);
  expect_same_frames(map, back);
}

TEST(MapFile, ProvenanceRoundTripKeepsOrderAndText) {
  Map map = make_map(2, 3);
  map.provenance = {{"tool", "umbra-mapper 0.1.0"},
                    {"source_log", "/data/freiburg-campus-map.log.gz"},
                    {"method", "optimised"},
                    {"parameters", "icp:\n  max_iterations: 30   # per pair\n  inlier_m: 0.5\n"},
                    {"statistics", "frames: 2\nrms_residual_m: 0.041"},
                    {"place", "Universit\xC3\xA4t Freiburg \xE2\x80\x94 campus"},
                    {"empty", ""},
                    {"a", std::string("nul\0inside", 10)}};
  const std::string path = test_dir() + "p.umap";
  io::write_map(path, map);
  EXPECT_EQ(io::read_map(path).provenance, map.provenance);
  EXPECT_EQ(io::read_map_info(path).provenance, map.provenance);
}

TEST(MapFile, EmptyMapsAndEmptyFramesRoundTrip) {
  const std::string dir = test_dir();
  Map empty;
  io::write_map(dir + "empty.umap", empty);
  const Map e = io::read_map(dir + "empty.umap");
  EXPECT_FALSE(e.georeferenced);
  EXPECT_TRUE(e.frames.empty());
  EXPECT_TRUE(e.provenance.empty());

  Map m = make_map(4, 6);
  m.georeferenced = false;
  m.frames[1].scan = {};
  m.frames[3].scan = {};
  io::write_map(dir + "holes.umap", m);
  const Map back = io::read_map(dir + "holes.umap");
  EXPECT_FALSE(back.georeferenced);
  expect_same_frames(m, back);
  EXPECT_EQ(io::read_map_info(dir + "holes.umap").point_count, 12u);
}

TEST(MapFile, HeadingAtPlusMinusPiAndZeroCovarianceAreValid) {
  Map m = make_map(3, 2);
  m.frames[0].pose.heading = kPi;
  m.frames[1].pose.heading = -kPi;
  m.frames[2].covariance = Eigen::Matrix3d::Zero();  // an anchored frame
  const Map back = io::decode_map(io::encode_map(m));
  expect_same_frames(m, back);
}

TEST(MapFile, InfoReadsTheHeaderOnly) {
  const std::string dir = test_dir();
  const Map map = make_map(12, 9);
  io::write_map(dir + "m.umap", map);
  const io::MapInfo info = io::read_map_info(dir + "m.umap");
  EXPECT_EQ(info.format_version, 1u);
  EXPECT_EQ(info.file_bytes, std::filesystem::file_size(dir + "m.umap"));
  EXPECT_TRUE(info.georeferenced);
  EXPECT_NEAR(info.origin.latitude_deg, 48.0126, 1e-12);
  EXPECT_NEAR(info.origin.longitude_deg, 7.8352, 1e-12);
  EXPECT_NEAR(info.origin.altitude_m, 280.5, 1e-12);
  EXPECT_NEAR(info.mounting.laser_in_robot.x, 0.31, 1e-12);
  EXPECT_EQ(info.frame_count, 12u);
  EXPECT_EQ(info.point_count, 12u * 9u);
  EXPECT_EQ(info.provenance, map.provenance);
  EXPECT_TRUE(info.skipped_sections.empty());
  io::MapInfo full;
  EXPECT_EQ(io::read_map(dir + "m.umap", &full).frames.size(), 12u);
  EXPECT_EQ(full.file_bytes, info.file_bytes);
  EXPECT_EQ(full.point_count, info.point_count);
  EXPECT_EQ(full.provenance, info.provenance);

  // A damaged point: the full read refuses it, the header-only read never looks at it.
  Bytes bytes = read_file(dir + "m.umap");
  const Layout l = layout(bytes);
  bytes[l.frames[5].points() + 3] ^= 0x40;
  write_file(dir + "bad-point.umap", bytes);
  EXPECT_THROW(io::read_map(dir + "bad-point.umap"), MapFormatError);
  EXPECT_EQ(io::read_map_info(dir + "bad-point.umap").point_count, 108u);

  // But a frame section that does not fit in the file is noticed by both.
  const Bytes cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(l.frames[6].start));
  write_file(dir + "cut.umap", cut);
  EXPECT_THROW(io::read_map_info(dir + "cut.umap"), MapFormatError);
}

TEST(MapFile, LayoutIsTheSpec) {
  const Map map = make_map(3, 4);
  const Bytes b = io::encode_map(map);
  ASSERT_GT(b.size(), 12u);
  EXPECT_EQ(std::string(b.begin(), b.begin() + 12), "UMBRA-MAP 1\n");
  const Layout l = layout(b);
  ASSERT_EQ(l.sections.size(), 4u);
  EXPECT_EQ(l.sections[0].tag, tag("HEAD"));
  EXPECT_EQ(l.sections[1].tag, tag("PROV"));
  EXPECT_EQ(l.sections[2].tag, tag("FRMS"));
  EXPECT_EQ(l.sections[3].tag, tag("END "));
  EXPECT_EQ(l.sections[0].length, 72u);
  EXPECT_EQ(l.sections[3].end(), b.size());
  EXPECT_EQ(u32_at(b, l.sections[0].start + 4), 1u) << "HEAD is critical";
  EXPECT_EQ(u32_at(b, l.sections[1].start + 4), 0u) << "PROV is optional";
  const std::size_t h = l.head();
  EXPECT_EQ(u32_at(b, h), 1u) << "georeferenced flag";
  EXPECT_EQ(u64_at(b, h + 56), 3u);
  EXPECT_EQ(u64_at(b, h + 64), 12u);
  ASSERT_EQ(l.frames.size(), 3u);
  const FrameAt& f = l.frames[1];
  EXPECT_EQ(f.body_bytes, 112u + 16u * 4u);
  EXPECT_EQ(u32_at(b, f.body), map.frames[1].id);
  EXPECT_EQ(u32_at(b, f.body + 4), 4u);
  EXPECT_FLOAT_EQ(f32_at(b, f.points() + 8), static_cast<float>(map.frames[1].scan.points[1].x()));
  EXPECT_FLOAT_EQ(f32_at(b, f.points() + 4 * 8 + 4), static_cast<float>(map.frames[1].scan.normals[0].y()));
  EXPECT_EQ(u32_at(b, f.body + f.body_bytes), crc(b, f.start, f.body + f.body_bytes));
  const SectionAt& end = l.sections[3];
  EXPECT_EQ(u64_at(b, end.payload), end.start);
  EXPECT_EQ(u32_at(b, end.payload + 8), crc(b, 0, end.start));
}

TEST(MapFile, CampusSizedMapIsAFewMegabytes) {
  const Map map = make_map(1000, 300);
  const Bytes b = io::encode_map(map);
  std::size_t provenance = 16 + 4 + 4;
  for (const auto& [k, v] : map.provenance) provenance += 8 + k.size() + v.size();
  const std::size_t expected = 12 + (16 + 72 + 4) + provenance + (16 + 1000 * (8 + 112 + 300 * 16) + 4) + (16 + 12 + 4);
  EXPECT_EQ(b.size(), expected);
  EXPECT_LT(b.size(), 5u * 1000u * 1000u);
}

/// Each mutation makes a map the reader would reject; the writer refuses it and
/// leaves no file behind.
TEST(MapFile, WriterRefusesMapsTheReaderWouldReject) {
  const std::string dir = test_dir();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* name;
    const char* expect;
    std::function<void(Map&)> mutate;
  };
  const std::vector<Case> cases = {
      {"nan point", "points[2].x", [&](Map& m) { m.frames[1].scan.points[2].x() = nan; }},
      {"far point", "points[0].y", [](Map& m) { m.frames[0].scan.points[0].y() = 2e4; }},
      {"short normal", "normals[1]", [](Map& m) { m.frames[2].scan.normals[1] *= 0.5; }},
      {"normal count", "normals", [](Map& m) { m.frames[2].scan.normals.pop_back(); }},
      {"asymmetric", "covariance", [](Map& m) { m.frames[0].covariance(0, 1) += 1e-3; }},
      {"indefinite", "covariance", [](Map& m) { m.frames[0].covariance = Eigen::Vector3d(1, -1, 1).asDiagonal(); }},
      {"inf covariance", "covariance", [&](Map& m) { m.frames[0].covariance(2, 2) = HUGE_VAL; }},
      {"duplicate id", "id", [](Map& m) { m.frames[2].id = m.frames[0].id; }},
      {"equal time", "timestamp_s", [](Map& m) { m.frames[2].timestamp_s = m.frames[1].timestamp_s; }},
      {"time backwards", "timestamp_s", [](Map& m) { m.frames[1].timestamp_s = 0.0; }},
      {"nan time", "timestamp_s", [&](Map& m) { m.frames[1].timestamp_s = nan; }},
      {"heading", "pose.heading", [](Map& m) { m.frames[1].pose.heading = 3.5; }},
      {"pose far", "pose.x", [](Map& m) { m.frames[1].pose.x = 2e7; }},
      {"latitude", "origin.latitude_deg", [](Map& m) { m.origin.latitude_deg = 91.0; }},
      {"mounting", "mounting.laser_in_robot.heading", [&](Map& m) { m.mounting.laser_in_robot.heading = nan; }},
      {"empty key", "provenance[1].key", [](Map& m) { m.provenance[1].first.clear(); }},
      {"duplicate key", "provenance[1].key", [](Map& m) { m.provenance[1].first = m.provenance[0].first; }},
      {"bad utf8", "provenance[0].value", [](Map& m) { m.provenance[0].second = "caf\xC3"; }},
  };
  for (const Case& c : cases) {
    Map m = make_map(3, 4);
    c.mutate(m);
    const std::string path = dir + "refused.umap";
    try {
      io::write_map(path, m);
      ADD_FAILURE() << c.name << ": written";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << c.name << ": " << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path)) << c.name;
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 0);
}

}  // namespace
}  // namespace umbra
