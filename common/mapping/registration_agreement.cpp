#include "mapping/registration_agreement.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <utility>

#include "core/order_statistics.hpp"
#include "optimization/constraints.hpp"

namespace umbra::mapping {

RegistrationAgreement registration_agreement(const std::vector<Link>& links, const std::vector<Pose2>& poses,
                                             double covariance_scale) {
  RegistrationAgreement out;
  std::vector<double> d2;
  d2.reserve(links.size());
  for (const Link& l : links) {
    if (l.kind == NetworkEdge::Kind::kOdometry) continue;
    if (l.from < 0 || l.to < 0 || static_cast<std::size_t>(std::max(l.from, l.to)) >= poses.size()) continue;
    optimization::RelativePoseConstraint c;
    c.from = l.from, c.to = l.to, c.measurement = l.measurement;
    const Eigen::Vector3d r =
        optimization::residual(c, poses[static_cast<std::size_t>(l.from)], poses[static_cast<std::size_t>(l.to)]);
    const Eigen::LLT<Eigen::Matrix3d> llt(covariance_scale * l.covariance);
    if (llt.info() != Eigen::Success) continue;
    d2.push_back(r.dot(llt.solve(r)));
  }
  out.links = d2.size();
  if (d2.empty()) return out;
  const auto beyond = std::count_if(d2.begin(), d2.end(), [](double v) { return v > kAgreementGate; });
  out.share_beyond = static_cast<double>(beyond) / static_cast<double>(d2.size());
  out.median_d2 = median(std::move(d2));
  return out;
}

}  // namespace umbra::mapping
