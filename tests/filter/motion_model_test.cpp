// eq. (5) of Yang et al. 2011 against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "filter/motion_model.hpp"

namespace umbra::filter {
namespace {

TEST(MotionModel, PredictMatchesHandComputedArc) {
  // x' = 1 + 2 cos(0.5 + 0.2), y' = 2 + 2 sin(0.7), r' = 0.9.
  const Pose2 p = predict(Pose2(1.0, 2.0, 0.5), {2.0, 0.4});
  EXPECT_NEAR(p.x, 1.0 + 2.0 * 0.7648421872844885, 1e-12);
  EXPECT_NEAR(p.y, 2.0 + 2.0 * 0.6442176872376910, 1e-12);
  EXPECT_NEAR(angle_diff(p.heading, 0.9), 0.0, 1e-12);
}

TEST(MotionModel, PredictWrapsTheHeading) {
  const Pose2 p = predict(Pose2(0.0, 0.0, 3.0), {1.0, 0.5});
  EXPECT_NEAR(p.heading, 3.5 - 2.0 * kPi, 1e-12);
  EXPECT_NEAR(p.x, std::cos(3.25), 1e-12);
  EXPECT_NEAR(p.y, std::sin(3.25), 1e-12);
}

TEST(MotionModel, IncrementBetweenInvertsPredict) {
  const Pose2 a(3.0, -1.0, 2.9);
  for (const OdometryIncrement u : {OdometryIncrement{0.8, 0.3}, OdometryIncrement{-0.5, -0.2},
                                    OdometryIncrement{0.0, 0.7}}) {
    const OdometryIncrement back = increment_between(a, predict(a, u));
    EXPECT_NEAR(back.ds_m, u.ds_m, 1e-12);
    EXPECT_NEAR(back.dr_rad, u.dr_rad, 1e-12);
  }
}

}  // namespace
}  // namespace umbra::filter
