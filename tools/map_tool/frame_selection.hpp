#pragma once
// The frames a command works on: all of them, or those of --frames A:B.
#include <string>
#include <vector>

#include "core/map.hpp"
#include "map_summary.hpp"

namespace umbra::map_tool {

inline std::vector<const MapFrame*> frames_of(const Map& map, const std::string& frames_option,
                                              const std::string& map_path) {
  if (!frames_option.empty()) return select_frames(map, parse_frame_range(frames_option), map_path);
  std::vector<const MapFrame*> all;
  for (const MapFrame& f : map.frames) all.push_back(&f);
  return all;
}

inline const char* kFramesHelp = "only the frames with ids from A to B inclusive (\"A:\", \":B\" and \"A\" work too)";

}  // namespace umbra::map_tool
