#include "mapping/loop_candidates.hpp"

#include <algorithm>
#include <cstdlib>

namespace umbra::mapping {

std::vector<int> find_candidates(const std::vector<Pose2>& poses, const std::vector<Eigen::Vector2d>& scan_centres,
                                 const CandidateQuery& q) {
  const Pose2& me = poses[static_cast<std::size_t>(q.frame)];
  const Eigen::Vector2d my_centre = me.transform(scan_centres[static_cast<std::size_t>(q.frame)]);
  struct Scored {
    int index;
    double centre_distance;
  };
  std::vector<Scored> near;
  const int n = q.pool ? static_cast<int>(q.pool->size()) : static_cast<int>(poses.size());
  for (int slot = 0; slot < n; ++slot) {
    const int i = q.pool ? (*q.pool)[static_cast<std::size_t>(slot)] : slot;
    if (i > q.last_candidate || i >= static_cast<int>(poses.size())) break;
    const Pose2& p = poses[static_cast<std::size_t>(i)];
    const double r = q.radius_of ? q.radius_of(i) : q.radius_m;
    if ((p.translation() - me.translation()).squaredNorm() > r * r) continue;
    const double dc = (p.transform(scan_centres[static_cast<std::size_t>(i)]) - my_centre).norm();
    if (dc > q.centre_radius_m) continue;
    near.push_back({i, dc});
  }
  std::sort(near.begin(), near.end(), [](const Scored& a, const Scored& b) { return a.centre_distance < b.centre_distance; });
  std::vector<int> out;
  for (const auto& s : near) {
    if (static_cast<int>(out.size()) >= q.max_candidates) break;
    const bool same_visit =
        std::any_of(out.begin(), out.end(), [&](int c) { return std::abs(c - s.index) < q.visit_gap; });
    if (!same_visit) out.push_back(s.index);
  }
  return out;
}

}  // namespace umbra::mapping
