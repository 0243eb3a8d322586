#pragma once
// The mapper's end-of-run summary on stderr.
#include <string>

#include "mapper/frame_collector.hpp"
#include "mapping/map_builder.hpp"

namespace umbra::mapper {

std::string format_summary(const CollectedDrive& drive, const mapping::MappingResult* result, double total_s);

}  // namespace umbra::mapper
