#include "localization/map_wide_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>

#include "core/grid_cell.hpp"

namespace umbra::localization {

std::vector<Eigen::Vector2d> map_wide_centres(const Map& map, double spacing_m) {
  std::vector<Eigen::Vector2d> kept;
  const double s = std::max(1e-3, spacing_m);
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
  for (const MapFrame& f : map.frames) {
    const Eigen::Vector2d p = f.pose.translation();
    if (!p.allFinite()) continue;
    const std::int64_t i = cell_index(p.x(), s), j = cell_index(p.y(), s);
    bool near = false;
    for (std::int64_t di = -1; di <= 1 && !near; ++di)
      for (std::int64_t dj = -1; dj <= 1 && !near; ++dj) {
        const auto it = cells.find(cell_key(i + di, j + dj));
        if (it == cells.end()) continue;
        for (std::size_t c : it->second) near = near || (kept[c] - p).cwiseAbs().maxCoeff() < s;
      }
    if (near) continue;
    cells[cell_key(i, j)].push_back(kept.size());
    kept.push_back(p);
  }
  return kept;
}

CentreLooks centre_looks(const Map& map, const std::vector<Eigen::Vector2d>& centres, double half_width_m,
                         const PlaceDescriptorConfig& config) {
  CentreLooks out;
  out.frames.reserve(map.frames.size());
  for (const MapFrame& f : map.frames) out.frames.push_back(place_descriptor(f.scan, config));
  out.of_centre.resize(centres.size());
  // The frames by cells of half_width_m: those within it of a centre lie in the 3 x 3 cells
  // about the centre's (load time linear in the frames, not frames x centres).
  const double cell = std::max(1e-3, half_width_m);
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  for (std::size_t i = 0; i < map.frames.size(); ++i)
    cells[cell_key(map.frames[i].pose.translation(), cell)].push_back(static_cast<std::uint32_t>(i));
  for (std::size_t c = 0; c < centres.size(); ++c) {
    const std::int64_t ci = cell_index(centres[c].x(), cell), cj = cell_index(centres[c].y(), cell);
    std::vector<std::uint32_t>& in = out.of_centre[c];
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        const auto it = cells.find(cell_key(ci + di, cj + dj));
        if (it == cells.end()) continue;
        for (std::uint32_t i : it->second)
          if ((map.frames[i].pose.translation() - centres[c]).cwiseAbs().maxCoeff() <= half_width_m) in.push_back(i);
      }
    std::sort(in.begin(), in.end());  // frame order
  }
  return out;
}

namespace {

// The heading search of one centre: a window of ±window_m (plus the lever arm of the
// path driven since the centre began, up to twice that), its hits bounded in covariance.
HeadingSearchConfig centre_search(const MapWideConfig& c, const RecoveryConfig& recovery) {
  HeadingSearchConfig h;
  h.part_half_width_rad = c.part_half_width_rad;
  h.position_sigmas = 1.0;
  h.min_translation_m = c.window_m;
  h.max_translation_m = 2.0 * c.window_m;
  h.grid_margin_m = recovery.grid_margin_m;
  h.max_candidates_per_scan = c.max_candidates_per_scan;
  h.best_of_part = true;  // each centre's best heading, not the first that looks alike
  h.bounded_covariance = true;
  return h;
}

// The recovery's tests and grid margin with the map-wide search's correlative matcher.
RecoveryConfig centre_recovery(const MapWideConfig& c, RecoveryConfig recovery) {
  recovery.correlative = c.correlative;
  return recovery;
}

}  // namespace

MapWideSearch::MapWideSearch(const MapWideConfig& config, const RecoveryConfig& recovery,
                             std::vector<Eigen::Vector2d> centres, CentreLooks looks)
    : config_(config),
      search_(centre_search(config, recovery), centre_recovery(config, recovery)),
      centres_(std::move(centres)),
      looks_(std::move(looks)),
      searched_(centres_.size(), 0) {
  by_look_ = config_.place_share > 0.0 && !centres_.empty() && looks_.of_centre.size() == centres_.size();
  for (const auto& frames : looks_.of_centre)
    for (std::uint32_t i : frames) by_look_ = by_look_ && i < looks_.frames.size();
}

void MapWideSearch::reset() {
  queue_.clear();
  at_ = 0;
  in_centre_ = false;
  ring_ = 0;
  std::fill(searched_.begin(), searched_.end(), 0);
  searched_count_ = 0;
  turns_ = 0;
}

