#pragma once
// The mapper's end-of-run summary on stderr.
#include <string>

#include "core/self_check.hpp"
#include "mapper/drive_set.hpp"
#include "mapper/frame_collector.hpp"
#include "mapping/map_builder.hpp"
#include "mapping/self_check.hpp"

namespace umbra::mapper {

/// With the map's self-check; a suspect map gets a warning line per reason.
std::string format_summary(const CollectedDrive& drive, const mapping::MappingResult* result, const MapSelfCheck& check,
                           const mapping::SelfCheckConfig& check_config, double total_s);

/// A line per drive (frames, fixes, label) and the links between drives.
std::string format_drives(const DriveSet& drives, const mapping::MappingResult* result);

/// The self-check's lines of the summary.
std::string format_self_check(const MapSelfCheck& check, const mapping::SelfCheckConfig& config);

}  // namespace umbra::mapper
