#pragma once
// The likelihood grid of the map around a place, kept between scans: the searches of a
// start without heading (heading_search.hpp: one part of the heading circle per scan
// about the same position) look at the same stretch of map scan after scan, and
// building its grid (Olson 2009's likelihood field and the branch-and-bound pyramid,
// registration/likelihood_grid.hpp) is most of a search's cost, most of that the first
// touch of fresh memory. The grid is built a margin wider than asked and reused for as
// long as it covers the disk a search needs, always in the same storage (reserved at
// load time); the localizer builds it on one scan and searches on the next ones, so no
// scan pays for both.
#include <Eigen/Core>

#include "localization/map_cloud.hpp"
#include "registration/correlative_matcher.hpp"
#include "registration/likelihood_grid.hpp"

namespace umbra::localization {

class SearchGrid {
 public:
  /// Allocates and touches the storage of a grid of radius_m (load-time work); no grid
  /// is built smaller than that after it.
  void reserve(double radius_m, const registration::CorrelativeConfig& search);
  /// The grid holds every point of the disk (centre, radius_m).
  bool covers(const Eigen::Vector2d& centre, double radius_m) const;
  /// Builds the grid of the cloud's points within radius_m + margin_m of `centre` (the
  /// margin: a search centre that moves, the vehicle driving on, keeps using it), with
  /// the search's resolution, blur and pyramid levels.
  void build(const MapCloud& cloud, const Eigen::Vector2d& centre, double radius_m, double margin_m,
             const registration::CorrelativeConfig& search);
  void clear() { built_ = false, points_ = 0; }
  bool built() const { return built_; }
  /// Map points in the grid.
  std::size_t points() const { return points_; }
  const registration::LikelihoodGrid& grid() const { return grid_; }

 private:
  registration::LikelihoodGrid grid_;
  bool built_ = false;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  double radius_m_ = 0.0;
  double reserved_radius_m_ = 0.0;
  std::size_t points_ = 0;
};

}  // namespace umbra::localization
