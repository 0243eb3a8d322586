#pragma once
// Programs made of subcommands (`umbra-map info MAP`, `bench_localizer crop ...`):
// argv[1] names the command, which gets the rest of the command line (its own argv[0]
// is the command name); `--help` / `-h` lists the commands.
#include <string>
#include <vector>

namespace umbra::app {

struct Subcommand {
  const char* name;
  int (*run)(int argc, char** argv);
  const char* summary;  ///< one line for the listing
};

struct SubcommandHelp {
  std::string synopsis;     ///< after "Usage: ", e.g. "umbra-map COMMAND [options] MAP ..."
  std::string description;  ///< a paragraph before the listing
  std::string epilog;       ///< text after the listing
};

/// The listing --help prints.
std::string subcommand_help(const std::vector<Subcommand>& commands, const SubcommandHelp& help);

/// Runs the command argv[1] names and returns its exit code; --help prints the listing
/// to stdout and returns 0. Throws UsageError for a missing or unknown command.
int run_subcommand(int argc, char** argv, const std::vector<Subcommand>& commands, const SubcommandHelp& help);

}  // namespace umbra::app
