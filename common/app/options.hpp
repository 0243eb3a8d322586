#pragma once
// GNU-style long options for every umbra program: --name VALUE, --name=VALUE,
// repeated options, flags, positionals, and --help. Bad usage throws UsageError,
// which run_main turns into a one-line reason on stderr and exit code 2.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace umbra::app {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Options {
 public:
  Options(std::string program, std::string synopsis, std::string description);

  void flag(const std::string& name, const std::string& help, bool* out);
  void value(const std::string& name, const std::string& metavar, const std::string& help, std::string* out,
             bool required = false);
  void repeated(const std::string& name, const std::string& metavar, const std::string& help,
                std::vector<std::string>* out);
  void positional(const std::string& name, const std::string& help, std::string* out, bool required = true);
  /// Adds --config FILE (repeatable) and --set KEY=VALUE (repeatable) and --print-config;
  /// with --print-config given, parse() checks no required option or argument.
  void config_options(std::vector<std::string>* files, std::vector<std::string>* sets, bool* print_config);
  /// Free text appended to --help (examples, exit codes).
  void epilog(const std::string& text) { epilog_ = text; }

  /// Parses argv. Returns false if --help was given (help already printed to stdout).
  bool parse(int argc, char** argv);
  std::string help() const;
  /// True when the named option appeared on the command line.
  bool given(const std::string& name) const;

 private:
  struct Spec {
    std::string name, metavar, help;
    enum Kind { kFlag, kValue, kRepeated } kind = kFlag;
    bool* flag = nullptr;
    std::string* value = nullptr;
    std::vector<std::string>* values = nullptr;
    bool required = false;
  };
  struct Positional {
    std::string name, help;
    std::string* out = nullptr;
    bool required = true;
  };
  const Spec* find(const std::string& name) const;

  std::string program_, synopsis_, description_, epilog_;
  std::vector<Spec> specs_;
  std::vector<Positional> positionals_;
  std::vector<std::string> given_;
};

/// Parses "a,b,c" into numbers; throws UsageError naming the option.
std::vector<double> parse_number_list(const std::string& option, const std::string& text, std::size_t expected);
/// ... any number of them (empty text: none).
std::vector<double> parse_number_list(const std::string& option, const std::string& text);
double parse_number(const std::string& option, const std::string& text);
int parse_int(const std::string& option, const std::string& text);
/// A non-negative integer of 64 bits (a seed); throws UsageError naming the option.
std::uint64_t parse_unsigned(const std::string& option, const std::string& text);

}  // namespace umbra::app
