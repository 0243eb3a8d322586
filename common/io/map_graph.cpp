// The GRPH section (maps/README.md): the network that made the map, its visitor nodes and
// its links, so that mapper --update solves the old drives' links again as they were
// (optional: readers that predate it skip it).
#include <cmath>
#include <cstring>

#include "io/error.hpp"
#include "io/map_checks.hpp"
#include "io/map_format.hpp"

namespace umbra::io::detail::map_format {
namespace {

constexpr std::size_t kVisitorBytes = 4 + 4 * 8;
constexpr std::size_t kLinkBytes = 3 * 4 + 9 * 8;
constexpr std::size_t kFixNodeBytes = 4 + 3 * 8;

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.heading); }

/// Nothing when the link is plausible, else the field and why not.
MapCheck check_link(const MapLink& l, std::uint64_t nodes) {
  if (l.from >= nodes) return MapProblem{"from", std::to_string(l.from) + " of " + std::to_string(nodes) + " nodes"};
  if (l.to >= nodes) return MapProblem{"to", std::to_string(l.to) + " of " + std::to_string(nodes) + " nodes"};
  if (l.from == l.to) return MapProblem{"to", "the link joins a node to itself"};
  if (l.kind >= kMapLinkKinds) return MapProblem{"kind", std::to_string(l.kind) + " is no link kind"};
  if (!finite(l.measurement)) return MapProblem{"measurement", "not finite"};
  if (!l.covariance.allFinite() || !(l.covariance(0, 0) > 0.0 && l.covariance(1, 1) > 0.0 && l.covariance(2, 2) > 0.0))
    return MapProblem{"covariance", "not finite or a variance not positive"};
  return std::nullopt;
}

MapCheck check_visitor(const MapVisitor& v) {
  if (!std::isfinite(v.timestamp_s)) return MapProblem{"timestamp_s", "not finite"};
  if (!finite(v.pose)) return MapProblem{"pose", "not finite"};
  return std::nullopt;
}

}  // namespace

MapCheck check_graph(const Map& map) {
  if (map.links.empty() && !map.visitors.empty())
    return MapProblem{"visitors", "visitors without links (a stored network needs its links)"};
  const std::uint64_t nodes = map.frames.size() + map.visitors.size();
  for (std::size_t k = 0; k < map.visitors.size(); ++k)
    if (auto c = check_visitor(map.visitors[k])) return MapProblem{"visitors[" + std::to_string(k) + "]." + c->field, c->reason};
  for (std::size_t k = 0; k < map.links.size(); ++k)
    if (auto c = check_link(map.links[k], nodes)) return MapProblem{"links[" + std::to_string(k) + "]." + c->field, c->reason};
  if (!map.links.empty() && map.fix_nodes.size() != map.fixes.size())
    return MapProblem{"fix_nodes", std::to_string(map.fix_nodes.size()) + " for " + std::to_string(map.fixes.size()) + " kept fixes"};
  for (std::size_t k = 0; k < map.fix_nodes.size(); ++k)
    if (map.fix_nodes[k].node >= nodes || !finite(map.fix_nodes[k].offset))
      return MapProblem{"fix_nodes[" + std::to_string(k) + "]", "node out of range or offset not finite"};
  return std::nullopt;
}

std::vector<std::uint8_t> encode_graph(const Map& map) {
  std::vector<std::uint8_t> out;
  out.reserve(8 + kVisitorBytes * map.visitors.size() + kLinkBytes * map.links.size());
  put_u32(out, static_cast<std::uint32_t>(map.visitors.size()));
  for (const MapVisitor& v : map.visitors) {
    put_u32(out, v.drive);
    for (double x : {v.timestamp_s, v.pose.x, v.pose.y, v.pose.heading}) put_f64(out, x);
  }
  put_u32(out, static_cast<std::uint32_t>(map.links.size()));
  for (const MapLink& l : map.links) {
    put_u32(out, l.from);
    put_u32(out, l.to);
    put_u32(out, l.kind);
    for (double x : {l.measurement.x, l.measurement.y, l.measurement.heading}) put_f64(out, x);
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) put_f64(out, l.covariance(r, c));
  }
  put_u32(out, static_cast<std::uint32_t>(map.fix_nodes.size()));
  for (const MapFixNode& f : map.fix_nodes) {
    put_u32(out, f.node);
    for (double x : {f.offset.x, f.offset.y, f.offset.heading}) put_f64(out, x);
  }
  return out;
}

