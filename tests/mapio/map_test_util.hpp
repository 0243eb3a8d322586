#pragma once
// Shared by the map file tests: synthetic maps, temporary folders, and an independent
// reading of the layout in maps/README.md (offsets of sections and frames; the byte
// fields and the "reseal" that recomputes every checksum after a test patched the bytes
// on purpose are support/map_bytes.hpp, shared with the map fuzzer).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "core/map.hpp"
#include "support/map_bytes.hpp"

namespace umbra::mapio::test {

using map_bytes::Bytes;
using map_bytes::crc;
using map_bytes::reseal;
using map_bytes::set_u32;
using map_bytes::set_u64;
using map_bytes::tag;
using map_bytes::u32_at;
using map_bytes::u64_at;

/// Folders made by test_dir(), removed when the test program exits normally.
inline std::vector<std::string>& made_dirs() {
  static struct Holder {
    std::vector<std::string> dirs;
    ~Holder() {
      for (const std::string& d : dirs) {
        std::error_code ignored;
        std::filesystem::remove_all(d, ignored);
      }
    }
  } holder;
  return holder.dirs;
}

/// A fresh folder for the running test.
inline std::string test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = ::testing::TempDir() + "umbra_mapio_" + std::to_string(::getpid()) + "_" +
                          info->test_suite_name() + "_" + info->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  made_dirs().push_back(dir);
  return dir + "/";
}

inline Bytes read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

inline void write_file(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

/// Exact equality of two doubles, bit for bit (NaN payloads included).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
/// What a double becomes after a float32 round trip.
inline double as_float(double v) { return static_cast<double>(static_cast<float>(v)); }

/// A plausible map: frames along a curve, points on a ring around each frame with
/// outward unit normals, an SPD covariance per frame, georeferenced near Freiburg.
inline Map make_map(std::size_t frames, std::size_t points_per_frame, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Map map;
  map.georeferenced = true;
  map.origin = {48.0126, 7.8352, 280.5};
  map.mounting.laser_in_robot = Pose2(0.31, -0.02, 0.01);
  map.provenance = {{"tool", "make_map"}, {"seed", std::to_string(seed)}};
  for (std::size_t i = 0; i < frames; ++i) {
    MapFrame f;
    f.id = static_cast<std::uint32_t>(10 + 3 * i);
    f.timestamp_s = 1000.0 + 0.7 * static_cast<double>(i) + 0.01 * u(rng);
    const double s = static_cast<double>(i);
    f.pose = Pose2(2.0 * s + u(rng), 5.0 * std::sin(0.1 * s) + u(rng), wrap_angle(0.3 * s + u(rng)));
    Eigen::Matrix3d a;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) a(r, c) = 0.1 * u(rng);
    f.covariance = a * a.transpose() + 1e-4 * Eigen::Matrix3d::Identity();
    for (std::size_t k = 0; k < points_per_frame; ++k) {
      const double ang = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(points_per_frame) + 0.01 * u(rng);
      const double r = 20.0 + 10.0 * u(rng);
      f.scan.points.emplace_back(r * std::cos(ang), r * std::sin(ang));
      f.scan.normals.emplace_back(-std::cos(ang + 0.2 * u(rng)), -std::sin(ang + 0.2 * u(rng)));
      f.scan.normals.back().normalize();
    }
    map.frames.push_back(std::move(f));
  }
  return map;
}

// ---- the layout, read independently of io/ (maps/README.md) ----

inline void set_f64(Bytes& b, std::size_t at, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  set_u64(b, at, bits);
}
inline void set_f32(Bytes& b, std::size_t at, float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  set_u32(b, at, bits);
}
inline float f32_at(const Bytes& b, std::size_t at) {
  const std::uint32_t bits = u32_at(b, at);
  float v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

struct FrameAt {
  std::size_t start = 0;  ///< the body length field
  std::size_t body = 0;   ///< first byte of the body
  std::size_t body_bytes = 0;
  std::size_t points() const { return body + 112; }
};
struct SectionAt {
  std::uint32_t tag = 0;
  std::size_t start = 0;    ///< the section header
  std::size_t payload = 0;  ///< first payload byte
  std::size_t length = 0;
  std::size_t crc() const { return payload + length; }
  std::size_t end() const { return payload + length + 4; }
};
struct Layout {
  std::size_t magic_bytes = 0;
  std::vector<SectionAt> sections;
  std::vector<FrameAt> frames;
  const SectionAt& section(const char* name) const {
    for (const auto& s : sections)
      if (s.tag == tag(name)) return s;
    throw std::runtime_error(std::string("no section ") + name);
  }
  std::size_t head() const { return section("HEAD").payload; }
};

/// Walks a well-formed file (sections by length, frame records by length).
inline Layout layout(const Bytes& b) {
  Layout l;
  while (b.at(l.magic_bytes) != '\n') ++l.magic_bytes;
  ++l.magic_bytes;
  for (std::size_t at = l.magic_bytes; at < b.size();) {
    SectionAt s{u32_at(b, at), at, at + 16, static_cast<std::size_t>(u64_at(b, at + 8))};
    if (s.tag == tag("FRMS"))
      for (std::size_t f = s.payload; f < s.crc();) {
        const std::size_t body_bytes = u32_at(b, f);
        if (f + 8 + body_bytes > s.crc()) break;  // a deliberately broken length
        l.frames.push_back({f, f + 4, body_bytes});
        f += 8 + body_bytes;
      }
    l.sections.push_back(s);
    at = s.end();
  }
  return l;
}


/// Inserts a section (tag, flags, payload) before the section at `before`, sealed.
inline Bytes insert_section(const Bytes& b, std::size_t before, const char* name, std::uint32_t flags,
                            const Bytes& payload) {
  Bytes s(16);
  set_u32(s, 0, tag(name));
  set_u32(s, 4, flags);
  set_u64(s, 8, payload.size());
  s.insert(s.end(), payload.begin(), payload.end());
  s.resize(s.size() + 4);
  Bytes out(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(before));
  out.insert(out.end(), s.begin(), s.end());
  out.insert(out.end(), b.begin() + static_cast<std::ptrdiff_t>(before), b.end());
  reseal(out);
  return out;
}

/// Inserts `extra` bytes at `at` and grows the length fields that contain it: the
/// section at `section_length_at` and, if given, a frame body length at `frame_length_at`.
inline Bytes grow(const Bytes& b, std::size_t at, std::size_t extra, std::size_t section_length_at,
                  std::size_t frame_length_at = 0) {
  Bytes out(b);
  out.insert(out.begin() + static_cast<std::ptrdiff_t>(at), extra, std::uint8_t{0xAB});
  set_u64(out, section_length_at, u64_at(out, section_length_at) + extra);
  if (frame_length_at) set_u32(out, frame_length_at, u32_at(out, frame_length_at) + static_cast<std::uint32_t>(extra));
  reseal(out);
  return out;
}

}  // namespace umbra::mapio::test
