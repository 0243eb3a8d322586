#pragma once
// One validated parameter registry for every program (libpointmatcher-style): each
// module's config struct binds its fields here with a unit, a range and a help line.
// The registry loads YAML files (--config) and key=value overrides (--set), rejects
// unknown keys and out-of-range values naming the key and the file, and writes the
// commented defaults that live in config/.
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace umbra::config {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

class ParamSet {
 public:
  ParamSet();
  ~ParamSet();
  ParamSet(ParamSet&&) noexcept;
  ParamSet& operator=(ParamSet&&) noexcept;

  /// Registration. `key` is dotted ("icp.max_iterations"); the field's current value
  /// is its default. `unit` is shown in help and in the written YAML ("m", "rad", "count", "").
  void add(const std::string& key, double* field, Range range, const std::string& unit, const std::string& help);
  void add(const std::string& key, int* field, Range range, const std::string& unit, const std::string& help);
  void add(const std::string& key, bool* field, const std::string& help);
  void add(const std::string& key, std::string* field, std::vector<std::string> choices, const std::string& help);
  /// A fixed-length list of numbers, each within `range`.
  void add(const std::string& key, std::vector<double>* field, std::size_t length, Range range,
           const std::string& unit, const std::string& help);

  /// A value with its own text form (enums, small vectors): `parse` returns an empty
  /// string on success or the reason it failed; `constraint` describes valid values.
  void add_custom(const std::string& key, std::function<std::string()> format,
                  std::function<std::string(const std::string&)> parse, const std::string& constraint,
                  const std::string& unit, const std::string& help);

  /// Sets one key from text; `origin` and `line` name where it came from. Throws ConfigError.
  void set(const std::string& key, const std::string& value, const std::string& origin = "--set",
           std::uint64_t line = 0);
  /// Parses "key=value" (the --set form). Throws ConfigError.
  void set_assignment(const std::string& assignment);
  /// Loads a YAML file whose nested maps flatten to dotted keys. Throws ConfigError / FileError.
  void load_file(const std::string& path);
  /// Loads YAML text; `origin` names it in errors.
  void load_string(const std::string& yaml, const std::string& origin);
  /// Applies --config files then --set assignments, in order.
  void apply(const std::vector<std::string>& files, const std::vector<std::string>& assignments);

  bool has(const std::string& key) const;
  std::vector<std::string> keys() const;
  /// The current value of a key as it would be written to YAML.
  std::string value_text(const std::string& key) const;
  /// Commented YAML with every key's current value, unit, range and help.
  std::string to_yaml(const std::string& title) const;
  /// One line per key for --help-config.
  std::string describe() const;

 private:
  struct Entry;
  Entry& entry(const std::string& key, const std::string& origin, std::uint64_t line);
  void add_entry(std::unique_ptr<Entry> e);
  std::vector<std::unique_ptr<Entry>> entries_;
};

}  // namespace umbra::config
