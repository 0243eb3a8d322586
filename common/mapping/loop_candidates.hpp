#pragma once
// Which earlier map frames a frame should be registered with (Yang et al. 2011,
// section 3.4, Fig. 7: "one map frame can carry out valid pairwise registration with
// several other map frames"): frames whose robot position under the current estimate is
// within a search radius, ranked by the distance between their scan centres (the
// paper's overlap measure, section 4.2), at most one per earlier visit of the place.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/pose2.hpp"

namespace umbra::mapping {

struct CandidateQuery {
  int frame = 0;                 ///< the frame looking back
  int last_candidate = 0;        ///< only frames [0, last_candidate] are considered
  double radius_m = 4.0;         ///< robot positions within this ...
  /// ... or, when set, within radius_of(i) of candidate i (its own uncertainty).
  std::function<double(int)> radius_of;
  double centre_radius_m = 1e9;  ///< and scan centres within this
  int visit_gap = 5;             ///< candidates closer than this in index are one visit
  int max_candidates = 4;
  /// When set, only these frames (ascending) are candidates: the map frames that hold
  /// their place, not the frames of later passes that only revisited it.
  const std::vector<int>* pool = nullptr;
};

/// Candidate frame indices, best (smallest scan-centre distance) first.
std::vector<int> find_candidates(const std::vector<Pose2>& poses, const std::vector<Eigen::Vector2d>& scan_centres,
                                 const CandidateQuery& query);

}  // namespace umbra::mapping
