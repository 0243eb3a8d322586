// bench_localizer: helpers of tools/scripts/bench_localizer.sh. See --help.
#include <vector>

#include "app/run_main.hpp"
#include "app/subcommands.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace umbra::bench_localizer;
  const std::vector<umbra::app::Subcommand> commands = {
      {"crop", crop_main, "write a map without the points (and frames) near a point: an unmapped stretch"},
      {"start", start_main, "print LAT,LON,HEADING_DEG of a ground-truth pose moved by an offset (kidnapped starts)"},
      {"recovery", recovery_main, "when a localizer run first said matched, and how wrong it was before and after"},
  };
  const umbra::app::SubcommandHelp help = {
      "bench_localizer COMMAND [options]", "Helpers of tools/scripts/bench_localizer.sh.",
      "'bench_localizer COMMAND --help' describes each command. Exit 0 ok, 2 bad usage or input.\n"};
  return umbra::app::run_main("bench_localizer",
                              [&] { return umbra::app::run_subcommand(argc, argv, commands, help); });
}
