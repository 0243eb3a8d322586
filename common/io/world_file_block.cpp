// World file values with their file and line, and maps stacked across base files.
#include "io/world_file_block.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "io/error.hpp"

namespace umbra::io::detail {

std::uint64_t line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? static_cast<std::uint64_t>(m.line) + 1 : 0;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void Where::fail(const std::string& reason) const { throw ConfigError(*file, line, key, reason); }

Where Where::at(const std::string& sub, const YAML::Node& n) const {
  return {file, key + sub, line_of(n) ? line_of(n) : line};
}

double to_number(const YAML::Node& v, const Where& w, Range r, const std::string& unit) {
  if (!v.IsScalar()) w.fail("expected a number");
  const std::string& text = v.Scalar();
  double out = 0.0;
  const char* first = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const auto res = std::from_chars(first, text.data() + text.size(), out);
  if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(out))
    w.fail("expected a number, got '" + text + "'");
  if (out < r.min || out > r.max)
    w.fail("value " + text + " is out of range [" + number_text(r.min) + ", " + number_text(r.max) + "]" +
           (unit.empty() ? "" : " " + unit));
  return out;
}

int to_integer(const YAML::Node& v, const Where& w, Range r) {
  const double d = to_number(v, w, r, "");
  if (d != std::floor(d)) w.fail("expected an integer, got '" + v.Scalar() + "'");
  return static_cast<int>(d);
}

Eigen::Vector2d to_point(const YAML::Node& v, const Where& w) {
  if (!v.IsSequence() || v.size() != 2) w.fail("expected a point [x, y] in metres");
  const Range r{-1e7, 1e7};
  return {to_number(v[0], w.at("[0]", v[0]), r, "m"), to_number(v[1], w.at("[1]", v[1]), r, "m")};
}

std::vector<Eigen::Vector2d> to_points(const YAML::Node& v, const Where& w, std::size_t min_count) {
  if (!v.IsSequence()) w.fail("expected a list of points [[x, y], ...]");
  if (v.size() < min_count) w.fail("expected at least " + std::to_string(min_count) + " points");
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(to_point(v[i], w.at("[" + std::to_string(i) + "]", v[i])));
  return out;
}

Block::Block(const YAML::Node& node, const Where& where) : Block(std::vector<Layer>{{node, where.file}}, where) {}

Block::Block(const std::vector<Layer>& layers, const Where& where) : where_(where) {
  for (const Layer& layer : layers) add_layer(layer);
}

void Block::add_layer(const Layer& layer) {
  const YAML::Node& node = layer.node;
  if (!node.IsDefined() || node.IsNull()) return;  // absent block: every default
  if (!node.IsMap()) where_.fail("expected a map of keys");  // only ever the last layer (see child())
  std::vector<std::string> seen;  // duplicates within one file; a later file may override
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const Value value{kv.second, layer.file, line_of(kv.first)};
    for (const auto& k : seen)
      if (k == key) Where{layer.file, path(key), value.line}.fail("duplicate key");
    seen.push_back(key);
    if (Entry* e = find(key)) e->values.push_back(value);
    else entries_.push_back({key, {value}, false});
  }
}

const Block::Entry* Block::find(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

Block::Entry* Block::find(const std::string& key) {
  for (auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

Where Block::where(const std::string& key) const {
  if (const Entry* e = find(key)) return {e->values.back().file, path(key), e->values.back().line};
  return {where_.file, path(key), where_.line};
}

YAML::Node Block::get(const std::string& key, bool required) {
  if (Entry* e = find(key)) {
    e->used = true;
    if (e->values.back().node.IsNull()) where(key).fail("has no value");
    return e->values.back().node;
  }
  if (required) where(key).fail("missing (required)");
  return YAML::Node(YAML::NodeType::Undefined);
}

void Block::number(const std::string& key, double* out, Range r, const std::string& unit) {
  const YAML::Node v = get(key);
  if (v.IsDefined()) *out = to_number(v, where(key), r, unit);
}

void Block::integer(const std::string& key, int* out, Range r) {
  const YAML::Node v = get(key);
  if (v.IsDefined()) *out = to_integer(v, where(key), r);
}

void Block::boolean(const std::string& key, bool* out) {
  const YAML::Node v = get(key);
  if (!v.IsDefined()) return;
  const std::string t = v.IsScalar() ? v.Scalar() : "";
  if (t == "true") *out = true;
  else if (t == "false") *out = false;
  else where(key).fail("expected true or false");
}

void Block::text(const std::string& key, std::string* out, bool required) {
  const YAML::Node v = get(key, required);
  if (!v.IsDefined()) return;
  if (!v.IsScalar()) where(key).fail("expected text");
  *out = v.Scalar();
}

Block Block::child(const std::string& key, bool required) {
  const YAML::Node last = get(key, required);
  std::vector<Layer> layers;
  if (const Entry* e = find(key)) {
    // The maps given by the last files, merged; a non-map value ends the stack (it
    // replaces what came before and fails as "expected a map" when read).
    std::size_t first = e->values.size() - 1;
    while (first > 0 && e->values[first].node.IsMap() && e->values[first - 1].node.IsMap()) --first;
    for (std::size_t i = first; i < e->values.size(); ++i) layers.push_back({e->values[i].node, e->values[i].file});
  } else {
    layers.push_back({last, where_.file});
  }
  return Block(layers, where(key));
}

void Block::finish() const {
  for (const auto& e : entries_)
    if (!e.used) Where{e.values.back().file, path(e.key), e.values.back().line}.fail("unknown key");
}

}  // namespace umbra::io::detail