void decode_graph(const std::vector<std::uint8_t>& p, std::uint64_t frame_count, const std::string& file,
                  std::vector<MapVisitor>* visitors, std::vector<MapLink>* links, std::vector<MapFixNode>* fix_nodes) {
  auto need = [&](std::size_t bytes, const std::string& what) {
    if (p.size() < bytes)
      throw MapFormatError(file, 0, "GRPH", what + " need " + std::to_string(bytes) + " bytes, the section has " +
                                                std::to_string(p.size()));
  };
  need(4, "the visitor count");
  const std::uint32_t v_count = get_u32(p.data());
  const std::size_t links_at = 4 + kVisitorBytes * static_cast<std::size_t>(v_count);
  need(links_at + 4, std::to_string(v_count) + " visitors");
  const std::uint32_t l_count = get_u32(p.data() + links_at);
  const std::size_t fixes_at = links_at + 4 + kLinkBytes * static_cast<std::size_t>(l_count);
  need(fixes_at + 4, std::to_string(v_count) + " visitors and " + std::to_string(l_count) + " links");
  const std::uint32_t f_count = get_u32(p.data() + fixes_at);
  const std::size_t end = fixes_at + 4 + kFixNodeBytes * static_cast<std::size_t>(f_count);
  need(end, std::to_string(f_count) + " fix nodes");
  if (p.size() != end)
    throw MapFormatError(file, 0, "GRPH", std::to_string(p.size() - end) + " bytes after the last link");
  visitors->assign(v_count, MapVisitor{});
  for (std::uint32_t k = 0; k < v_count; ++k) {
    const std::uint8_t* b = p.data() + 4 + kVisitorBytes * k;
    MapVisitor& v = (*visitors)[k];
    v.drive = get_u32(b);
    v.timestamp_s = get_f64(b + 4);
    v.pose = Pose2(get_f64(b + 12), get_f64(b + 20), get_f64(b + 28));
    if (auto c = check_visitor(v)) throw MapFormatError(file, 0, "GRPH.visitor " + std::to_string(k) + "." + c->field, c->reason);
  }
  links->assign(l_count, MapLink{});
  const std::uint64_t nodes = frame_count + v_count;
  for (std::uint32_t k = 0; k < l_count; ++k) {
    const std::uint8_t* b = p.data() + links_at + 4 + kLinkBytes * k;
    MapLink& l = (*links)[k];
    l.from = get_u32(b);
    l.to = get_u32(b + 4);
    l.kind = get_u32(b + 8);
    l.measurement = Pose2(get_f64(b + 12), get_f64(b + 20), get_f64(b + 28));
    for (int r = 0, i = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c, ++i) l.covariance(r, c) = l.covariance(c, r) = get_f64(b + 36 + 8 * static_cast<std::size_t>(i));
    if (auto c = check_link(l, nodes)) throw MapFormatError(file, 0, "GRPH.link " + std::to_string(k) + "." + c->field, c->reason);
  }
  fix_nodes->assign(f_count, MapFixNode{});
  for (std::uint32_t k = 0; k < f_count; ++k) {
    const std::uint8_t* b = p.data() + fixes_at + 4 + kFixNodeBytes * k;
    MapFixNode& f = (*fix_nodes)[k];
    f.node = get_u32(b);
    f.offset = Pose2(get_f64(b + 4), get_f64(b + 12), get_f64(b + 20));
    if (f.node >= nodes || !finite(f.offset))
      throw MapFormatError(file, 0, "GRPH.fix " + std::to_string(k), "node out of range or offset not finite");
  }
}

}  // namespace umbra::io::detail::map_format
