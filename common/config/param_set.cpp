#include "config/param_set.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "io/error.hpp"

namespace umbra::config {
namespace {

enum class Kind { kDouble, kInt, kBool, kString, kList, kCustom };

std::string format_double(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep YAML floats floats
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool parse_double(const std::string& text, double* out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* first = t.data();
  if (*first == '+') ++first;
  auto res = std::from_chars(first, t.data() + t.size(), *out);
  return res.ec == std::errc() && res.ptr == t.data() + t.size() && std::isfinite(*out);
}

std::string range_text(const Range& r) {
  auto side = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : format_double(v); };
  return "[" + side(r.min) + ", " + side(r.max) + "]";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

struct ParamSet::Entry {
  std::string key;
  Kind kind = Kind::kDouble;
  double* d = nullptr;
  int* i = nullptr;
  bool* b = nullptr;
  std::string* s = nullptr;
  std::vector<double>* list = nullptr;
  std::size_t length = 0;
  Range range;
  std::string unit;
  std::string help;
  std::vector<std::string> choices;
  std::function<std::string()> custom_format;
  std::function<std::string(const std::string&)> custom_parse;
  std::string custom_constraint;

  std::string format() const {
    switch (kind) {
      case Kind::kDouble: return format_double(*d);
      case Kind::kInt: return std::to_string(*i);
      case Kind::kBool: return *b ? "true" : "false";
      case Kind::kString: return *s;
      case Kind::kList: {
        std::string out = "[";
        for (std::size_t k = 0; k < list->size(); ++k) out += (k ? ", " : "") + format_double((*list)[k]);
        return out + "]";
      }
      case Kind::kCustom: return custom_format();
    }
    return {};
  }

  std::string constraint() const {
    switch (kind) {
      case Kind::kDouble:
      case Kind::kInt: return range_text(range);
      case Kind::kBool: return "true | false";
      case Kind::kString: {
        std::string c;
        for (const auto& ch : choices) c += (c.empty() ? "" : " | ") + ch;
        return c.empty() ? "text" : c;
      }
      case Kind::kList: return std::to_string(length) + " numbers, each " + range_text(range);
      case Kind::kCustom: return custom_constraint;
    }
    return {};
  }

  void check_range(double v, const std::string& text, const std::string& origin, std::uint64_t line) const {
    if (v < range.min || v > range.max)
      throw ConfigError(origin, line, key, "value " + text + " is out of range " + range_text(range) +
                                               (unit.empty() ? "" : " " + unit));
  }

  void parse(const std::string& raw, const std::string& origin, std::uint64_t line) {
    const std::string text = trim(raw);
    switch (kind) {
      case Kind::kDouble: {
        double v = 0;
        if (!parse_double(text, &v)) throw ConfigError(origin, line, key, "expected a number, got '" + text + "'");
        check_range(v, text, origin, line);
        *d = v;
        return;
      }
      case Kind::kInt: {
        long long v = 0;
        auto res = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size())
          throw ConfigError(origin, line, key, "expected an integer, got '" + text + "'");
        check_range(static_cast<double>(v), text, origin, line);
        *i = static_cast<int>(v);
        return;
      }
      case Kind::kBool: {
        if (text == "true" || text == "yes" || text == "on" || text == "1") { *b = true; return; }
        if (text == "false" || text == "no" || text == "off" || text == "0") { *b = false; return; }
        throw ConfigError(origin, line, key, "expected true or false, got '" + text + "'");
      }
      case Kind::kString: {
        if (!choices.empty() && std::find(choices.begin(), choices.end(), text) == choices.end())
          throw ConfigError(origin, line, key, "'" + text + "' is not one of " + constraint());
        *s = text;
        return;
      }
      case Kind::kList: {
        std::string body = text;
        if (body.size() >= 2 && body.front() == '[' && body.back() == ']') body = body.substr(1, body.size() - 2);
        std::vector<double> values;
        std::stringstream ss(body);
        std::string item;
        while (std::getline(ss, item, ',')) {
          double v = 0;
          if (!parse_double(item, &v))
            throw ConfigError(origin, line, key, "expected a list of numbers, got '" + text + "'");
          check_range(v, trim(item), origin, line);
          values.push_back(v);
        }
        if (values.size() != length)
          throw ConfigError(origin, line, key, "expected " + std::to_string(length) + " numbers, got " +
                                                   std::to_string(values.size()));
        *list = values;
        return;
      }
      case Kind::kCustom: {
        const std::string why = custom_parse(text);
        if (!why.empty()) throw ConfigError(origin, line, key, why);
        return;
      }
    }
  }
};

ParamSet::ParamSet() = default;
ParamSet::~ParamSet() = default;
ParamSet::ParamSet(ParamSet&&) noexcept = default;
ParamSet& ParamSet::operator=(ParamSet&&) noexcept = default;

void ParamSet::add_entry(std::unique_ptr<Entry> e) {
  // Registration errors are programming errors: fail loudly in every build.
  if (has(e->key)) throw std::logic_error("parameter registered twice: " + e->key);
  entries_.push_back(std::move(e));
}

void ParamSet::add(const std::string& key, double* field, Range range, const std::string& unit,
                   const std::string& help) {
  auto e = std::make_unique<Entry>();
  e->key = key, e->kind = Kind::kDouble, e->d = field, e->range = range, e->unit = unit, e->help = help;
  add_entry(std::move(e));
}

void ParamSet::add(const std::string& key, int* field, Range range, const std::string& unit,
                   const std::string& help) {
  auto e = std::make_unique<Entry>();
  e->key = key, e->kind = Kind::kInt, e->i = field, e->range = range, e->unit = unit, e->help = help;
  add_entry(std::move(e));
}

void ParamSet::add(const std::string& key, bool* field, const std::string& help) {
  auto e = std::make_unique<Entry>();
  e->key = key, e->kind = Kind::kBool, e->b = field, e->help = help;
  add_entry(std::move(e));
}

void ParamSet::add(const std::string& key, std::string* field, std::vector<std::string> choices,
                   const std::string& help) {
  auto e = std::make_unique<Entry>();
  e->key = key, e->kind = Kind::kString, e->s = field, e->choices = std::move(choices), e->help = help;
  add_entry(std::move(e));
}

void ParamSet::add(const std::string& key, std::vector<double>* field, std::size_t length, Range range,
                   const std::string& unit, const std::string& help) {
  auto e = std::make_unique<Entry>();
  e->key = key, e->kind = Kind::kList, e->list = field, e->length = length, e->range = range, e->unit = unit,
  e->help = help;
  add_entry(std::move(e));
}

void ParamSet::add_custom(const std::string& key, std::function<std::string()> format,
                          std::function<std::string(const std::string&)> parse, const std::string& constraint,
                          const std::string& unit, const std::string& help) {
  auto e = std::make_unique<Entry>();
  e->key = key, e->kind = Kind::kCustom, e->custom_format = std::move(format), e->custom_parse = std::move(parse),
  e->custom_constraint = constraint, e->unit = unit, e->help = help;
  add_entry(std::move(e));
}

bool ParamSet::has(const std::string& key) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const auto& e) { return e->key == key; });
}

