#include "registration/correlative_matcher.hpp"

#include <algorithm>
#include <cmath>

#include "registration/likelihood_grid.hpp"

namespace umbra::registration {
namespace {

struct Candidate {
  int rotation = 0;
  int dx = 0, dy = 0;  ///< translation in cells
  double score = 0.0;  ///< sum of likelihoods (an upper bound above level 0)
};

// Candidates within `rotations` steps and `cells` of a centre are its neighbourhood:
// one place (the runner-up must lie farther). `period`: the rotation steps of a whole
// turn when the window's rotations reach round it (0: they do not), rotations a turn
// apart being the same heading. `size`: the candidate's block at its level (cells - 1),
// all of which must be inside.
struct Neighbourhood {
  int rotations = 0;
  double cells = 0.0;
  double period = 0.0;
  bool contains(const Candidate& centre, const Candidate& c, int size = 0) const {
    double turn = std::abs(c.rotation - centre.rotation);
    if (period > 0.0) turn = std::min(turn, std::abs(turn - period));
    if (turn > rotations) return false;
    const double fx = std::max(std::abs(c.dx - centre.dx), std::abs(c.dx + size - centre.dx));
    const double fy = std::max(std::abs(c.dy - centre.dy), std::abs(c.dy + size - centre.dy));
    return std::hypot(fx, fy) <= cells;
  }
};

class Search {
 public:
  Search(const LikelihoodGrid& grid, const std::vector<std::vector<Eigen::Vector2i>>& cells, int window_cells,
         long max_evaluations)
      : grid_(grid), cells_(cells), window_(window_cells), max_evaluations_(max_evaluations) {}

  bool exhausted() const { return max_evaluations_ > 0 && evaluated >= max_evaluations_; }

  /// Leaves scoring above ratio of the best so far (and above floor) are kept as they
  /// are scored: candidates for the runner-up, found on the best's way at no cost.
  void keep_leaves(double ratio, double floor) { keep_ratio_ = ratio, keep_floor_ = floor; }
  /// The best kept leaf outside `around` of `best` scoring above `bar` (score 0: none).
  Candidate kept_rival(const Candidate& best, const Neighbourhood& around, double bar) const {
    Candidate rival;
    for (const Candidate& c : kept_)
      if (c.score > bar && c.score > rival.score && !around.contains(best, c)) rival = c;
    return rival;
  }

  /// Candidates in `around` of `c` are left out of the search from now on: the
  /// runner-up's search.
  void exclude(const Candidate& c, const Neighbourhood& around) { excluded_ = true, ex_ = c, around_ = around; }

  double score(int level, const Candidate& c) const {
    double s = 0.0;
    for (const auto& cell : cells_[static_cast<std::size_t>(c.rotation)])
      s += static_cast<double>(grid_.at(level, cell.x() + c.dx, cell.y() + c.dy));
    ++evaluated;
    return s;
  }

