#pragma once
// Running the programs from the end-to-end tests: a file's bytes, and a shell command
// with its standard error kept.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace umbra::testing {

/// The whole file, byte for byte (empty when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// Runs `cmd` through the shell with its standard error written to `stderr_file` and
/// returned in *err: the exit status (-1 when it did not exit).
inline int run_keeping_stderr(const std::string& cmd, const std::filesystem::path& stderr_file, std::string* err) {
  const int status = std::system((cmd + " 2>" + stderr_file.string()).c_str());
  *err = slurp(stderr_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace umbra::testing