std::vector<std::string> ParamSet::keys() const {
  std::vector<std::string> k;
  for (const auto& e : entries_) k.push_back(e->key);
  return k;
}

ParamSet::Entry& ParamSet::entry(const std::string& key, const std::string& origin, std::uint64_t line) {
  for (auto& e : entries_)
    if (e->key == key) return *e;
  // Suggest the closest known key (edit distance of at most 3).
  std::string hint;
  std::size_t best = 4;
  for (const auto& e : entries_) {
    const std::size_t d = edit_distance(key, e->key);
    if (d < best) best = d, hint = " (did you mean " + e->key + "?)";
  }
  throw ConfigError(origin, line, key, "unknown key" + hint);
}

std::string ParamSet::value_text(const std::string& key) const {
  for (const auto& e : entries_)
    if (e->key == key) return e->format();
  throw ConfigError("", 0, key, "unknown key");
}

void ParamSet::set(const std::string& key, const std::string& value, const std::string& origin, std::uint64_t line) {
  entry(key, origin, line).parse(value, origin, line);
}

void ParamSet::set_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set", 0, assignment, "expected key=value");
  set(trim(assignment.substr(0, eq)), assignment.substr(eq + 1), "--set", 0);
}

namespace {
// Deeper than any registered key: only a recursive alias (a: &x {b: *x}) gets here.
constexpr int kMaxNesting = 32;

void flatten(const YAML::Node& node, const std::string& prefix, const std::string& origin, int depth,
             const std::function<void(const std::string&, const YAML::Node&)>& visit) {
  if (depth > kMaxNesting)
    throw ConfigError(origin, static_cast<std::uint64_t>(node.Mark().line + 1), "",
                      "maps nested more than " + std::to_string(kMaxNesting) + " deep (a recursive alias?)");
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (!kv.first.IsScalar())  // a list, a map or null as a key: no parameter is named so
        throw ConfigError(origin, static_cast<std::uint64_t>(kv.first.Mark().line + 1), prefix,
                          "a key must be a plain name, not a list, a map or null");
      const std::string k = kv.first.Scalar();
      flatten(kv.second, prefix.empty() ? k : prefix + "." + k, origin, depth + 1, visit);
    }
  } else if (node.IsNull()) {
    if (!prefix.empty())
      throw ConfigError(origin, static_cast<std::uint64_t>(node.Mark().line + 1), prefix, "has no value");
  } else {
    visit(prefix, node);
  }
}
}  // namespace

