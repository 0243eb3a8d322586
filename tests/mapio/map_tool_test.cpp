// End to end: the umbra-map program on a synthetic map, its outputs read back with the
// pose readers, PCL's PCD reader and a look at the PNG's header.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include <zlib.h>

#include "geo/local_frame.hpp"
#include "io/map_file.hpp"
#include "io/pose_file.hpp"
#include "mapio/map_test_util.hpp"

namespace umbra {
namespace {

using namespace mapio::test;
namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string out, err;
};

std::string text_of(const std::string& path) {
  const Bytes b = read_file(path);
  return std::string(b.begin(), b.end());
}

/// A tiny JSON syntax check (objects, arrays, strings, numbers, true/false/null).
class JsonCheck {
 public:
  explicit JsonCheck(const std::string& s) : s_(s) {}
  bool valid() {
    const bool ok = value();
    space();
    return ok && i_ == s_.size();
  }

 private:
  void space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    space();
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  bool string() {
    if (!eat('"')) return false;
    for (; i_ < s_.size(); ++i_) {
      if (s_[i_] == '\\') ++i_;
      else if (s_[i_] == '"') return ++i_, true;
      else if (static_cast<unsigned char>(s_[i_]) < 0x20) return false;
    }
    return false;
  }
  bool word(const char* w) {
    const std::string t(w);
    if (s_.compare(i_, t.size(), t) != 0) return false;
    i_ += t.size();
    return true;
  }
  bool number() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || std::strchr("+-.eE", s_[i_]))) ++i_;
    return i_ > start;
  }
  bool value() {
    space();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '{') {
      ++i_;
      if (eat('}')) return true;
      do {
        if (!string() || !eat(':') || !value()) return false;
      } while (eat(','));
      return eat('}');
    }
    if (c == '[') {
      ++i_;
      if (eat(']')) return true;
      do {
        if (!value()) return false;
      } while (eat(','));
      return eat(']');
    }
    if (c == '"') return string();
    return word("true") || word("false") || word("null") || number();
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

class MapTool : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path().string() + "/umbra_map_tool_" + std::to_string(::getpid()) + "/";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    map_ = make_map(30, 40);
    map_.provenance.emplace_back("parameters", "icp:\n  max_iterations: 30\n");
    io::write_map(dir_ + "m.umap", map_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static Outcome run(const std::string& args) {
    Outcome r;
    const std::string cmd = std::string(UMBRA_BIN_DIR) + "/umbra-map " + args + " >" + dir_ + "out.txt 2>" + dir_ +
                            "err.txt";
    const int status = std::system(cmd.c_str());
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = text_of(dir_ + "out.txt");
    r.err = text_of(dir_ + "err.txt");
    return r;
  }
  static std::string map() { return dir_ + "m.umap"; }

  static std::string dir_;
  static Map map_;
};
std::string MapTool::dir_;
Map MapTool::map_;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::uint32_t be32(const Bytes& b, std::size_t at) {
  return std::uint32_t{b[at]} << 24 | std::uint32_t{b[at + 1]} << 16 | std::uint32_t{b[at + 2]} << 8 | b[at + 3];
}

/// The RGB pixels of an 8-bit RGB non-interlaced PNG (all IDAT chunks inflated, the five
/// row filters undone); empty if it does not decode.
Bytes png_pixels(const Bytes& png, std::uint32_t width, std::uint32_t height) {
  Bytes z;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t len = be32(png, at);
    if (std::string(png.begin() + static_cast<std::ptrdiff_t>(at + 4), png.begin() + static_cast<std::ptrdiff_t>(at + 8)) == "IDAT")
      z.insert(z.end(), png.begin() + static_cast<std::ptrdiff_t>(at + 8),
               png.begin() + static_cast<std::ptrdiff_t>(at + 8 + len));
    at += 12 + len;
  }
  const std::size_t stride = 3 * std::size_t{width};
  Bytes raw((stride + 1) * height);
  uLongf raw_len = raw.size();
  if (::uncompress(raw.data(), &raw_len, z.data(), z.size()) != Z_OK || raw_len != raw.size()) return {};
  Bytes out(stride * height);
  for (std::size_t y = 0; y < height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= 3 ? out[y * stride + x - 3] : 0;
      const int b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const int c = x >= 3 && y > 0 ? out[(y - 1) * stride + x - 3] : 0;
      int pred = 0;
      if (filter == 1) pred = a;
      else if (filter == 2) pred = b;
      else if (filter == 3) pred = (a + b) / 2;
      else if (filter == 4) {
        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        pred = pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
      }
      out[y * stride + x] = static_cast<std::uint8_t>(raw[y * (stride + 1) + 1 + x] + pred);
    }
  }
  return out;
}

