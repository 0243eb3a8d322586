#include "localization/tracking_search.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace umbra::localization {

registration::SearchWindow tracking_window(const Eigen::Matrix3d& predicted, const TrackingSearchConfig& c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(predicted.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
  const double largest = eig.info() == Eigen::Success ? eig.eigenvalues()(1) : predicted.topLeftCorner<2, 2>().trace();
  // A NaN variance stays NaN (and takes the cap below); a negative rounding error is 0.
  const auto sigma = [](double variance) { return std::isnan(variance) ? variance : std::sqrt(std::max(0.0, variance)); };
  const double st = c.window_sigmas * sigma(largest);
  const double sr = c.window_sigmas * sigma(predicted(2, 2));
  registration::SearchWindow w;
  // NaN-safe: a non-finite sigma takes the cap.
  // min before max: bounds given the wrong way round give the max (no std::clamp precondition).
  w.translation_m = std::isfinite(st) ? std::min(c.max_translation_m, std::max(c.min_translation_m, st)) : c.max_translation_m;
  w.rotation_rad = std::isfinite(sr) ? std::min(c.max_rotation_rad, std::max(c.min_rotation_rad, sr)) : c.max_rotation_rad;
  return w;
}

TrackingSearchResult tracking_search(const MapMatcher& matcher, const ScanPoints& scan,
                                     const std::vector<FrameCandidate>& candidates, const Pose2& predicted,
                                     const Eigen::Matrix3d& predicted_covariance, const TrackingSearchConfig& c) {
  TrackingSearchResult out;
  if (candidates.empty() || scan.empty()) return out;
  const int frame = candidates.front().index;
  const Pose2& ref = matcher.frame_pose(frame);
  // In the frame's own coordinates (its points as stored), the guess the prediction.
  out.searched = true;
  out.search = registration::correlative_match(matcher.reference(frame).scan(), scan, ref.between(predicted),
                                               tracking_window(predicted_covariance, c), c.correlative);
  out.search.pose = ref.compose(out.search.pose);
  out.found = out.search.found;
  if (!out.found) return out;
  registration::IcpPrior prior;
  prior.guess = out.search.pose;
  prior.sigma_translation_m = c.refine_sigma_translation_m;
  prior.sigma_rotation_rad = c.refine_sigma_rotation_rad;
  out.match = matcher.match(scan, candidates, prior);
  out.match.correction = predicted.between(out.match.pose);
  out.accepted = out.match.verified && !out.match.icp.degenerate;
  return out;
}

}  // namespace umbra::localization
