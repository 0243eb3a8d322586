// umbra-map: inspect, validate, export and draw map files (maps/README.md).
#include <cstring>
#include <iostream>
#include <string>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "commands.hpp"

namespace umbra::map_tool {
namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

constexpr Command kCommands[] = {
    {"info", info_main, "origin, frames, points, extent and provenance of a map (--json)"},
    {"validate", validate_main, "read and check everything; exit 0 if valid, 2 with the reason if not"},
    {"export-poses", export_poses_main, "frame poses as the shared pose CSV (or TUM)"},
    {"export-pcd", export_pcd_main, "all points with normals in the map frame as a binary PCD"},
    {"render", render_main, "a PNG picture of the map: points and the frame path"},
};

std::string usage() {
  std::string s =
      "Usage: umbra-map COMMAND [options] MAP ...\n\n"
      "Inspects, validates, exports and draws umbra map files (format: maps/README.md).\n\nCommands:\n";
  for (const Command& c : kCommands) s += "  " + std::string(c.name) + "\n      " + c.summary + "\n";
  s += "\n'umbra-map COMMAND --help' describes each command.\n"
       "\nExit status: 0 on success, 2 on bad usage or bad input (reason on stderr), 1 on an internal error.\n";
  return s;
}

int dispatch(int argc, char** argv) {
  if (argc < 2) throw app::UsageError("missing COMMAND (see --help)");
  const std::string name = argv[1];
  if (name == "--help" || name == "-h") {
    std::cout << usage();
    return 0;
  }
  for (const Command& c : kCommands)
    if (name == c.name) return c.run(argc - 1, argv + 1);
  throw app::UsageError("unknown command '" + name + "' (see --help)");
}

}  // namespace
}  // namespace umbra::map_tool

int main(int argc, char** argv) {
  return umbra::app::run_main("umbra-map", [&] { return umbra::map_tool::dispatch(argc, argv); });
}