TEST_F(MapTool, HelpAndUsageErrors) {
  const Outcome help = run("--help");
  EXPECT_EQ(help.status, 0);
  for (const char* c : {"info", "validate", "export-poses", "export-pcd", "render"}) EXPECT_TRUE(has(help.out, c)) << c;
  const Outcome none = run("");
  EXPECT_EQ(none.status, 2);
  EXPECT_TRUE(has(none.err, "missing COMMAND")) << none.err;
  const Outcome bogus = run("bogus " + map());
  EXPECT_EQ(bogus.status, 2);
  EXPECT_TRUE(has(bogus.err, "unknown command 'bogus'")) << bogus.err;
  EXPECT_EQ(run("render --help").status, 0);
  const Outcome missing = run("info");
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(has(missing.err, "missing argument MAP")) << missing.err;
}

TEST_F(MapTool, InfoDescribesTheMap) {
  const Outcome r = run("info " + map());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "frames         30\n")) << r.out;
  EXPECT_TRUE(has(r.out, "points         1200\n")) << r.out;
  EXPECT_TRUE(has(r.out, "georeferenced  yes")) << r.out;
  EXPECT_TRUE(has(r.out, "48.012600000 N 7.835200000 E, 280.500 m")) << r.out;
  EXPECT_TRUE(has(r.out, "frame ids      10 .. 97\n")) << r.out;
  double path = 0.0;
  for (std::size_t i = 1; i < map_.frames.size(); ++i)
    path += translation_distance(map_.frames[i - 1].pose, map_.frames[i].pose);
  char expected[64];
  std::snprintf(expected, sizeof expected, "path length    %.1f m\n", path);
  EXPECT_TRUE(has(r.out, expected)) << r.out;
  EXPECT_TRUE(has(r.out, "  tool: make_map\n")) << r.out;
  EXPECT_TRUE(has(r.out, "  parameters: |\n    icp:\n      max_iterations: 30\n")) << r.out;
}

TEST_F(MapTool, InfoJsonIsValidJson) {
  const Outcome r = run("info --json " + map());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(JsonCheck(r.out).valid()) << r.out;
  EXPECT_TRUE(has(r.out, "\"frame_count\": 30,")) << r.out;
  EXPECT_TRUE(has(r.out, "\"point_count\": 1200,")) << r.out;
  EXPECT_TRUE(has(r.out, "\"validated\": true,")) << r.out;
  EXPECT_TRUE(has(r.out, "\"parameters\": \"icp:\\n  max_iterations: 30\\n\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"geodetic_extent\"")) << r.out;

  const Outcome h = run("info --header-only --json " + map());
  ASSERT_EQ(h.status, 0) << h.err;
  EXPECT_TRUE(JsonCheck(h.out).valid()) << h.out;
  EXPECT_TRUE(has(h.out, "\"validated\": false,")) << h.out;
  EXPECT_FALSE(has(h.out, "path_length_m")) << h.out;
  EXPECT_FALSE(JsonCheck("{\"a\": 1,}").valid());  // the checker itself can fail
}

TEST_F(MapTool, InfoShowsTheSelfCheckAsTextAndAsATopLevelJsonObject) {
  Map m = map_;
  m.self_check = MapSelfCheck{};
  m.self_check->verdict = MapSelfCheck::Verdict::kSuspect;
  m.self_check->revisit_pairs = 12;
  m.self_check->revisit_ratio = 3.5;
  m.self_check->reasons = {"places seen on different passes disagree"};
  const std::string path = dir_ + "checked.umap";
  io::write_map(path, m);
  const Outcome t = run("info " + path);
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_TRUE(has(t.out, "self-check     suspect\n")) << t.out;
  EXPECT_TRUE(has(t.out, "  revisit_pairs: 12\n")) << t.out;
  EXPECT_TRUE(has(t.out, "  revisit_ratio: 3.5000\n")) << t.out;
  EXPECT_TRUE(has(t.out, "  gps_residual_rms_m: -\n")) << t.out;  // not measured
  EXPECT_TRUE(has(t.out, "  suspect because: places seen on different passes disagree\n")) << t.out;

  for (const char* opts : {"info --json ", "info --json --header-only "}) {
    const Outcome j = run(std::string(opts) + path);
    ASSERT_EQ(j.status, 0) << j.err;
    EXPECT_TRUE(JsonCheck(j.out).valid()) << j.out;
    EXPECT_TRUE(has(j.out, "\n  \"self_check\": {\n    \"verdict\": \"suspect\",")) << j.out;  // top level
    EXPECT_TRUE(has(j.out, "\"revisit_ratio\": 3.5,")) << j.out;
    EXPECT_TRUE(has(j.out, "\"gps_residual_rms_m\": null,")) << j.out;
    EXPECT_TRUE(has(j.out, "\"reasons\": [\n      \"places seen on different passes disagree\"\n    ]")) << j.out;
  }
  const Outcome none = run("info --json " + map());  // a map without the section
  ASSERT_EQ(none.status, 0) << none.err;
  EXPECT_TRUE(has(none.out, "\"self_check\": null,")) << none.out;
  EXPECT_TRUE(has(run("info " + map()).out, "self-check     (none")) << none.out;
}