void MapWideSearch::mark_searched(std::size_t centre) {
  if (searched_[centre]) return;
  searched_[centre] = 1;
  if (++searched_count_ < centres_.size()) return;
  std::fill(searched_.begin(), searched_.end(), 0);  // every centre searched once: again
  searched_count_ = 0;
}

std::size_t MapWideSearch::best_looking(const ScanPoints& scan) const {
  const PlaceDescriptor look = place_descriptor(scan, config_.place);
  std::size_t best = centres_.size();
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < centres_.size(); ++c) {
    if (searched_[c]) continue;
    for (std::uint32_t i : looks_.of_centre[c]) {
      const double d = place_distance(look, looks_.frames[i]);
      if (d < best_distance) best_distance = d, best = c;
    }
  }
  return best;
}

std::size_t MapWideSearch::next_in_rings(const Eigen::Vector2d& from) {
  // Each pass takes one queue entry; every centre is in some ring and one is not yet searched.
  for (std::size_t guard = 0; guard < 2 * centres_.size() + 2; ++guard) {
    if (at_ >= queue_.size()) begin_ring(from);
    const std::size_t c = queue_[at_];
    centre_ring_ = ring_;
    if (++at_ >= queue_.size()) ring_ = last_ring_ ? 0 : ring_ + 1;  // the ring taken: the next one
    if (!searched_[c] || !by_look_) return c;  // rings only: as they come
  }
  return queue_.empty() ? 0 : queue_.front();
}

std::size_t MapWideSearch::next_centre(const ScanPoints& scan, const Eigen::Vector2d& from) {
  if (share_turn(&turns_, by_look_ ? config_.place_share : 0.0)) {
    const std::size_t c = best_looking(scan);
    if (c < centres_.size()) {
      centre_ring_ = -1;
      return c;
    }
  }
  return next_in_rings(from);
}

bool MapWideSearch::queue_between(const Eigen::Vector2d& from, double inner_m, double outer_m) {
  std::vector<std::pair<double, std::size_t>> in;
  for (std::size_t k = 0; k < centres_.size(); ++k) {
    const double d = (centres_[k] - from).norm();
    if (d > inner_m && d <= outer_m) in.emplace_back(d, k);
  }
  if (in.empty()) return false;
  std::sort(in.begin(), in.end());
  queue_.clear();
  for (const auto& [d, k] : in) queue_.push_back(k);
  at_ = 0;
  return true;
}

void MapWideSearch::begin_ring(const Eigen::Vector2d& from) {
  double farthest = 0.0;
  for (const Eigen::Vector2d& c : centres_) farthest = std::max(farthest, (c - from).norm());
  const double growth = std::max(1.0 + 1e-9, config_.ring_growth);
  for (int guard = 0; guard < 256; ++guard) {
    const double outer = config_.first_ring_m * std::pow(growth, ring_);
    last_ring_ = outer >= farthest;
    if (queue_between(from, ring_ == 0 ? -1.0 : outer / growth, outer)) return;
    ring_ = last_ring_ ? 0 : ring_ + 1;  // an empty ring: the next one
  }
  // Rings too thin to reach the centres in that many steps (a tiny first ring and
  // growth): every centre, nearest first, as one ring.
  queue_between(from, -1.0, std::numeric_limits<double>::infinity());
  ring_ = 0;
  last_ring_ = true;
}

void MapWideSearch::begin_centre(const Pose2& predicted) {
  search_.set_anchor(centres_[centre_], config_.window_m, predicted);
  search_.restart();
  search_.set_heading_guess(0.0);  // the predicted heading's part first
  in_centre_ = true;
}

MapWideStep MapWideSearch::step(const MapMatcher& matcher, const MapCloud& cloud, SearchGrid* grid,
                                const ScanPoints& scan, const Pose2& predicted) {
  MapWideStep out;
  if (centres_.empty() || scan.empty()) return out;
  if (!in_centre_) {
    centre_ = next_centre(scan, predicted.translation());
    begin_centre(predicted);
  }
  out.centre = static_cast<int>(centre_);
  out.ring = centre_ring_;
  out.piece = search_.step(matcher, cloud, grid, scan, predicted);
  if (!search_.swept()) return out;
  in_centre_ = false;
  mark_searched(centre_);
  return out;
}

}  // namespace umbra::localization
