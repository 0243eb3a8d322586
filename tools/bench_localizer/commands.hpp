#pragma once
// The bench_localizer commands; each parses its own options (app::Options).
#include <string>

#include "core/pose2.hpp"

namespace umbra::bench_localizer {

int crop_main(int argc, char** argv);      ///< a map with a hole around a point
int start_main(int argc, char** argv);     ///< a start pose off the ground truth
int recovery_main(int argc, char** argv);  ///< how fast and how well a run re-acquired

/// The pose numbered by `index` (the option's text) in ground truth `gt_path`; a
/// ParseError naming the file when it has no such pose.
Pose2 truth_pose(const std::string& gt_path, const std::string& index);

}  // namespace umbra::bench_localizer
