// Honest constraint covariances for the map optimisation of Yang et al. 2011, section 3.4.
#include "mapping/covariance_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/order_statistics.hpp"

namespace umbra::mapping {
namespace {

bool registration(const Link& l) { return l.kind != NetworkEdge::Kind::kOdometry; }

// What a link's claim adds to its covariance (Link::claim_covariance), symmetric.
Eigen::Matrix3d claim_extra(const Link& l) {
  if (l.claim_covariance.isZero(0.0)) return Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d d = l.claim_covariance - l.covariance;
  return 0.5 * (d + d.transpose());
}

}  // namespace

double registration_redundancy(const std::vector<Link>& links, const optimization::OptimizationResult& solved) {
  std::size_t dims = 0;
  for (const auto& l : links) dims += registration(l) ? 3 : 0;
  const std::size_t free_nodes = solved.poses.size() - std::min(solved.poses.size(), solved.fixed_nodes.size());
  if (dims == 0) return 1.0;
  const double share = 1.0 - 3.0 * static_cast<double>(free_nodes) / static_cast<double>(dims);
  return std::clamp(share, 0.1, 1.0);
}

double registration_variance_factor(const std::vector<Link>& links, const std::vector<double>& mahalanobis,
                                    double redundancy) {
  std::vector<double> squared;
  for (std::size_t k = 0; k < links.size() && k < mahalanobis.size(); ++k)
    if (registration(links[k])) squared.push_back(mahalanobis[k] * mahalanobis[k]);
  if (squared.empty()) return 1.0;
  const double f = median(std::move(squared)) / (kMedianChi2Dof3 * redundancy);
  return f > 0.0 && std::isfinite(f) ? f : 1.0;
}

int calibrate_registration(const std::vector<Link>& links, const CovarianceCalibrationConfig& config,
                           double* registration_scale,
                           const std::function<optimization::OptimizationResult()>& solve) {
  if (!config.enabled) return 0;
  for (int round = 0; round < config.rounds; ++round) {
    const optimization::OptimizationResult r = solve();
    if (!r.ok()) return round;
    const double f = registration_variance_factor(links, r.mahalanobis.relative);
    *registration_scale *= f;
    if (std::abs(f - 1.0) < config.tolerance) return round + 1;
  }
  return config.rounds;
}

std::vector<double> shared_error_factors(const std::vector<Link>& links) {
  std::vector<double> factors(links.size(), 1.0);
  int last = 0;
  for (const auto& l : links) last = std::max({last, l.from, l.to});
  std::vector<int> count(static_cast<std::size_t>(last) + 1, 0);
  for (const auto& l : links)
    if (registration(l)) ++count[static_cast<std::size_t>(std::max(l.from, l.to))];
  for (std::size_t i = 0; i < links.size(); ++i)
    if (registration(links[i]))
      factors[i] = static_cast<double>(count[static_cast<std::size_t>(std::max(links[i].from, links[i].to))]);
  return factors;
}

void shared_error_covariances(const optimization::PoseGraph& graph, const std::vector<Link>& links,
                              const optimization::OptimizerConfig& optimizer,
                              const CovarianceCalibrationConfig& config, optimization::OptimizationResult* r) {
  if (!r->ok() || r->covariances.empty() || graph.relative.size() < links.size()) return;
  if (!config.enabled && !config.shared_scan_errors && !config.claim_weak_directions) return;
  const double level =
      config.enabled ? registration_variance_factor(links, r->mahalanobis.relative, registration_redundancy(links, *r))
                     : 1.0;
  const std::vector<double> shared =
      config.shared_scan_errors ? shared_error_factors(links) : std::vector<double>(links.size(), 1.0);
  optimization::PoseGraph honest = graph;
  honest.initial_poses = r->poses;
  // Per relative constraint, what the claim adds to its honest covariance: absolute (the
  // slide a prediction allows), so no variance level; the widened links of one scan may
  // slide together, so each counts their number (covariance intersection, as part 2).
  std::vector<Eigen::Matrix3d> extra(graph.relative.size(), Eigen::Matrix3d::Zero());
  std::vector<Link> widened;
  std::vector<std::size_t> widened_at;
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (!registration(links[i])) continue;
    honest.relative[i].covariance *= level * shared[i];
    if (!config.claim_weak_directions) continue;
    extra[i] = claim_extra(links[i]);
    if (!extra[i].isZero(0.0)) widened.push_back(links[i]), widened_at.push_back(i);
  }
  const std::vector<double> together = shared_error_factors(widened);
  for (std::size_t w = 0; w < widened.size(); ++w) {
    Eigen::Matrix3d& e = extra[widened_at[w]];
    e *= together[w];
    if (!config.claim_sandwich) honest.relative[widened_at[w]].covariance += e;
  }
  const bool any_extra = !widened.empty();
  optimization::OptimizerConfig oc = optimizer;
  oc.max_rounds = 0;  // the marginals at the estimate, no update
  oc.compute_covariances = true;
  optimization::OptimizationResult s = optimization::optimize(honest, oc);
  if (!s.ok() || s.covariances.size() != r->covariances.size()) return;
  if (config.claim_sandwich && any_extra && claim_sandwich_terms(graph, extra, optimizer, *r, &s.covariances) < 0)
    return;
  r->covariances = std::move(s.covariances);
}

}  // namespace umbra::mapping
