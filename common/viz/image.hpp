#pragma once
// An 8-bit RGB raster held in memory, row-major, top row first (y down). Drawing
// lives in raster.hpp and the panels; encoding to PNG lives in io/png.hpp.
#include <cstdint>
#include <vector>

namespace umbra::viz {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

inline constexpr bool operator==(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
inline constexpr bool operator!=(const Rgb& a, const Rgb& b) { return !(a == b); }

class Image {
 public:
  Image() = default;
  /// Throws std::invalid_argument for a negative size.
  Image(int width, int height, Rgb background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  /// Precondition: contains(x, y).
  Rgb pixel(int x, int y) const;
  /// Writes one pixel; outside the image does nothing.
  void set_pixel(int x, int y, Rgb c);
  /// Mixes c over the pixel with opacity alpha (clamped to [0, 1]); outside does nothing.
  void blend_pixel(int x, int y, Rgb c, double alpha);
  void fill(Rgb c);

  /// 3 * width() bytes of row y (R, G, B per pixel). Precondition: 0 <= y < height().
  const std::uint8_t* row(int y) const { return data_.data() + 3 * static_cast<std::size_t>(y) * width_; }
  const std::vector<std::uint8_t>& bytes() const { return data_; }

 private:
  std::size_t offset(int x, int y) const { return 3 * (static_cast<std::size_t>(y) * width_ + x); }
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> data_;
};

}  // namespace umbra::viz