TEST_F(MapTool, ValidateExitCodes) {
  const Outcome ok = run("validate " + map());
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(has(ok.out, "valid umbra map (version 1, 30 frames, 1200 points")) << ok.out;

  Bytes bytes = read_file(map());
  Bytes bad = bytes;
  bad[layout(bad).frames[7].points() + 1] ^= 0x20;
  write_file(dir_ + "bad.umap", bad);
  const Outcome corrupt = run("validate " + dir_ + "bad.umap");
  EXPECT_EQ(corrupt.status, 2);
  EXPECT_TRUE(has(corrupt.err, "bad.umap: frame 7 of 30")) << corrupt.err;
  EXPECT_TRUE(has(corrupt.err, "checksum mismatch")) << corrupt.err;
  EXPECT_EQ(std::count(corrupt.err.begin(), corrupt.err.end(), '\n'), 1) << "one line: " << corrupt.err;

  write_file(dir_ + "cut.umap", Bytes(bytes.begin(), bytes.begin() + 5000));
  const Outcome cut = run("validate " + dir_ + "cut.umap");
  EXPECT_EQ(cut.status, 2);
  EXPECT_TRUE(has(cut.err, "truncated")) << cut.err;

  Bytes v3 = bytes;
  v3[10] = '3';
  write_file(dir_ + "v3.umap", v3);
  const Outcome future = run("validate " + dir_ + "v3.umap");
  EXPECT_EQ(future.status, 2);
  EXPECT_TRUE(has(future.err, "format version 3; this build reads versions 1 to 2")) << future.err;

  const Outcome missing = run("validate " + dir_ + "none.umap");
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(has(missing.err, "cannot open")) << missing.err;
}

TEST_F(MapTool, ExportPosesCsv) {
  const Outcome r = run("export-poses " + map() + " " + dir_ + "poses.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const io::PoseTable t = io::read_pose_csv(dir_ + "poses.csv");
  EXPECT_EQ(t.extra_columns, (std::vector<std::string>{"frame_id", "points", "sigma_x", "sigma_y", "sigma_heading"}));
  ASSERT_EQ(t.rows.size(), map_.frames.size());
  const geo::LocalFrame local(map_.origin);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const io::PoseRow& row = t.rows[i];
    const MapFrame& f = map_.frames[i];
    EXPECT_NEAR(row.timestamp_s, f.timestamp_s, 1e-6);
    EXPECT_LT(translation_distance(row.pose, f.pose), 1e-4);
    EXPECT_LT(std::fabs(angle_diff(row.pose.heading, f.pose.heading)), 1e-6);
    const GeodeticPoint g = local.to_geodetic(f.pose.translation());
    EXPECT_NEAR(row.latitude_deg, g.latitude_deg, 1e-9);
    EXPECT_NEAR(row.longitude_deg, g.longitude_deg, 1e-9);
    ASSERT_EQ(row.extra.size(), 5u);
    EXPECT_EQ(row.extra[0], std::to_string(f.id));
    EXPECT_EQ(row.extra[1], "40");
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(std::stod(row.extra[2 + static_cast<std::size_t>(k)]), std::sqrt(f.covariance(k, k)),
                  1e-5 * std::sqrt(f.covariance(k, k)));
  }
}

