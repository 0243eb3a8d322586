// Gauge and connectivity of the map optimisation (Yang et al. 2011, section 3.4).
#include "optimization/gauge.hpp"

#include <algorithm>
#include <numeric>

namespace umbra::optimization {
namespace {

class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(static_cast<std::size_t>(n)) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

// Components numbered in the order of their first node.
int label_components(const PoseGraph& g, std::vector<int>* component_of_node) {
  DisjointSets sets(g.num_nodes());
  for (const auto& c : g.relative) sets.unite(c.from, c.to);
  std::vector<int> label(g.initial_poses.size(), -1);
  component_of_node->assign(g.initial_poses.size(), -1);
  int count = 0;
  for (int i = 0; i < g.num_nodes(); ++i) {
    const int root = sets.find(i);
    if (label[root] < 0) label[root] = count++;
    (*component_of_node)[i] = label[root];
  }
  return count;
}

struct Anchor {
  bool anchored = false;
  const PositionConstraint* first_fix = nullptr;
};

// A second fix anchors the part when it was measured elsewhere and at another body point
// (another node or another offset): two distinct points fix the rotation.
bool second_anchor_point(const PositionConstraint& first, const PositionConstraint& p, double baseline_m) {
  if ((p.position_m - first.position_m).norm() < baseline_m) return false;
  return p.node != first.node || (p.offset_in_robot_m - first.offset_in_robot_m).norm() >= baseline_m;
}

std::vector<Anchor> find_anchors(const PoseGraph& g, const GaugeAnalysis& a, double baseline_m) {
  std::vector<Anchor> anchors(static_cast<std::size_t>(a.num_components));
  for (int node : a.fixed_nodes) anchors[a.component_of_node[node]].anchored = true;
  for (const auto& p : g.priors) anchors[a.component_of_node[p.node]].anchored = true;
  for (const auto& p : g.positions) {
    Anchor& anchor = anchors[a.component_of_node[p.node]];
    if (!anchor.first_fix)
      anchor.first_fix = &p;
    else if (second_anchor_point(*anchor.first_fix, p, baseline_m))
      anchor.anchored = true;
  }
  return anchors;
}

std::string unanchored_message(const GaugeAnalysis& a, const std::vector<Anchor>& anchors) {
  int unanchored = 0, first = -1;
  for (int k = 0; k < a.num_components; ++k)
    if (!anchors[k].anchored) ++unanchored, first = first < 0 ? k : first;
  const int node = static_cast<int>(std::find(a.component_of_node.begin(), a.component_of_node.end(), first) -
                                    a.component_of_node.begin());
  std::string text = std::to_string(unanchored) + " of " + std::to_string(a.num_components) +
                     " connected part(s) have no anchor (fixed node, pose prior or GPS fixes " +
                     "of two points); the first contains node " + std::to_string(node);
  if (anchors[first].first_fix) text += " and has GPS position fixes of one point only";
  return text;
}

}  // namespace

GaugeAnalysis analyze_gauge(const PoseGraph& graph, const OptimizerConfig& config) {
  GaugeAnalysis a;
  const int n = graph.num_nodes();
  a.fixed_nodes = config.fixed_nodes;
  std::sort(a.fixed_nodes.begin(), a.fixed_nodes.end());
  a.fixed_nodes.erase(std::unique(a.fixed_nodes.begin(), a.fixed_nodes.end()), a.fixed_nodes.end());
  for (int node : a.fixed_nodes) {
    if (node < 0 || node >= n) {
      a.status = GaugeStatus::kInvalidFixedNode;
      a.message = "fixed node " + std::to_string(node) + " out of range [0, " + std::to_string(n) + ")";
      return a;
    }
  }
  if (n > 0 && a.fixed_nodes.empty() && !graph.has_absolute_constraints() && config.fix_first_node_without_absolute)
    a.fixed_nodes.push_back(0);
  a.fixed.assign(static_cast<std::size_t>(n), false);
  for (int node : a.fixed_nodes) a.fixed[node] = true;

  a.num_components = label_components(graph, &a.component_of_node);
  const std::vector<Anchor> anchors = find_anchors(graph, a, config.min_position_baseline_m);
  const bool all_anchored = std::all_of(anchors.begin(), anchors.end(), [](const Anchor& x) { return x.anchored; });
  if (!all_anchored) {
    a.status = a.num_components > 1 ? GaugeStatus::kDisconnected : GaugeStatus::kUnderconstrained;
    a.message = unanchored_message(a, anchors);
  }
  return a;
}

}  // namespace umbra::optimization
