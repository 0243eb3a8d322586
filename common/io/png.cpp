#include "io/png.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>

#include "io/atomic_file.hpp"
#include "io/error.hpp"

namespace umbra::io {
namespace {

constexpr std::array<std::uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr int kBytesPerPixel = 3;

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

std::uint32_t crc_of(std::uint32_t crc, const std::uint8_t* data, std::size_t n) {
  uLong c = crc;
  while (n > 0) {  // crc32() takes a uInt length
    const auto step = static_cast<uInt>(std::min<std::size_t>(n, 1U << 30));
    c = crc32(c, data, step);
    data += step, n -= step;
  }
  return static_cast<std::uint32_t>(c);
}

void append_chunk(std::vector<std::uint8_t>& out, const char (&type)[5], const std::vector<std::uint8_t>& data) {
  if (data.size() > 0x7FFFFFFFU) throw FileError("<png>", 0, type, "chunk larger than 2^31 - 1 bytes");
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  put_u32(out, crc_of(0, out.data() + type_at, 4 + data.size()));
}

std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(a);
  return static_cast<std::uint8_t>(pb <= pc ? b : c);
}

/// Row `cur` filtered with PNG filter `type` (0 None, 1 Sub, 2 Up, 3 Average, 4 Paeth)
/// against the previous row `prev` (all zero above the first row).
void filter_row(int type, const std::uint8_t* cur, const std::uint8_t* prev, std::size_t n, std::uint8_t* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const int a = i >= kBytesPerPixel ? cur[i - kBytesPerPixel] : 0;
    const int b = prev[i];
    const int c = i >= kBytesPerPixel ? prev[i - kBytesPerPixel] : 0;
    int predictor = 0;
    switch (type) {
      case 1: predictor = a; break;
      case 2: predictor = b; break;
      case 3: predictor = (a + b) / 2; break;
      case 4: predictor = paeth(a, b, c); break;
      default: break;
    }
    out[i] = static_cast<std::uint8_t>(cur[i] - predictor);
  }
}

/// Sum of the filtered bytes read as signed: the usual estimate of compressibility.
long signed_sum(const std::uint8_t* row, std::size_t n) {
  long s = 0;
  for (std::size_t i = 0; i < n; ++i) s += std::abs(static_cast<int>(static_cast<std::int8_t>(row[i])));
  return s;
}

std::vector<std::uint8_t> filtered_scanlines(const viz::Image& image, bool adaptive) {
  const std::size_t n = kBytesPerPixel * static_cast<std::size_t>(image.width());
  std::vector<std::uint8_t> out((n + 1) * static_cast<std::size_t>(image.height()));
  const std::vector<std::uint8_t> zero_row(n, 0);
  std::vector<std::uint8_t> trial(n);
  for (int y = 0; y < image.height(); ++y) {
    const std::uint8_t* cur = image.row(y);
    const std::uint8_t* prev = y > 0 ? image.row(y - 1) : zero_row.data();
    std::uint8_t* dst = out.data() + static_cast<std::size_t>(y) * (n + 1);
    int best_type = 0;
    filter_row(0, cur, prev, n, dst + 1);
    if (adaptive) {
      long best = signed_sum(dst + 1, n);
      for (int type = 1; type <= 4; ++type) {
        filter_row(type, cur, prev, n, trial.data());
        if (const long s = signed_sum(trial.data(), n); s < best) {
          best = s, best_type = type;
          std::copy(trial.begin(), trial.end(), dst + 1);
        }
      }
    }
    dst[0] = static_cast<std::uint8_t>(best_type);
  }
  return out;
}

std::vector<std::uint8_t> deflate_all(const std::vector<std::uint8_t>& data, int level) {
  uLongf size = compressBound(static_cast<uLong>(data.size()));
  std::vector<std::uint8_t> out(size);
  const int rc = compress2(out.data(), &size, data.data(), static_cast<uLong>(data.size()), std::clamp(level, 0, 9));
  if (rc != Z_OK) throw FileError("<png>", 0, "IDAT", std::string("zlib compress2 failed: ") + zError(rc));
  out.resize(size);
  return out;
}

std::vector<std::uint8_t> header(const viz::Image& image) {
  std::vector<std::uint8_t> h;
  put_u32(h, static_cast<std::uint32_t>(image.width()));
  put_u32(h, static_cast<std::uint32_t>(image.height()));
  h.insert(h.end(), {8, 2, 0, 0, 0});  // bit depth 8, colour type 2 (RGB), deflate, adaptive filters, no interlace
  return h;
}

}  // namespace

std::vector<std::uint8_t> encode_png(const viz::Image& image, const PngOptions& options) {
  if (image.empty()) throw FileError("<png>", 0, "IHDR", "cannot encode an empty image");
  std::vector<std::uint8_t> out(kSignature.begin(), kSignature.end());
  append_chunk(out, "IHDR", header(image));
  append_chunk(out, "IDAT", deflate_all(filtered_scanlines(image, options.adaptive_filter), options.compression_level));
  append_chunk(out, "IEND", {});
  return out;
}

void write_png(const std::string& path, const viz::Image& image, const PngOptions& options) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encode_png(image, options);
  } catch (const FileError& e) {
    throw FileError(path, 0, e.field(), e.reason());
  }
  write_file_atomically(path, bytes);
}

}  // namespace umbra::io
