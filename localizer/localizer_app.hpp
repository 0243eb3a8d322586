#pragma once
// The localizer program: options -> load the map -> replay the log scan by scan
// (no look-ahead) -> pose, TUM, NMEA and comparison outputs as each scan is done ->
// summary on stderr.
namespace umbra::localizer {

int run(int argc, char** argv);

}  // namespace umbra::localizer
