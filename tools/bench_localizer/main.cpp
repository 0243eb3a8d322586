// bench_localizer: helpers of tools/scripts/bench_localizer.sh. See --help.
#include <iostream>
#include <string>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "commands.hpp"

namespace umbra::bench_localizer {
namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

constexpr Command kCommands[] = {
    {"crop", crop_main, "write a map without the points (and frames) near a point: an unmapped stretch"},
    {"start", start_main, "print LAT,LON,HEADING_DEG of a ground-truth pose moved by an offset (kidnapped starts)"},
    {"recovery", recovery_main, "when a localizer run first said matched, and how wrong it was before and after"},
};

int dispatch(int argc, char** argv) {
  if (argc < 2) throw app::UsageError("missing COMMAND (see --help)");
  const std::string name = argv[1];
  if (name == "--help" || name == "-h") {
    std::cout << "Usage: bench_localizer COMMAND [options]\n\nHelpers of tools/scripts/bench_localizer.sh.\n\n"
                 "Commands:\n";
    for (const Command& c : kCommands) std::cout << "  " << c.name << "\n      " << c.summary << "\n";
    std::cout << "\n'bench_localizer COMMAND --help' describes each command. Exit 0 ok, 2 bad usage or input.\n";
    return 0;
  }
  for (const Command& c : kCommands)
    if (name == c.name) return c.run(argc - 1, argv + 1);
  throw app::UsageError("unknown command '" + name + "' (see --help)");
}

}  // namespace
}  // namespace umbra::bench_localizer

int main(int argc, char** argv) {
  return umbra::app::run_main("bench_localizer", [&] { return umbra::bench_localizer::dispatch(argc, argv); });
}
