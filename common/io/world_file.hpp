#pragma once
// Simulator world files (config/worlds/*.yaml): the world's name and geodetic origin,
// the sensors (laser, mounting, odometry, GPS), the mapping and the localization
// drive, and the geometry (polygons, circles, foliage). Every key is checked: unknown
// keys, malformed and out-of-range values throw ConfigError naming the file, the line
// and the dotted key ("drives.map.path.corner_radius_m"); an unreadable file throws
// FileError. config/worlds/street.yaml documents every key.
#include <string>

#include "sim/drive.hpp"

namespace umbra::io {

/// Reads and validates a world file.
sim::SimulationSpec read_world_file(const std::string& path);

/// The same from YAML text; `origin` names it in errors.
sim::SimulationSpec parse_world_file(const std::string& yaml_text, const std::string& origin);

}  // namespace umbra::io
