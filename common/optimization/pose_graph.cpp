// The constraint network of the map optimisation (Yang et al. 2011, section 3.4).
#include "optimization/pose_graph.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace umbra::optimization {

int PoseGraph::add_node(const Pose2& initial) {
  initial_poses.push_back(initial);
  return num_nodes() - 1;
}

int PoseGraph::add_relative(int from, int to, const Pose2& measurement, const Eigen::Matrix3d& covariance,
                            const RobustKernel& kernel) {
  relative.push_back({from, to, measurement, covariance, kernel});
  return static_cast<int>(relative.size()) - 1;
}

int PoseGraph::add_prior(int node, const Pose2& measurement, const Eigen::Matrix3d& covariance,
                         const RobustKernel& kernel) {
  priors.push_back({node, measurement, covariance, kernel});
  return static_cast<int>(priors.size()) - 1;
}

int PoseGraph::add_position(int node, const Eigen::Vector2d& offset_in_robot_m, const Eigen::Vector2d& position_m,
                            const Eigen::Matrix2d& covariance, const RobustKernel& kernel) {
  positions.push_back({node, offset_in_robot_m, position_m, covariance, kernel});
  return static_cast<int>(positions.size()) - 1;
}

namespace {

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.heading); }

template <typename Matrix>
bool symmetric_positive_definite(const Matrix& m) {
  if (!m.allFinite()) return false;
  const double scale = m.cwiseAbs().maxCoeff();
  if (!(scale > 0.0) || (m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return false;
  return Eigen::LLT<Matrix>(m).info() == Eigen::Success;
}

std::string element(const char* kind, std::size_t k) { return std::string(kind) + "[" + std::to_string(k) + "]: "; }

std::string check_node(int node, int n) {
  if (node < 0 || node >= n) return "node " + std::to_string(node) + " out of range [0, " + std::to_string(n) + ")";
  return {};
}

template <typename Constraint, typename Measurement>
std::string check_common(const Constraint& c, bool measurement_finite, const Measurement& covariance) {
  if (!measurement_finite) return "measurement is not finite";
  if (!symmetric_positive_definite(covariance)) return "covariance is not symmetric positive definite";
  if (!is_valid(c.kernel)) return "robust kernel scale must be finite and > 0";
  return {};
}

std::string validate_relative(const PoseGraph& g) {
  for (std::size_t k = 0; k < g.relative.size(); ++k) {
    const auto& c = g.relative[k];
    std::string why = check_node(c.from, g.num_nodes());
    if (why.empty()) why = check_node(c.to, g.num_nodes());
    if (why.empty() && c.from == c.to) why = "constraint from a node to itself";
    if (why.empty()) why = check_common(c, finite(c.measurement), c.covariance);
    if (!why.empty()) return element("relative", k) + why;
  }
  return {};
}

std::string validate_absolute(const PoseGraph& g) {
  for (std::size_t k = 0; k < g.priors.size(); ++k) {
    const auto& c = g.priors[k];
    std::string why = check_node(c.node, g.num_nodes());
    if (why.empty()) why = check_common(c, finite(c.measurement), c.covariance);
    if (!why.empty()) return element("prior", k) + why;
  }
  for (std::size_t k = 0; k < g.positions.size(); ++k) {
    const auto& c = g.positions[k];
    std::string why = check_node(c.node, g.num_nodes());
    const bool ok = c.offset_in_robot_m.allFinite() && c.position_m.allFinite();
    if (why.empty()) why = check_common(c, ok, c.covariance);
    if (!why.empty()) return element("position", k) + why;
  }
  return {};
}

}  // namespace

std::string validate(const PoseGraph& graph) {
  for (std::size_t k = 0; k < graph.initial_poses.size(); ++k)
    if (!finite(graph.initial_poses[k])) return element("initial_poses", k) + "pose is not finite";
  std::string why = validate_relative(graph);
  if (why.empty()) why = validate_absolute(graph);
  return why;
}

}  // namespace umbra::optimization
