#pragma once
// Simulator world files (config/worlds/*.yaml): the world's name and geodetic origin,
// the sensors (laser, mounting, odometry, GPS), the mapping and the localization
// drive (with their GPS faults), the static geometry (polygons, circles, foliage) and
// the movers. A file may build on another (`base: street.yaml`, relative to the file):
// its keys replace the base's, maps merge key by key, lists are replaced whole. Every
// key is checked: unknown keys, malformed and out-of-range values throw ConfigError
// naming the file (the base's or the file's own, wherever the value came from), the
// line and the dotted key ("drives.map.path.corner_radius_m"); an unreadable file
// throws FileError. config/worlds/street.yaml documents every static key,
// config/worlds/street-movers.yaml and street-gps-faults.yaml the movers and faults.
#include <string>

#include "sim/drive.hpp"

namespace umbra::io {

/// Reads and validates a world file.
sim::SimulationSpec read_world_file(const std::string& path);

/// The same from YAML text; `origin` names it in errors and is where a `base:` path
/// is taken relative to.
sim::SimulationSpec parse_world_file(const std::string& yaml_text, const std::string& origin);

}  // namespace umbra::io
