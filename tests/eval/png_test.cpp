#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>

#include "io/error.hpp"
#include "io/png.hpp"

namespace umbra::io {
namespace {

std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) | (std::uint32_t{b[at + 2]} << 8) | b[at + 3];
}

struct Chunk {
  std::string type;
  std::vector<std::uint8_t> data;
};

/// Splits a PNG into chunks, checking the signature and every CRC with zlib.
std::vector<Chunk> parse_chunks(const std::vector<std::uint8_t>& png) {
  const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  EXPECT_TRUE(png.size() >= 8 && std::equal(signature, signature + 8, png.begin()));
  std::vector<Chunk> chunks;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t n = be32(png, at);
    if (at + 12 + n > png.size()) {
      ADD_FAILURE() << "chunk runs past the end";
      break;
    }
    Chunk c;
    c.type.assign(png.begin() + static_cast<long>(at) + 4, png.begin() + static_cast<long>(at) + 8);
    c.data.assign(png.begin() + static_cast<long>(at) + 8, png.begin() + static_cast<long>(at + 8 + n));
    const uLong crc = crc32(0L, png.data() + at + 4, 4 + n);
    EXPECT_EQ(crc, be32(png, at + 8 + n)) << "CRC of " << c.type;
    chunks.push_back(c);
    at += 12 + n;
  }
  EXPECT_EQ(at, png.size()) << "trailing bytes";
  return chunks;
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
}

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::set<int> filters;
};

/// An independent decoder for 8-bit RGB non-interlaced PNG (the only kind we write).
Decoded decode(const std::vector<std::uint8_t>& png) {
  Decoded d;
  std::vector<std::uint8_t> z;
  const auto chunks = parse_chunks(png);
  EXPECT_FALSE(chunks.empty());
  if (chunks.empty()) return d;
  EXPECT_EQ(chunks.front().type, "IHDR");
  EXPECT_EQ(chunks.back().type, "IEND");
  EXPECT_TRUE(chunks.back().data.empty());
  const auto& h = chunks.front().data;
  EXPECT_EQ(h.size(), 13U);
  d.width = static_cast<int>(be32(h, 0)), d.height = static_cast<int>(be32(h, 4));
  EXPECT_EQ(h[8], 8);   // bit depth
  EXPECT_EQ(h[9], 2);   // RGB
  EXPECT_EQ(h[10], 0);  // deflate
  EXPECT_EQ(h[11], 0);  // adaptive filtering
  EXPECT_EQ(h[12], 0);  // no interlace
  for (const auto& c : chunks)
    if (c.type == "IDAT") z.insert(z.end(), c.data.begin(), c.data.end());
  const std::size_t stride = 3 * static_cast<std::size_t>(d.width);
  std::vector<std::uint8_t> raw((stride + 1) * d.height);
  uLongf n = raw.size();
  EXPECT_EQ(uncompress(raw.data(), &n, z.data(), z.size()), Z_OK);
  EXPECT_EQ(n, raw.size());
  d.rgb.assign(stride * d.height, 0);
  for (int y = 0; y < d.height; ++y) {
    const int type = raw[y * (stride + 1)];
    d.filters.insert(type);
    for (std::size_t i = 0; i < stride; ++i) {
      const int x = raw[y * (stride + 1) + 1 + i];
      const int a = i >= 3 ? d.rgb[y * stride + i - 3] : 0;
      const int b = y > 0 ? d.rgb[(y - 1) * stride + i] : 0;
      const int c = (i >= 3 && y > 0) ? d.rgb[(y - 1) * stride + i - 3] : 0;
      const int pred = type == 1 ? a : type == 2 ? b : type == 3 ? (a + b) / 2 : type == 4 ? paeth(a, b, c) : 0;
      EXPECT_LE(type, 4);
      d.rgb[y * stride + i] = static_cast<std::uint8_t>(x + pred);
    }
  }
  return d;
}

/// Five kinds of rows, each predicted exactly by one PNG filter, so that the adaptive
/// encoder uses (and the round trip checks) Sub, Up, Average and Paeth: noise; a
/// horizontal gradient (Sub); a copy of the row above (Up); (left + up) / 2 (Average);
/// the row above plus a constant (Paeth).
viz::Image test_image(int w, int h) {
  viz::Image img(w, h);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  const auto u8 = [](int v) { return static_cast<std::uint8_t>(v); };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const viz::Rgb up = y > 0 ? img.pixel(x, y - 1) : viz::Rgb{};
      const viz::Rgb left = x > 0 ? img.pixel(x - 1, y) : viz::Rgb{};
      viz::Rgb c;
      switch (y % 5) {
        case 0: c = {u8(byte(rng)), u8(byte(rng)), u8(byte(rng))}; break;
        case 1: c = {u8(3 * x), u8(200 - 2 * x), u8(10 + x)}; break;
        case 2: c = up; break;
        case 3: c = {u8((left.r + up.r) / 2), u8((left.g + up.g) / 2), u8((left.b + up.b) / 2)}; break;
        default: c = {u8(up.r + 20), u8(up.g + 20), u8(up.b + 20)}; break;
      }
      img.set_pixel(x, y, c);
    }
  return img;
}

TEST(Png, RoundTripsPixelsThroughZlibWithValidCrcs) {
  const viz::Image img = test_image(23, 20);
  for (const bool adaptive : {true, false}) {
    PngOptions o;
    o.adaptive_filter = adaptive;
    const Decoded d = decode(encode_png(img, o));
    ASSERT_EQ(d.width, 23);
    ASSERT_EQ(d.height, 20);
    EXPECT_EQ(d.rgb, img.bytes()) << "adaptive " << adaptive;
    if (adaptive)
      for (int filter : {1, 2, 3, 4}) EXPECT_EQ(d.filters.count(filter), 1U) << "filter " << filter << " unused";
    else EXPECT_EQ(d.filters, std::set<int>{0});
  }
}

TEST(Png, OnePixelAndStoredCompression) {
  viz::Image img(1, 1, {1, 2, 3});
  PngOptions o;
  o.compression_level = 0;
  const Decoded d = decode(encode_png(img, o));
  EXPECT_EQ(d.rgb, (std::vector<std::uint8_t>{1, 2, 3}));
}

TEST(Png, WritesAtomicallyAndReportsFailures) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "umbra_png_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.png").string();
  const viz::Image img = test_image(8, 6);
  write_png(path, img);
  write_png(path, img);  // replaces
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, encode_png(img));
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) ++files, (void)entry;
  EXPECT_EQ(files, 1U) << "no temporary file left behind";

  try {
    write_png((dir / "missing" / "b.png").string(), img);
    ADD_FAILURE() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("missing/b.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(encode_png(viz::Image()), FileError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace umbra::io
