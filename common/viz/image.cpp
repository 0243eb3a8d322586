#include "viz/image.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace umbra::viz {

Image::Image(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width < 0 || height < 0)
    throw std::invalid_argument("viz::Image: negative size " + std::to_string(width) + "x" + std::to_string(height));
  data_.resize(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  fill(background);
}

Rgb Image::pixel(int x, int y) const {
  const std::size_t o = offset(x, y);
  return {data_[o], data_[o + 1], data_[o + 2]};
}

void Image::set_pixel(int x, int y, Rgb c) {
  if (!contains(x, y)) return;
  const std::size_t o = offset(x, y);
  data_[o] = c.r, data_[o + 1] = c.g, data_[o + 2] = c.b;
}

void Image::blend_pixel(int x, int y, Rgb c, double alpha) {
  if (!contains(x, y) || !(alpha > 0.0)) return;
  const double a = std::min(alpha, 1.0);
  const std::size_t o = offset(x, y);
  const auto mix = [a](std::uint8_t under, std::uint8_t over) {
    return static_cast<std::uint8_t>(std::lround(under + a * (static_cast<double>(over) - under)));
  };
  data_[o] = mix(data_[o], c.r);
  data_[o + 1] = mix(data_[o + 1], c.g);
  data_[o + 2] = mix(data_[o + 2], c.b);
}

void Image::fill(Rgb c) {
  for (std::size_t o = 0; o + 2 < data_.size(); o += 3) data_[o] = c.r, data_[o + 1] = c.g, data_[o + 2] = c.b;
}

}  // namespace umbra::viz
