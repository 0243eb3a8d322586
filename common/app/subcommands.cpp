#include "app/subcommands.hpp"

#include <iostream>

#include "app/options.hpp"

namespace umbra::app {

std::string subcommand_help(const std::vector<Subcommand>& commands, const SubcommandHelp& help) {
  std::string s = "Usage: " + help.synopsis + "\n\n" + help.description + "\n\nCommands:\n";
  for (const Subcommand& c : commands) s += "  " + std::string(c.name) + "\n      " + c.summary + "\n";
  return s + "\n" + help.epilog;
}

int run_subcommand(int argc, char** argv, const std::vector<Subcommand>& commands, const SubcommandHelp& help) {
  if (argc < 2) throw UsageError("missing COMMAND (see --help)");
  const std::string name = argv[1];
  if (name == "--help" || name == "-h") {
    std::cout << subcommand_help(commands, help);
    return 0;
  }
  for (const Subcommand& c : commands)
    if (name == c.name) return c.run(argc - 1, argv + 1);
  throw UsageError("unknown command '" + name + "' (see --help)");
}

}  // namespace umbra::app
