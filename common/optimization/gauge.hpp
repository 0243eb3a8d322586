#pragma once
// Gauge and connectivity of the map optimisation (Yang et al. 2011, section 3.4): the
// relative constraints (eq. (2), eq. (3)-(4)) fix poses only up to a rigid motion of each
// connected part of the constraint network, so every part needs an anchor: a fixed node,
// an absolute pose prior, or GPS position fixes of two distinct points at least.
#include <string>
#include <vector>

#include "optimization/optimizer_config.hpp"
#include "optimization/pose_graph.hpp"

namespace umbra::optimization {

enum class GaugeStatus {
  kOk,                ///< every connected part is anchored
  kDisconnected,      ///< several parts and at least one has no anchor
  kUnderconstrained,  ///< one part, no anchor (e.g. a single GPS position fix)
  kInvalidFixedNode,  ///< a fixed node index out of range
};

struct GaugeAnalysis {
  GaugeStatus status = GaugeStatus::kOk;
  std::string message;                 ///< empty when kOk
  int num_components = 0;              ///< connected parts (relative constraints as edges)
  std::vector<int> component_of_node;  ///< part index per node, 0-based, in node order
  std::vector<bool> fixed;             ///< per node: held at its initial pose
  std::vector<int> fixed_nodes;        ///< sorted, unique
};

/// Applies config.fixed_nodes (and node 0 when there is no absolute constraint and
/// config.fix_first_node_without_absolute), labels the connected parts and checks that
/// every part is anchored.
GaugeAnalysis analyze_gauge(const PoseGraph& graph, const OptimizerConfig& config);

}  // namespace umbra::optimization
