#pragma once
// The bench_localizer commands; each parses its own options (app::Options).
namespace umbra::bench_localizer {

int crop_main(int argc, char** argv);      ///< a map with a hole around a point
int start_main(int argc, char** argv);     ///< a start pose off the ground truth
int recovery_main(int argc, char** argv);  ///< how fast and how well a run re-acquired

}  // namespace umbra::bench_localizer
