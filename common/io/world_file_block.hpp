#pragma once
// The machinery of the world file reader (io/world_file.hpp), private to io/: every
// value carries the file and line it came from; a Block is one YAML map whose keys
// must all be known, possibly stacked from several files (a world file and the
// `base:` files it builds on: a later file's key replaces an earlier one's, maps are
// merged key by key, lists replaced whole).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sim/drive.hpp"

namespace umbra::io::detail {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

std::uint64_t line_of(const YAML::Node& n);
std::string number_text(double v);

/// Where a value sits: the file, its dotted key and its line.
struct Where {
  const std::string* file;
  std::string key;
  std::uint64_t line;
  [[noreturn]] void fail(const std::string& reason) const;
  Where at(const std::string& sub, const YAML::Node& n) const;
};

double to_number(const YAML::Node& v, const Where& w, Range r, const std::string& unit);
int to_integer(const YAML::Node& v, const Where& w, Range r);
Eigen::Vector2d to_point(const YAML::Node& v, const Where& w);
std::vector<Eigen::Vector2d> to_points(const YAML::Node& v, const Where& w, std::size_t min_count);

/// One file's YAML node (a map, or absent).
struct Layer {
  YAML::Node node;
  const std::string* file;
};

/// One YAML map whose keys must all be known: every key read marks it used, finish()
/// rejects the rest.
class Block {
 public:
  Block(const YAML::Node& node, const Where& where);
  /// Stacked maps, the base file's first.
  Block(const std::vector<Layer>& layers, const Where& where);

  std::string path(const std::string& key) const { return where_.key.empty() ? key : where_.key + "." + key; }
  Where where(const std::string& key) const;
  bool has(const std::string& key) const { return find(key) != nullptr; }

  /// The value of `key` (the last file's), or an undefined node when absent (marks
  /// the key used).
  YAML::Node get(const std::string& key, bool required = false);

  void number(const std::string& key, double* out, Range r, const std::string& unit);
  void integer(const std::string& key, int* out, Range r);
  void boolean(const std::string& key, bool* out);
  void text(const std::string& key, std::string* out, bool required);
  /// The map under `key`, merged across the files that give it.
  Block child(const std::string& key, bool required = false);

  void finish() const;

 private:
  struct Value {
    YAML::Node node;
    const std::string* file;
    std::uint64_t line;  ///< of the key
  };
  struct Entry {
    std::string key;
    std::vector<Value> values;  ///< one per file that gives the key, base first
    bool used = false;
  };
  void add_layer(const Layer& layer);
  const Entry* find(const std::string& key) const;
  Entry* find(const std::string& key);

  Where where_;
  std::vector<Entry> entries_;
};

/// A list under `key` read item by item (each a Block); absent: empty.
template <class T, class Read>
std::vector<T> read_list(Block& parent, const std::string& key, Read read) {
  std::vector<T> out;
  const YAML::Node v = parent.get(key);
  if (!v.IsDefined()) return out;
  const Where w = parent.where(key);
  if (!v.IsSequence()) w.fail("expected a list");
  for (std::size_t i = 0; i < v.size(); ++i) {
    Block item(v[i], w.at("[" + std::to_string(i) + "]", v[i]));
    out.push_back(read(item));
  }
  return out;
}

// Readers shared by world_file.cpp and world_file_dynamic.cpp.
std::vector<sim::SpeedKnot> read_speed_profile(const YAML::Node& v, const Where& w);
/// A path block; movers' paths take no wave and no laps.
sim::PathSpec read_path(Block b, bool for_mover);
std::vector<sim::Mover> read_movers(Block& top);
std::vector<sim::GpsFault> read_gps_faults(Block& drive);

}  // namespace umbra::io::detail
