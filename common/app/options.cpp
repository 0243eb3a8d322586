#include "app/options.hpp"

#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>

namespace umbra::app {

Options::Options(std::string program, std::string synopsis, std::string description)
    : program_(std::move(program)), synopsis_(std::move(synopsis)), description_(std::move(description)) {}

void Options::flag(const std::string& name, const std::string& help, bool* out) {
  Spec s;
  s.name = name, s.help = help, s.kind = Spec::kFlag, s.flag = out;
  specs_.push_back(s);
}

void Options::value(const std::string& name, const std::string& metavar, const std::string& help,
                    std::string* out, bool required) {
  Spec s;
  s.name = name, s.metavar = metavar, s.help = help, s.kind = Spec::kValue, s.value = out, s.required = required;
  specs_.push_back(s);
}

void Options::repeated(const std::string& name, const std::string& metavar, const std::string& help,
                       std::vector<std::string>* out) {
  Spec s;
  s.name = name, s.metavar = metavar, s.help = help, s.kind = Spec::kRepeated, s.values = out;
  specs_.push_back(s);
}

void Options::positional(const std::string& name, const std::string& help, std::string* out, bool required) {
  positionals_.push_back({name, help, out, required});
}

void Options::config_options(std::vector<std::string>* files, std::vector<std::string>* sets, bool* print_config) {
  repeated("config", "FILE", "load parameters from a YAML file (repeatable; later files win)", files);
  repeated("set", "KEY=VALUE", "override one parameter (repeatable; applied after --config)", sets);
  flag("print-config", "print every parameter with its value, unit and range as YAML, then exit", print_config);
}

const Options::Spec* Options::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

bool Options::given(const std::string& name) const {
  for (const auto& g : given_)
    if (g == name) return true;
  return false;
}

bool Options::parse(int argc, char** argv) {
  std::size_t next_positional = 0;
  bool only_positionals = false;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (!only_positionals && arg == "--") { only_positionals = true; continue; }
    if (!only_positionals && (arg == "--help" || arg == "-h")) {
      std::cout << help();
      return false;
    }
    if (!only_positionals && arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      std::string name = arg.substr(2), val;
      bool has_inline = false;
      if (const auto eq = name.find('='); eq != std::string::npos) {
        val = name.substr(eq + 1), name = name.substr(0, eq), has_inline = true;
      }
      const Spec* s = find(name);
      if (!s) throw UsageError("unknown option --" + name + " (see --help)");
      given_.push_back(name);
      if (s->kind == Spec::kFlag) {
        if (has_inline) throw UsageError("option --" + name + " takes no value");
        *s->flag = true;
        continue;
      }
      if (!has_inline) {
        if (k + 1 >= argc) throw UsageError("option --" + name + " needs a value " + s->metavar);
        val = argv[++k];
      }
      if (s->kind == Spec::kValue) *s->value = val;
      else s->values->push_back(val);
      continue;
    }
    if (!only_positionals && arg.size() > 1 && arg[0] == '-' && arg != "-")
      throw UsageError("unknown option " + arg + " (see --help)");
    if (next_positional >= positionals_.size()) throw UsageError("unexpected argument '" + arg + "' (see --help)");
    *positionals_[next_positional++].out = arg;
  }
  if (given("print-config") && find("print-config")) return true;  // prints and exits: needs nothing else
  for (std::size_t k = next_positional; k < positionals_.size(); ++k)
    if (positionals_[k].required) throw UsageError("missing argument " + positionals_[k].name + " (see --help)");
  for (const auto& s : specs_)
    if (s.required && !given(s.name)) throw UsageError("missing required option --" + s.name + " (see --help)");
  return true;
}

std::string Options::help() const {
  std::ostringstream out;
  out << "Usage: " << program_ << " " << synopsis_ << "\n\n" << description_ << "\n";
  if (!positionals_.empty()) {
    out << "\nArguments:\n";
    for (const auto& p : positionals_) out << "  " << p.name << "\n      " << p.help << "\n";
  }
  out << "\nOptions:\n";
  for (const auto& s : specs_) {
    out << "  --" << s.name;
    if (s.kind != Spec::kFlag) out << " " << s.metavar;
    if (s.required) out << "   (required)";
    out << "\n      " << s.help << "\n";
  }
  out << "  --help\n      print this help and exit\n";
  if (!epilog_.empty()) out << "\n" << epilog_ << "\n";
  out << "\nExit status: 0 on success, 2 on bad usage or bad input (reason on stderr), 1 on an internal error.\n";
  return out.str();
}

double parse_number(const std::string& option, const std::string& text) {
  double v = 0;
  const char* b = text.data();
  if (!text.empty() && *b == '+') ++b;
  auto r = std::from_chars(b, text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    throw UsageError("option --" + option + ": expected a number, got '" + text + "'");
  return v;
}

int parse_int(const std::string& option, const std::string& text) {
  int v = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw UsageError("option --" + option + ": expected an integer, got '" + text + "'");
  return v;
}

std::uint64_t parse_unsigned(const std::string& option, const std::string& text) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw UsageError("option --" + option + ": expected a non-negative integer, got '" + text + "'");
  return v;
}

std::vector<double> parse_number_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parse_number(option, item));
  return out;
}

std::vector<double> parse_number_list(const std::string& option, const std::string& text, std::size_t expected) {
  const std::vector<double> out = parse_number_list(option, text);
  if (out.size() != expected)
    throw UsageError("option --" + option + ": expected " + std::to_string(expected) + " comma-separated numbers, got '" +
                     text + "'");
  return out;
}

}  // namespace umbra::app