TEST_F(MapTool, ExportPosesTumAndFrameRange) {
  const Outcome r = run("export-poses " + map() + " " + dir_ + "poses.tum");
  ASSERT_EQ(r.status, 0) << r.err;
  const Trajectory tum = io::read_tum(dir_ + "poses.tum");
  ASSERT_EQ(tum.size(), map_.frames.size());
  for (std::size_t i = 0; i < tum.size(); ++i) {
    EXPECT_NEAR(tum[i].timestamp_s, map_.frames[i].timestamp_s, 1e-6);
    EXPECT_LT(translation_distance(tum[i].pose, map_.frames[i].pose), 1e-4);
    EXPECT_LT(std::fabs(angle_diff(tum[i].pose.heading, map_.frames[i].pose.heading)), 1e-6);
  }
  const Outcome part = run("export-poses --frames 13:19 " + map() + " " + dir_ + "part.csv");
  ASSERT_EQ(part.status, 0) << part.err;
  const io::PoseTable t = io::read_pose_csv(dir_ + "part.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0].extra[0], "13");
  EXPECT_EQ(t.rows[2].extra[0], "19");
  EXPECT_EQ(run("export-poses --format xyz " + map() + " " + dir_ + "p.x").status, 2);
}

TEST_F(MapTool, ExportPcdReadsBackWithPcl) {
  const Outcome r = run("export-pcd " + map() + " " + dir_ + "all.pcd");
  ASSERT_EQ(r.status, 0) << r.err;
  pcl::PointCloud<pcl::PointNormal> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(dir_ + "all.pcd", cloud), 0);
  ASSERT_EQ(cloud.size(), 1200u);
  std::size_t k = 0;
  for (const MapFrame& f : map_.frames)
    for (std::size_t j = 0; j < f.scan.size(); ++j, ++k) {
      const Eigen::Vector2d p = f.pose.transform(f.scan.points[j]);
      const Eigen::Vector2d n = f.pose.rotate(f.scan.normals[j]);
      const pcl::PointNormal& q = cloud[k];
      EXPECT_LT((Eigen::Vector2d(q.x, q.y) - p).norm(), 1e-4) << k;
      EXPECT_LT((Eigen::Vector2d(q.normal_x, q.normal_y) - n).norm(), 1e-5) << k;
      EXPECT_FLOAT_EQ(q.z, 0.0f);
      EXPECT_FLOAT_EQ(q.normal_z, 0.0f);
    }

  const Outcome part = run("export-pcd --frames 16:19 " + map() + " " + dir_ + "part.pcd");
  ASSERT_EQ(part.status, 0) << part.err;
  pcl::PointCloud<pcl::PointNormal> two;
  ASSERT_EQ(pcl::io::loadPCDFile(dir_ + "part.pcd", two), 0);
  ASSERT_EQ(two.size(), 80u);
  const Eigen::Vector2d first = map_.frames[2].pose.transform(map_.frames[2].scan.points[0]);  // id 16
  EXPECT_LT((Eigen::Vector2d(two[0].x, two[0].y) - first).norm(), 1e-4);

  const Outcome none = run("export-pcd --frames 1000: " + map() + " " + dir_ + "none.pcd");
  EXPECT_EQ(none.status, 2);
  EXPECT_TRUE(has(none.err, "no frame has an id in --frames 1000:")) << none.err;
  EXPECT_EQ(run("export-pcd --frames 9:3 " + map() + " " + dir_ + "none.pcd").status, 2);
  EXPECT_EQ(run("export-pcd --frames x " + map() + " " + dir_ + "none.pcd").status, 2);
  EXPECT_FALSE(fs::exists(dir_ + "none.pcd"));
}

TEST_F(MapTool, RenderWritesAPng) {
  const Outcome r = run("render --width 640 " + map() + " " + dir_ + "map.png");
  ASSERT_EQ(r.status, 0) << r.err;
  const Bytes png = read_file(dir_ + "map.png");
  ASSERT_GT(png.size(), 33u);
  const Bytes signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), png.begin()));
  EXPECT_EQ(std::string(png.begin() + 12, png.begin() + 16), "IHDR");
  const std::uint32_t width = be32(png, 16), height = be32(png, 20);
  EXPECT_EQ(width, 640u);
  EXPECT_GT(height, 200u);
  EXPECT_EQ(be32(png, 29), crc(png, 12, 29)) << "IHDR checksum";
  const Bytes pixels = png_pixels(png, width, height);
  ASSERT_EQ(pixels.size(), 3u * width * height) << "the PNG does not decode";
  // Map points are kMapPoints grey (70) blended at 35 % over white: greys from about 100
  // (overlaps) to 190, a range in which the text (30), axes (90) and grid (228) are not;
  // the path is series blue (31, 119, 180).
  std::size_t grey = 0, blue = 0;
  for (std::size_t i = 0; i < pixels.size(); i += 3) {
    const int red = pixels[i], g = pixels[i + 1], b = pixels[i + 2];
    if (red == g && g == b && red >= 100 && red < 200) ++grey;
    if (b > red + 60 && b > g + 20) ++blue;
  }
  EXPECT_GT(grey, 800u) << "map points (1200 of them)";
  EXPECT_GT(blue, 200u) << "frame path (the legend alone has under 100)";
  std::cout << "[          ] point pixels " << grey << ", path pixels " << blue << "\n";

  io::write_map(dir_ + "empty.umap", Map{});
  EXPECT_EQ(run("render " + dir_ + "empty.umap " + dir_ + "empty.png").status, 2);
  EXPECT_EQ(run("render --width 10 " + map() + " " + dir_ + "tiny.png").status, 2);
}

}  // namespace
}  // namespace umbra
