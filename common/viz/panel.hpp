#pragma once
// A rectangular piece of a figure that knows how to draw itself.
#include "viz/image.hpp"
#include "viz/raster.hpp"

namespace umbra::viz {

class Panel {
 public:
  virtual ~Panel() = default;
  /// Draws into `area` of `image` (and nowhere else).
  virtual void render(Image& image, const PixelRect& area) const = 0;
  /// The height this panel would like at `width_px`.
  virtual int preferred_height(int width_px) const = 0;
};

}  // namespace umbra::viz
