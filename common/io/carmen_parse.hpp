#pragma once
// Parsers of single CARMEN 0.7 message bodies (the text after the message type).
// Each throws detail::FieldError for a missing, non-numeric or inconsistent field.
// Private to io/ (used by carmen_reader.cpp and its tests through the reader).
#include <cstdint>

#include "core/sensor_data.hpp"
#include "io/carmen_fields.hpp"

namespace umbra::io::detail {

/// Counts the parser reports besides the message itself.
struct ParseCounts {
  std::uint64_t invalid_ranges = 0;
  std::uint64_t invalid_utc = 0;
};

/// FLASER geometry implied by the number of beams (start angle, increment).
struct ImplicitGeometry {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
};
ImplicitGeometry flaser_geometry(std::size_t num_beams);

void parse_odom(Fields& f, OdometryReading* odom);
void parse_robotlaser(Fields& f, double max_range_limit_m, LaserScan* scan, ParseCounts* counts);
void parse_flaser(Fields& f, double max_range_m, LaserScan* scan, ParseCounts* counts);
void parse_gga(Fields& f, GpsFix* fix, ParseCounts* counts);

}  // namespace umbra::io::detail
