#include "mapping/loop_closer.hpp"

#include <algorithm>
#include <set>

#include "core/angles.hpp"
#include "mapping/loop_candidates.hpp"

namespace umbra::mapping {

LoopCloser::Correction LoopCloser::close_loops(int k, const std::vector<int>& pool, Network* network) {
  const auto& lc = loops_;
  CandidateQuery q;
  q.frame = k;
  q.last_candidate = k - lc.min_index_gap;
  if (q.last_candidate < 0) return Correction::kNone;
  // The drift between frames i and k grows with the path between them, but no more
  // than the travel since the last loop closure pulled the estimate together.
  auto drift_m = [&](int i) { return std::min(travel_since_closure_m_, network->travel(k) - network->travel(i)); };
  q.radius_of = [&](int i) { return std::min(lc.max_radius_m, lc.base_radius_m + lc.radius_per_m * drift_m(i)); };
  q.centre_radius_m = lc.max_centre_distance_m + lc.radius_per_m * travel_since_closure_m_;
  q.visit_gap = lc.visit_gap;
  q.max_candidates = lc.max_candidates;
  q.pool = &pool;
  const std::vector<int> candidates = find_candidates(network->poses(), network->scan_centres(), q);
  Correction moved = Correction::kNone;
  for (int i : candidates) {
    const double drift = drift_m(i);
    registration::IcpPrior prior;
    prior.guess = network->pose(i).between(network->pose(k));
    prior.sigma_translation_m =
        std::min(lc.max_sigma_translation_m, lc.base_sigma_translation_m + lc.sigma_translation_per_m * drift);
    prior.sigma_rotation_rad = deg_to_rad(
        std::min(lc.max_sigma_rotation_deg, lc.base_sigma_rotation_deg + lc.sigma_rotation_deg_per_m * drift));
    ++stats_.loops.tried;
    if (prior.sigma_translation_m > lc.correlative_above_sigma_m) {
      registration::SearchWindow window;
      window.translation_m = 3.0 * prior.sigma_translation_m;
      window.rotation_rad = 3.0 * prior.sigma_rotation_rad;
      ++stats_.correlative_searches;
      const registration::CorrelativeResult c = registration::correlative_match(
          network->frame(i).scan, network->frame(k).scan, prior.guess, window, lc.correlative);
      if (!c.found) continue;
      ++stats_.correlative_found;
      prior.guess = c.pose;
      prior.sigma_translation_m = lc.refine_sigma_translation_m;
      prior.sigma_rotation_rad = deg_to_rad(lc.refine_sigma_rotation_deg);
    }
    if (!network->try_link(network->reference(i), i, k, prior, NetworkEdge::Kind::kLoop, lc.min_inlier_ratio, icp_,
                           covariance_scale_))
      continue;
    const Link link = network->links().back();
    const Pose2 implied = network->pose(i) * link.measurement;
    const Pose2 correction = implied * network->pose(k).inverse();
    const double shift = translation_distance(implied, network->pose(k));
    if (shift <= lc.group_above_correction_m) {
      ++stats_.loops.kept;
      if (shift > lc.reoptimise_correction_m) moved = Correction::kSmall;
      continue;
    }
    network->remove_last();  // large: wait for confirmation
    pending_.push_back({link, correction});
  }
  if (confirm_pending(k, network)) moved = Correction::kLarge;
  return moved;
}

// Accepts every pending closure that belongs to a group of at least group_size closures
// (from distinct frames) whose corrections agree; drops pending closures that are too old.
bool LoopCloser::confirm_pending(int k, Network* network) {
  const auto& lc = loops_;
  const double tol_rad = deg_to_rad(lc.group_tolerance_deg);
  auto agree = [&](const PendingClosure& a, const PendingClosure& b) {
    const Pose2& at = network->pose(a.link.to);
    const Pose2 pa = a.correction * at, pb = b.correction * at;
    return translation_distance(pa, pb) <= lc.group_tolerance_m && heading_distance(pa, pb) <= tol_rad;
  };
  std::vector<bool> accept(pending_.size(), false);
  for (std::size_t a = 0; a < pending_.size(); ++a) {
    std::set<int> frames{pending_[a].link.to};
    for (std::size_t b = 0; b < pending_.size(); ++b)
      if (b != a && agree(pending_[a], pending_[b])) frames.insert(pending_[b].link.to);
    if (static_cast<int>(frames.size()) >= lc.group_size) accept[a] = true;
  }
  bool any = false;
  std::vector<PendingClosure> still;
  for (std::size_t a = 0; a < pending_.size(); ++a) {
    if (accept[a]) {
      network->add(pending_[a].link);
      ++stats_.loops.kept;
      any = true;
    } else if (k - pending_[a].link.to < lc.group_window_frames) {
      still.push_back(pending_[a]);
    } else {
      ++stats_.loops_unconfirmed;
    }
  }
  pending_.swap(still);
  return any;
}

void LoopCloser::dense_pass(const std::vector<int>& pool, Network* network,
                            const std::function<void(std::size_t, std::size_t)>& progress, int first_new) {
  const std::size_t n = pool.size();
  for (std::size_t slot = 0; slot < n; ++slot) {
    const int k = pool[slot];
    if (progress) progress(slot, n);
    if (k < first_new) continue;  // the candidates are earlier still: stored pairs
    CandidateQuery q;
    q.frame = k;
    q.last_candidate = k - loops_.min_index_gap;
    if (q.last_candidate < 0) continue;
    q.radius_m = dense_.radius_m;
    q.centre_radius_m = dense_.max_centre_distance_m;
    q.visit_gap = loops_.visit_gap;
    q.max_candidates = dense_.max_per_frame;
    q.pool = &pool;
    for (int i : find_candidates(network->poses(), network->scan_centres(), q)) {
      if (network->linked(i, k)) continue;
      registration::IcpPrior prior;
      prior.guess = network->pose(i).between(network->pose(k));
      prior.sigma_translation_m = dense_.sigma_translation_m;
      prior.sigma_rotation_rad = deg_to_rad(dense_.sigma_rotation_deg);
      ++stats_.dense.tried;
      if (network->try_link(network->reference(i), i, k, prior, NetworkEdge::Kind::kDense, loops_.min_inlier_ratio,
                            icp_, covariance_scale_))
        ++stats_.dense.kept;
    }
  }
  if (progress) progress(n, n);
}

}  // namespace umbra::mapping
