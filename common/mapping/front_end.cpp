#include "mapping/front_end.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/order_statistics.hpp"
#include "mapping/motion_prior.hpp"

namespace umbra::mapping {
namespace {

// Medians of |e| / sigma for a model that is right: the Rayleigh distribution for an
// isotropic 2D translation error, the half-normal for the heading.
constexpr double kMedianRayleigh = 1.1774;
constexpr double kMedianHalfNormal = 0.6745;

}  // namespace

filter::MotionNoiseConfig FrontEnd::inflated_noise() const {
  filter::MotionNoiseConfig n = noise_;
  const double f = stats_.odometry_inflation;
  n.translation_sigma_per_m *= f, n.rotation_sigma_per_rad *= f, n.rotation_sigma_per_m *= f;
  n.min_translation_sigma_m *= f, n.min_rotation_sigma_rad *= f;
  return n;
}

registration::ReferenceScan local_map(const std::vector<KeyFrame>& frames, const std::vector<Pose2>& poses,
                                      const std::vector<double>& travel, int last, double path_m, int max_frames) {
  ScanPoints merged;
  const auto at = [](int j) { return static_cast<std::size_t>(j); };
  const Pose2 inv = poses[at(last)].inverse();
  int used = 0;
  for (int j = last; j >= 0 && used < std::max(1, max_frames); --j, ++used) {
    if (j < last && travel[at(last)] - travel[at(j)] > path_m) break;
    if (frames[at(j)].drive != frames[at(last)].drive) break;  // only the same drive
    const Pose2 rel = inv * poses[at(j)];
    const ScanPoints& s = frames[at(j)].scan;
    for (std::size_t p = 0; p < s.size(); ++p) {
      merged.points.push_back(rel.transform(s.points[p]));
      merged.normals.push_back(rel.rotate(s.normals[p]));
    }
  }
  return registration::ReferenceScan(std::move(merged));
}

// The local map behind `last`, placed by the current estimate.
registration::ReferenceScan FrontEnd::local_map(const Network& network, int last) const {
  return mapping::local_map(network.frames(), network.poses(), network.travels(), last, config_.local_map_path_m,
                            config_.local_map_max_frames);
}

bool FrontEnd::fallback(const registration::ReferenceScan& reference, int j, int k,
                        const registration::IcpPrior& prior, Network* network) {
  ++stats_.fallback_searches;
  registration::SearchWindow window;
  window.translation_m = std::max(config_.fallback_min_window_m, 3.0 * prior.sigma_translation_m);
  window.rotation_rad = std::max(deg_to_rad(config_.fallback_min_window_deg), 3.0 * prior.sigma_rotation_rad);
  const registration::CorrelativeResult c =
      registration::correlative_match(reference.scan(), network->frame(k).scan, prior.guess, window, correlative_);
  if (!c.found) return false;
  registration::IcpPrior refined = prior;
  refined.guess = c.pose;
  refined.sigma_translation_m = config_.fallback_refine_sigma_translation_m;
  refined.sigma_rotation_rad = deg_to_rad(config_.fallback_refine_sigma_rotation_deg);
  if (!network->try_link(reference, j, k, refined, NetworkEdge::Kind::kSequential, config_.min_inlier_ratio, icp_,
                         covariance_scale_))
    return false;
  ++stats_.fallback_found;
  return true;
}

// The local map makes the match robust, but the information it claims comes mostly
// from older frames whose own links already carry it: the link keeps the local map's
// pose and takes the covariance that frame j's scan alone gives at that pose, so the
// network does not count the same scans several times.
// The claim keeps the bound of the prediction the local-map match was made from
// (`made_with`), not that of this re-registration's narrow one.
void FrontEnd::pairwise_covariance(int j, int k, const registration::IcpPrior& made_with, Network* network) const {
  Link& link = network->links().back();
  registration::IcpPrior at;
  at.guess = link.measurement;
  at.sigma_translation_m = config_.fallback_refine_sigma_translation_m;
  at.sigma_rotation_rad = deg_to_rad(config_.fallback_refine_sigma_rotation_deg);
  registration::IcpResult r = registration::align(network->reference(j), network->frame(k).scan, at, icp_);
  if (!r.trusted) return;
  link.covariance = covariance_scale_ * r.covariance;
  r.claim_covariance = registration::bounded_claim(r, made_with, icp_);
  link.claim_covariance = claim(r, covariance_scale_);
}

void FrontEnd::observe_spread(const Pose2& odometry, const Pose2& registered, const filter::IncrementSigma& sigma) {
  if (!config_.adapt_odometry_spread) return;
  const double dt = translation_distance(odometry, registered) / std::max(sigma.translation_m, 1e-9);
  const double dh = std::abs(angle_diff(odometry.heading, registered.heading)) / std::max(sigma.rotation_rad, 1e-12);
  spread_t_.push_back(dt), spread_h_.push_back(dh);
  if (static_cast<int>(spread_t_.size()) > config_.spread_window)
    spread_t_.erase(spread_t_.begin()), spread_h_.erase(spread_h_.begin());
  const double f = std::max(median(spread_t_) / kMedianRayleigh, median(spread_h_) / kMedianHalfNormal);
  stats_.odometry_inflation = std::clamp(f, 1.0, config_.max_odometry_inflation);
}

// The first frame of a drive: no link to the previous drive's last frame (another
// odometry frame, another time); its pose is the drive's own initial alignment.
void FrontEnd::start_drive(int k, Network* network) {
  network->set_travel(k, network->travel(k - 1));
  spread_t_.clear(), spread_h_.clear();
  stats_.odometry_inflation = 1.0;
}

double FrontEnd::add_frame(int k, bool add_odometry, Network* network, bool revisiting) {
  const KeyFrame& fk = network->frame(k);
  if (fk.drive != network->frame(k - 1).drive) {
    start_drive(k, network);
    return 0.0;
  }
  const filter::MotionNoiseConfig noise = inflated_noise();
  bool have_previous = false;
  Pose2 previous_step;
  revisiting = revisiting && config_.light_revisits;
  const int neighbours = revisiting ? 1 : config_.neighbours;
  for (int j = k - 1; j >= std::max(0, k - neighbours); --j) {
    const KeyFrame& fj = network->frame(j);
    if (fj.drive != fk.drive) break;
    const registration::IcpPrior prior = odometry_prior(fj.odometry, fk.odometry, noise);
    ++stats_.sequential.tried;
    const bool local = j == k - 1 && config_.local_map_path_m > 0.0;
    const registration::ReferenceScan submap = local ? local_map(*network, j) : registration::ReferenceScan();
    const registration::ReferenceScan& reference = local ? submap : network->reference(j);
    // A local-map link takes its covariance and its claim from frame j's scan alone
    // (pairwise_covariance): no claim probe on the local map.
    registration::IcpConfig icp = icp_;
    if (local) icp.claim_probe_step_m = 0.0;
    bool linked = network->try_link(reference, j, k, prior, NetworkEdge::Kind::kSequential, config_.min_inlier_ratio,
                                    icp, covariance_scale_);
    registration::IcpPrior made_with = prior;
    if (!linked && j == k - 1 && config_.correlative_fallback) {
      linked = fallback(reference, j, k, prior, network);
      made_with.sigma_translation_m = config_.fallback_refine_sigma_translation_m;  // ICP's prediction after the search
      made_with.sigma_rotation_rad = deg_to_rad(config_.fallback_refine_sigma_rotation_deg);
    }
    if (!linked) continue;
    if (local) pairwise_covariance(j, k, made_with, network);
    ++stats_.sequential.kept;
    if (j == k - 1) {
      have_previous = true, previous_step = network->links().back().measurement;
      const filter::OdometryIncrement u = filter::increment_between(fj.odometry, fk.odometry);
      observe_spread(prior.guess, previous_step, filter::increment_sigma(u, noise_));
    }
  }
  const KeyFrame& prev = network->frame(k - 1);
  const OdometryConstraint odo = odometry_constraint(prev.odometry, fk.odometry, inflated_noise());
  if (add_odometry) network->add({k - 1, k, odo.measurement, odo.covariance, NetworkEdge::Kind::kOdometry});
  // Dead-reckon the new frame from the best relative motion we have.
  const Pose2 step = have_previous ? previous_step : odo.measurement;
  network->pose(k) = network->pose(k - 1) * step;
  const double length = std::hypot(step.x, step.y);
  network->set_travel(k, network->travel(k - 1) + length);
  if (!revisiting) add_long_links(k, network);
  return length;
}

void FrontEnd::add_long_links(int k, Network* network) {
  for (int gap : config_.long_gaps) {
    const int j = k - gap;
    if (gap <= config_.neighbours || j < 0) continue;
    if (network->frame(j).drive != network->frame(k).drive) break;
    const double path = network->travel(k) - network->travel(j);
    if (path > config_.max_long_link_m) break;
    registration::IcpPrior prior;
    prior.guess = network->pose(j).between(network->pose(k));
    prior.sigma_translation_m = config_.long_sigma_translation_m + config_.long_sigma_translation_per_m * path;
    prior.sigma_rotation_rad =
        deg_to_rad(config_.long_sigma_rotation_deg + config_.long_sigma_rotation_deg_per_m * path);
    ++stats_.sequential.tried;
    if (network->try_link(network->reference(j), j, k, prior, NetworkEdge::Kind::kSequential,
                          config_.min_inlier_ratio, icp_, covariance_scale_))
      ++stats_.sequential.kept;
  }
}

}  // namespace umbra::mapping
