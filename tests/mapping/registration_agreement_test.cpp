// registration_agreement(): each registration link's Mahalanobis square against given
// poses, with exact answers on four poses.
#include <gtest/gtest.h>

#include "mapping/registration_agreement.hpp"

namespace umbra::mapping {
namespace {

Link link(int from, int to, const Pose2& measurement, double variance, NetworkEdge::Kind kind) {
  Link l;
  l.from = from, l.to = to, l.measurement = measurement, l.kind = kind;
  l.covariance = Eigen::Matrix3d::Identity() * variance;
  return l;
}

const std::vector<Pose2> kPoses = {Pose2(0, 0, 0), Pose2(1, 0, 0), Pose2(2, 0, kPi / 2), Pose2(2, 1, kPi / 2)};

TEST(RegistrationAgreement, EachLinksMahalanobisSquareInTheScaledCovariance) {
  using K = NetworkEdge::Kind;
  const std::vector<Link> links = {
      link(0, 1, Pose2(1.0, 0.0, 0.0), 0.01, K::kSequential),         // exact: 0
      link(0, 2, Pose2(2.3, 0.0, kPi / 2), 0.01, K::kLoop),           // 0.3 m off: 9
      link(1, 2, Pose2(1.0, 0.0, kPi / 2 + 0.04), 1e-4, K::kDense),   // 0.04 rad off: 16
      link(2, 3, Pose2(1.0, 0.5, 0.0), 0.01, K::kSequential),         // 0.5 m off in y: 25
      link(1, 3, Pose2(1.0, 1.0, kPi / 2 - 0.1), 1e-4, K::kLoop),     // 0.1 rad off: 100
      link(0, 3, Pose2(50.0, 0.0, 0.0), 0.01, K::kOdometry),          // odometry: not scored
      link(0, 7, Pose2(1.0, 0.0, 0.0), 0.01, K::kSequential),         // no such pose: not scored
  };
  const RegistrationAgreement a = registration_agreement(links, kPoses, 1.0);
  EXPECT_EQ(a.links, 5u);
  EXPECT_NEAR(a.median_d2, 16.0, 1e-9);      // of 0, 9, 16, 25, 100
  EXPECT_NEAR(a.share_beyond, 2.0 / 5.0, 1e-12);  // 25 and 100 beyond 16.27
  // Covariances four times larger: every d2 a quarter.
  const RegistrationAgreement b = registration_agreement(links, kPoses, 4.0);
  EXPECT_NEAR(b.median_d2, 4.0, 1e-9);
  EXPECT_NEAR(b.share_beyond, 1.0 / 5.0, 1e-12);  // only 100 / 4
}

TEST(RegistrationAgreement, AHeadingOffByAFullTurnIsNoError) {
  const std::vector<Link> links = {link(0, 2, Pose2(2.0, 0.0, kPi / 2 - 2 * kPi), 1e-4, NetworkEdge::Kind::kLoop)};
  EXPECT_NEAR(registration_agreement(links, kPoses, 1.0).median_d2, 0.0, 1e-9);
}

TEST(RegistrationAgreement, ACovarianceThatIsNoCovarianceIsLeftOutAndNoLinksGiveZero) {
  Link bad = link(0, 1, Pose2(1.3, 0.0, 0.0), 0.01, NetworkEdge::Kind::kSequential);
  bad.covariance(2, 2) = -1.0;
  const RegistrationAgreement a = registration_agreement({bad}, kPoses, 1.0);
  EXPECT_EQ(a.links, 0u);
  EXPECT_EQ(a.median_d2, 0.0);
  EXPECT_EQ(a.share_beyond, 0.0);
}

}  // namespace
}  // namespace umbra::mapping
