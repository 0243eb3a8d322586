#pragma once
// PNG encoding of a viz::Image (8-bit RGB, non-interlaced), with zlib: per-row adaptive
// filtering (the usual minimum-sum-of-absolute-differences choice among the five PNG
// filters), one zlib stream in one IDAT chunk, a CRC-32 per chunk.
#include <cstdint>
#include <string>
#include <vector>

#include "viz/image.hpp"

namespace umbra::io {

struct PngOptions {
  int compression_level = 6;  ///< zlib level, 0 (store) .. 9 (smallest)
  bool adaptive_filter = true;  ///< false: filter type 0 (None) on every row
};

/// The complete PNG file in memory. Throws FileError (file "<png>") if zlib fails or
/// the image is empty.
std::vector<std::uint8_t> encode_png(const viz::Image& image, const PngOptions& options = {});

/// Writes the PNG atomically: a temporary file beside `path`, then rename over it, so a
/// reader never sees half a picture. Throws FileError naming the path.
void write_png(const std::string& path, const viz::Image& image, const PngOptions& options = {});

}  // namespace umbra::io
