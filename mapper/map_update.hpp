#pragma once
// mapper --update OLD --log NEW (issue 11): a new drive added to an existing map without
// the old drive's log. The old map's frames (points, poses and covariances are in the map
// file) enter the network as frames of their own drives with a pose prior of their
// stored covariance, so they may move within their uncertainty; the new drives are
// registered against them (mapping::build_map with priors).
#include <string>

#include "core/map.hpp"
#include "mapper/drive_set.hpp"
#include "mapper/update_config.hpp"

namespace umbra::mapper {


/// The frames of `old` become drives 0 .. D-1 of `set` (which must be empty), with their
/// stored poses as odometry (identity alignment: they are already in the map frame) and
/// as pose priors, and the fixes it kept (Map::fixes) as their drives' GPS. `path` labels
/// drives without a label of their own. With the map's stored network (Map::links,
/// Map::visitors) its frames and visitors are held by their stored links instead of
/// priors and are not registered with each other again (true), so that the update solves
/// the old drives' links with the new one as one run over all the logs would.
bool add_old_map(DriveSet* set, const Map& old, const std::string& path, const UpdateConfig& config);

}  // namespace umbra::mapper
