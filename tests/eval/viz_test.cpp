#include <gtest/gtest.h>

#include <algorithm>

#include "viz/canvas2d.hpp"
#include "viz/font.hpp"
#include "viz/legend.hpp"
#include "viz/raster.hpp"
#include "viz/ticks.hpp"

namespace umbra::viz {
namespace {

TEST(Ticks, NiceStepsAndLabels) {
  Ticks t = nice_ticks(0.0, 10.0, 5);
  EXPECT_NEAR(t.step, 2.0, 1e-12);
  ASSERT_EQ(t.values.size(), 6U);
  EXPECT_NEAR(t.values[5], 10.0, 1e-12);
  EXPECT_EQ(t.decimals, 0);

  t = nice_ticks(-0.37, 1.21, 6);  // 0.263 per tick rounds up to 0.5
  EXPECT_NEAR(t.step, 0.5, 1e-12);
  ASSERT_EQ(t.values.size(), 3U);
  EXPECT_EQ(format_number(t.values[0], t.decimals), "0.0");
  EXPECT_EQ(format_number(t.values[2], t.decimals), "1.0");

  t = nice_ticks(0.1, 0.7, 6);  // step 0.1: no 0.30000000000000004
  EXPECT_EQ(format_number(t.values[2], t.decimals), "0.3");
  EXPECT_EQ(format_number(-0.0001, 2), "0.00");

  EXPECT_NEAR(nice_length_at_most(23.0), 20.0, 1e-12);
  EXPECT_NEAR(nice_length_at_most(0.7), 0.5, 1e-12);
  EXPECT_NEAR(nice_length_at_most(1.0), 1.0, 1e-12);
  EXPECT_EQ(format_length_m(0.2), "20 cm");
  EXPECT_EQ(format_length_m(1500.0), "1.5 km");
  EXPECT_EQ(format_length_m(5.0), "5 m");
}

TEST(Viewport, EqualAspectFitAndInverse) {
  Bounds b;
  b.extend(Eigen::Vector2d(0, 0));
  b.extend(Eigen::Vector2d(100, 50));
  const Viewport v = Viewport::fit(b, 200, 200);
  EXPECT_NEAR(v.px_per_m, 2.0, 1e-12);
  EXPECT_LT((v.to_pixel({0, 0}) - Eigen::Vector2d(0, 150)).norm(), 1e-9);
  EXPECT_LT((v.to_pixel({100, 50}) - Eigen::Vector2d(200, 50)).norm(), 1e-9);
  EXPECT_LT((v.to_world(v.to_pixel({31, -7})) - Eigen::Vector2d(31, -7)).norm(), 1e-9);
}

TEST(Raster, LineCoversItsWidthOnly) {
  Image img(60, 20);
  draw_line(img, {5.0, 10.5}, {50.0, 10.5}, palette::kBlack, 3.0);
  EXPECT_EQ(img.pixel(20, 10), palette::kBlack);
  EXPECT_EQ(img.pixel(20, 9), palette::kBlack);
  EXPECT_EQ(img.pixel(20, 11), palette::kBlack);
  EXPECT_EQ(img.pixel(20, 13), palette::kWhite);
  EXPECT_EQ(img.pixel(55, 10), palette::kWhite);
}

TEST(Raster, TranslucentPolylineIsEvenAtItsJoints) {
  Image img(80, 80);
  draw_polyline(img, {{10.5, 10.5}, {40.5, 60.5}, {70.5, 10.5}}, palette::kBlue, 6.0, 0.5);
  const Rgb joint = img.pixel(40, 60), middle = img.pixel(25, 35);
  EXPECT_EQ(joint, middle) << int(joint.r) << " vs " << int(middle.r);
  EXPECT_NE(joint, palette::kBlue);  // really half transparent
  EXPECT_NE(joint, palette::kWhite);
}

TEST(Font, WidthAndInk) {
  TextStyle s;
  s.scale = 2;
  EXPECT_EQ(text_width("abc", s), (3 * 6 - 1) * 2);
  EXPECT_EQ(text_width("12\xC2\xB0", s), text_width("123", s));  // the degree sign is one glyph
  Image img(60, 30);
  draw_text(img, 10, 5, "Hg", s, HAlign::kLeft, VAlign::kTop);
  int ink = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (img.pixel(x, y) != palette::kWhite) {
        ++ink;
        EXPECT_GE(x, 10);
        EXPECT_LT(x, 10 + text_width("Hg", s));
        EXPECT_GE(y, 5);
        EXPECT_LT(y, 5 + 9 * 2);
      }
  EXPECT_GT(ink, 40);
}

TEST(Canvas2D, CircleStaysRoundInAWideView) {
  Canvas2DOptions o;
  o.grid = false, o.scale_bar = false, o.legend = LegendPlacement::kNone;
  Canvas2D c(o);
  c.add_circle({0, 0}, 10.0, {palette::kRed, 2.0, 1.0});
  c.add_polyline({{-40, 0}, {-39, 0}}, {palette::kBlue, 1.0, 1.0});  // widens the content
  const Image img = c.render(600, 300);
  int x0 = img.width(), x1 = -1, y0 = img.height(), y1 = -1;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (img.pixel(x, y) == palette::kRed) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  ASSERT_GT(x1, x0);
  EXPECT_NEAR(x1 - x0, y1 - y0, 1.0);
  EXPECT_GT(x1 - x0, 40);
}

TEST(Legend, AutoPlacementAvoidsInk) {
  Image plot(300, 200);
  fill_rect(plot, {150, 0, 150, 100}, palette::kBlack);  // top right is full
  LegendEntry e;
  e.label = "estimate";
  const PixelRect box = draw_legend(plot, {e}, LegendPlacement::kAuto, 1, palette::kWhite);
  EXPECT_FALSE(box.empty());
  EXPECT_LT(box.x, 150);  // moved to the top left
  EXPECT_LT(box.y, 100);
  EXPECT_TRUE(draw_legend(plot, {e}, LegendPlacement::kNone, 1, palette::kWhite).empty());
}

}  // namespace
}  // namespace umbra::viz