  // Depth-first branch and bound below a candidate at `level`.
  void branch(int level, const Candidate& c, Candidate* best) {
    if (excluded_ && around_.contains(ex_, c, (1 << level) - 1)) return;
    if (level == 0) {
      if (keep_ratio_ > 0.0) keep(c, *best);
      if (c.score > best->score) *best = c;
      return;
    }
    if (exhausted()) return;
    const int step = 1 << (level - 1);
    std::vector<Candidate> children;
    children.reserve(4);
    for (int ox = 0; ox <= step; ox += step)
      for (int oy = 0; oy <= step; oy += step) {
        Candidate child{c.rotation, c.dx + ox, c.dy + oy, 0.0};
        if (child.dx > window_ || child.dy > window_) continue;
        child.score = score(level - 1, child);
        if (child.score > best->score) children.push_back(child);
      }
    std::sort(children.begin(), children.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    for (const auto& child : children)
      if (child.score > best->score) branch(level - 1, child, best);
  }

  mutable long evaluated = 0;

 private:
  void keep(const Candidate& c, const Candidate& best) {
    const double bar = std::max(keep_floor_, keep_ratio_ * std::max(best.score, c.score));
    if (!(c.score > bar)) return;
    if (kept_.size() >= 2 * pruned_size_ + 64) {  // drop those the rising bar has passed
      kept_.erase(std::remove_if(kept_.begin(), kept_.end(), [bar](const Candidate& k) { return !(k.score > bar); }),
                  kept_.end());
      pruned_size_ = kept_.size();
    }
    kept_.push_back(c);
  }

  const LikelihoodGrid& grid_;
  const std::vector<std::vector<Eigen::Vector2i>>& cells_;
  int window_;
  long max_evaluations_;
  bool excluded_ = false;
  Candidate ex_;
  Neighbourhood around_;
  double keep_ratio_ = 0.0, keep_floor_ = 0.0;
  std::vector<Candidate> kept_;
  std::size_t pruned_size_ = 0;
};

std::vector<Eigen::Vector2d> thinned_source(const ScanPoints& source, const CorrelativeConfig& config) {
  std::vector<Eigen::Vector2d> near;
  for (const auto& p : source.points)
    if (p.norm() <= config.max_source_range_m) near.push_back(p);
  const std::size_t keep = static_cast<std::size_t>(std::max(1, config.max_source_points));
  if (near.size() <= keep) return near;
  std::vector<Eigen::Vector2d> out;
  const double stride = static_cast<double>(near.size()) / static_cast<double>(keep);
  for (std::size_t k = 0; k < keep; ++k) out.push_back(near[static_cast<std::size_t>(k * stride)]);
  return out;
}

// The search of a grid that covers the window (section "branch and bound" above); the
// resolution and levels are the grid's.
CorrelativeResult search_grid(const LikelihoodGrid& grid, const std::vector<Eigen::Vector2d>& src, const Pose2& guess,
                              const SearchWindow& window, const CorrelativeConfig& config) {
  CorrelativeResult result;
  result.pose = guess;
  double max_range = 0.0;
  for (const auto& p : src) max_range = std::max(max_range, p.norm());
  const int levels = grid.levels();
  const double res = grid.resolution();
  // Angular step: the farthest point moves about one cell (Olson's rule).
  const double step = max_range > res
                          ? std::acos(std::clamp(1.0 - 0.5 * (res * res) /
                                                           (max_range * max_range), -1.0, 1.0))
                          : window.rotation_rad;
  const int half_rot = step > 0.0 ? static_cast<int>(std::ceil(window.rotation_rad / step)) : 0;
  std::vector<std::vector<Eigen::Vector2i>> cells;
  std::vector<double> angles;
  for (int r = -half_rot; r <= half_rot; ++r) {
    const double a = guess.heading + r * step;
    const Pose2 rotated(guess.x, guess.y, a);
    std::vector<Eigen::Vector2i> c;
    c.reserve(src.size());
    for (const auto& p : src) c.push_back(grid.cell(rotated.transform(p)));
    cells.push_back(std::move(c));
    angles.push_back(r * step);
  }
  result.rotations = static_cast<int>(cells.size());
  const int window_cells = static_cast<int>(std::ceil(window.translation_m / res));
  Search search(grid, cells, window_cells, config.max_evaluations);
  const double n = static_cast<double>(src.size());
  if (config.distinct_ratio > 0.0) search.keep_leaves(config.distinct_ratio, config.min_score * n);

  // Top-level candidates over the whole window, best first.
  const int top = levels - 1;
  const int top_step = 1 << top;
  std::vector<Candidate> roots;
  for (int r = 0; r < static_cast<int>(cells.size()); ++r)
    for (int dx = -window_cells; dx <= window_cells; dx += top_step)
      for (int dy = -window_cells; dy <= window_cells; dy += top_step) {
        Candidate c{r, dx, dy, 0.0};
        c.score = search.score(top, c);
        roots.push_back(c);
      }
  std::sort(roots.begin(), roots.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  Candidate best{0, 0, 0, config.min_score * n};
  for (const auto& c : roots) {
    if (c.score <= best.score || search.exhausted()) break;
    search.branch(top, c, &best);
  }
  result.complete = !search.exhausted();
  const auto pose_of = [&](const Candidate& c) {
    return Pose2(guess.x + c.dx * res, guess.y + c.dy * res,
                 wrap_angle(guess.heading + angles[static_cast<std::size_t>(c.rotation)]));
  };
  const bool found = best.score > config.min_score * n;
  if (found && config.distinct_ratio > 0.0 && !search.exhausted()) {
    // The runner-up: a distinct candidate above distinct_ratio of the best's score. The
    // leaves scored on the way to the best may hold one already (the best is then
    // ambiguous at no cost; the rival reported is the best of those, not necessarily the
    // best of all); else the roots again, with the best's neighbourhood left out and the
    // bar at that share.
    Neighbourhood around;
    around.rotations = static_cast<int>(std::floor(config.distinct_rad / std::max(step, 1e-12)));
    around.cells = config.distinct_m / res;
    around.period = step > 0.0 && 2.0 * half_rot * step >= 2.0 * kPi - step ? 2.0 * kPi / step : 0.0;
    const double bar = std::max(config.min_score, config.distinct_ratio * best.score / n) * n;
    Candidate second = search.kept_rival(best, around, bar);
    if (!(second.score > bar)) {
      search.keep_leaves(0.0, 0.0);
      search.exclude(best, around);
      second.score = bar;
      for (const auto& c : roots) {
        if (c.score <= second.score || search.exhausted()) break;
        search.branch(top, c, &second);
      }
    }
    if (second.score > bar) {
      result.ambiguous = true;
      result.runner_up_score = second.score / n;
      result.runner_up = pose_of(second);
    }
  }
  result.evaluated = search.evaluated;
  Candidate at_guess{half_rot, 0, 0, 0.0};
  result.guess_score = search.score(0, at_guess) / n;
  if (!found) return result;
  result.found = !result.ambiguous;  // an ambiguous best is reported, but is no match
  result.score = best.score / n;
  result.pose = pose_of(best);
  return result;
}

}  // namespace

CorrelativeResult correlative_match(const ScanPoints& reference, const ScanPoints& source, const Pose2& guess,
                                    const SearchWindow& window, const CorrelativeConfig& config) {
  CorrelativeResult result;
  result.pose = guess;
  const std::vector<Eigen::Vector2d> src = thinned_source(source, config);
  if (reference.empty() || src.empty()) return result;

  // The grid covers the source's footprint at the guess, grown by the window.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  double max_range = 0.0;
  for (const auto& p : src) {
    const Eigen::Vector2d q = guess.transform(p);
    lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    max_range = std::max(max_range, p.norm());
  }
  const double margin = window.translation_m + window.rotation_rad * max_range + 3.0 * config.sigma_m;
  lo -= Eigen::Vector2d::Constant(margin), hi += Eigen::Vector2d::Constant(margin);
  std::vector<Eigen::Vector2d> ref;
  for (const auto& p : reference.points)
    if (p.x() >= lo.x() && p.y() >= lo.y() && p.x() <= hi.x() && p.y() <= hi.y()) ref.push_back(p);
  const int levels = std::max(1, config.levels);
  const LikelihoodGrid grid(ref, lo, hi, config.resolution_m, config.sigma_m, levels);
  return search_grid(grid, src, guess, window, config);
}

CorrelativeResult correlative_match(const LikelihoodGrid& grid, const ScanPoints& source, const Pose2& guess,
                                    const SearchWindow& window, const CorrelativeConfig& config) {
  CorrelativeResult result;
  result.pose = guess;
  const std::vector<Eigen::Vector2d> src = thinned_source(source, config);
  if (src.empty()) return result;
  return search_grid(grid, src, guess, window, config);
}

}  // namespace umbra::registration