void ParamSet::load_string(const std::string& yaml, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin, static_cast<std::uint64_t>(e.mark.line + 1), "", "not valid YAML: " + e.msg);
  }
  if (root.IsNull()) return;  // an empty file changes nothing
  if (!root.IsMap()) throw ConfigError(origin, 1, "", "expected a map of keys at the top level");
  flatten(root, "", origin, 0, [&](const std::string& key, const YAML::Node& value) {
    const auto line = static_cast<std::uint64_t>(value.Mark().line + 1);
    Entry& e = entry(key, origin, line);
    if (value.IsSequence()) {
      if (e.kind != Kind::kList && e.kind != Kind::kCustom)
        throw ConfigError(origin, line, key, "expected a single value, got a list");
      std::string text = "[";
      for (std::size_t k = 0; k < value.size(); ++k) {
        if (!value[k].IsScalar()) throw ConfigError(origin, line, key, "expected a list of numbers");
        text += (k ? "," : "") + value[k].Scalar();
      }
      e.parse(text + "]", origin, line);
    } else {
      e.parse(value.Scalar(), origin, line);
    }
  });
}

void ParamSet::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FileError(path, 0, "", "cannot open configuration file");
  std::stringstream ss;
  ss << in.rdbuf();
  load_string(ss.str(), path);
}

void ParamSet::apply(const std::vector<std::string>& files, const std::vector<std::string>& assignments) {
  for (const auto& f : files) load_file(f);
  for (const auto& a : assignments) set_assignment(a);
}

std::string ParamSet::to_yaml(const std::string& title) const {
  std::ostringstream out;
  out << "# " << title << "\n"
      << "# Every key with its default, unit and allowed range. Unknown keys and\n"
      << "# out-of-range values are rejected. Override with --config FILE or --set key=value.\n";
  std::vector<std::string> open;  // currently open map path
  for (const auto& e : entries_) {
    std::vector<std::string> parts;
    std::stringstream ks(e->key);
    std::string p;
    while (std::getline(ks, p, '.')) parts.push_back(p);
    std::size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) ++common;
    open.resize(common);
    for (std::size_t k = common; k + 1 < parts.size(); ++k) {
      if (k == 0) out << "\n";
      out << std::string(2 * k, ' ') << parts[k] << ":\n";
      open.push_back(parts[k]);
    }
    const std::string indent(2 * (parts.size() - 1), ' ');
    out << indent << "# " << e->help;
    if (!e->unit.empty()) out << " [" << e->unit << "]";
    out << " (" << e->constraint() << ")\n";
    out << indent << parts.back() << ": " << e->format() << "\n";
  }
  return out.str();
}

std::string ParamSet::describe() const {
  std::ostringstream out;
  for (const auto& e : entries_) {
    out << "  " << e->key << " = " << e->format();
    if (!e->unit.empty()) out << " " << e->unit;
    out << "  " << e->constraint() << "\n      " << e->help << "\n";
  }
  return out.str();
}

}  // namespace umbra::config
