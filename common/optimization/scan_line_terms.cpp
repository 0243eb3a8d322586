// Scan adjustment internals: the lines linearised and eliminated (scan_line_terms.hpp).
#include "optimization/scan_line_terms.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "optimization/constraints.hpp"
#include "optimization/scan_cells.hpp"

namespace umbra::optimization::scan_detail {
namespace {

// The line's residuals and Jacobians: each point's distance r to the line (mu, n) against
// its frame's pose and the line's two unknowns, weighted, summed into `term`.
LineTerm line_term(const CellLine& line, const std::vector<Pose2>& poses, const ScanAdjustmentConfig& c, bool plain,
                   RoundCells* out) {
  const Eigen::Vector2d& mu = line.mu;
  const Eigen::Vector2d& n = line.n;
  const std::vector<Eigen::Vector2d>& q = line.points.q;
  const std::vector<double>& variance = line.points.variance;
  const Eigen::Vector2d t = perp(n);
  LineTerm term;
  term.frames = line.frames;
  term.b.assign(line.frames.size(), Row23::Zero());
  term.d.assign(line.frames.size(), Eigen::Matrix3d::Zero());
  term.g_pose.assign(line.frames.size(), Eigen::Vector3d::Zero());
  std::size_t slot = 0;
  for (std::size_t i = 0; i < line.used.size(); ++i) {
    while (term.frames[slot] != line.used[i].frame) ++slot;
    const Pose2& pose = poses[static_cast<std::size_t>(line.used[i].frame)];
    const Eigen::Vector2d rel = q[i] - mu;
    const double r = n.dot(rel);  // distance to the line
    const double u = r / std::sqrt(variance[i]);
    const double w = (plain ? 1.0 : 1.0 / (1.0 + (u / c.robust_scale) * (u / c.robust_scale))) / variance[i];  // Cauchy IRLS weight
    const Eigen::Vector3d j(n.x(), n.y(), n.dot(perp(q[i] - pose.translation())));  // d r / d pose
    const Eigen::Vector2d a(t.dot(rel), -1.0);                                       // d r / d line
    term.a += w * a * a.transpose();
    term.g_line += w * a * r;
    term.b[slot] += w * a * j.transpose();
    term.d[slot] += w * j * j.transpose();
    term.g_pose[slot] += w * j * r;
    ++out->points;
    out->sq_sum += r * r;
    out->robust_cost += plain ? u * u : c.robust_scale * c.robust_scale * std::log1p((u / c.robust_scale) * (u / c.robust_scale));
    if (std::abs(u) < c.robust_scale) out->inlier_sq_sum += r * r, ++out->inliers;
  }
  return term;
}

}  // namespace

RoundCells linearise_cells(const std::vector<WorldScan>& world, const std::vector<Pose2>& poses,
                           const ScanAdjustmentConfig& c, const Cells& cells, bool plain) {
  RoundCells out;
  for (const auto& obs : cells) {
    CellLine line;
    if (!fit_cell(world, obs, c, &line)) continue;
    out.terms.push_back(line_term(line, poses, c, plain, &out));
  }
  return out;
}

ReducedSystem::ReducedSystem(const PoseGraph& graph, const RoundCells& cells, const std::vector<int>& block_of_node,
                             int blocks)
    : graph_(graph), block_(block_of_node), matrix_(blocks, pattern(graph, cells, block_of_node)),
      rhs_(Eigen::VectorXd::Zero(3 * blocks)), diagonal_(Eigen::VectorXd::Zero(3 * blocks)) {}

void ReducedSystem::add_graph(const std::vector<Pose2>& poses) {
  for (const auto& c : graph_.relative) {
    const RelativeLinearization lin = linearize(c, poses[static_cast<std::size_t>(c.from)], poses[static_cast<std::size_t>(c.to)]);
    const Eigen::LLT<Eigen::Matrix3d> llt(c.covariance);
    const Eigen::Matrix3d jf = llt.matrixL().solve(lin.jacobian_from), jt = llt.matrixL().solve(lin.jacobian_to);
    const Eigen::Vector3d e = llt.matrixL().solve(lin.residual);
    add_pair(c.from, c.to, jf.transpose() * jf, jt.transpose() * jt, jf.transpose() * jt, jf.transpose() * e,
             jt.transpose() * e);
  }
  for (const auto& c : graph_.priors) {
    const PriorLinearization lin = linearize(c, poses[static_cast<std::size_t>(c.node)]);
    const Eigen::LLT<Eigen::Matrix3d> llt(c.covariance);
    const Eigen::Matrix3d jw = llt.matrixL().solve(lin.jacobian);
    add_unary(c.node, jw.transpose() * jw, jw.transpose() * llt.matrixL().solve(lin.residual));
  }
  for (const auto& c : graph_.positions) {
    const PositionLinearization lin = linearize(c, poses[static_cast<std::size_t>(c.node)]);
    const Eigen::LLT<Eigen::Matrix2d> llt(c.covariance);
    const Eigen::Matrix<double, 2, 3> jw = llt.matrixL().solve(lin.jacobian);
    add_unary(c.node, jw.transpose() * jw, jw.transpose() * llt.matrixL().solve(lin.residual));
  }
}

bool ReducedSystem::add_cells(const RoundCells& cells) {
  for (const auto& term : cells.terms) {
    const Eigen::LDLT<Eigen::Matrix2d> a(term.a);
    if (a.info() != Eigen::Success || !(a.vectorD().minCoeff() > 1e-12 * a.vectorD().maxCoeff())) continue;
    std::vector<Row23> ab(term.frames.size());  // A^-1 B_k
    for (std::size_t k = 0; k < term.frames.size(); ++k) ab[k] = a.solve(term.b[k]);
    const Eigen::Vector2d ag = a.solve(term.g_line);
    for (std::size_t k = 0; k < term.frames.size(); ++k) {
      const int bk = block(term.frames[k]);
      if (bk < 0) continue;
      add_diagonal(bk, term.d[k] - term.b[k].transpose() * ab[k]);
      rhs_.segment<3>(3 * bk) -= term.g_pose[k] - term.b[k].transpose() * ag;
      for (std::size_t l = k + 1; l < term.frames.size(); ++l) {
        const int bl = block(term.frames[l]);
        if (bl < 0) continue;
        const int slot = matrix_.find_slot(bk, bl);
        if (slot < 0) return false;
        matrix_.add_off_diagonal(slot, bk, -term.b[k].transpose() * ab[l]);
      }
    }
  }
  return true;
}

SymmetricBlockMatrix ReducedSystem::damped(double lambda) const {
  SymmetricBlockMatrix m = matrix_;
  for (int b = 0; b < m.num_blocks(); ++b) m.add_diagonal(b, Eigen::Matrix3d(lambda * diagonal_.segment<3>(3 * b).asDiagonal()));
  return m;
}

void ReducedSystem::add_diagonal(int b, const Eigen::Matrix3d& h) {
  matrix_.add_diagonal(b, h);
  diagonal_.segment<3>(3 * b) += h.diagonal();
}

std::vector<std::pair<int, int>> ReducedSystem::pattern(const PoseGraph& graph, const RoundCells& cells,
                                                        const std::vector<int>& block_of_node) {
  const auto block = [&](int node) { return block_of_node[static_cast<std::size_t>(node)]; };
  std::vector<std::pair<int, int>> pairs;
  for (const auto& c : graph.relative)
    if (block(c.from) >= 0 && block(c.to) >= 0) pairs.emplace_back(block(c.from), block(c.to));
  for (const auto& term : cells.terms)
    for (std::size_t k = 0; k < term.frames.size(); ++k)
      for (std::size_t l = k + 1; l < term.frames.size(); ++l)
        if (block(term.frames[k]) >= 0 && block(term.frames[l]) >= 0)
          pairs.emplace_back(block(term.frames[k]), block(term.frames[l]));
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

void ReducedSystem::add_unary(int node, const Eigen::Matrix3d& h, const Eigen::Vector3d& g) {
  const int b = block(node);
  if (b < 0) return;
  add_diagonal(b, h);
  rhs_.segment<3>(3 * b) -= g;
}

void ReducedSystem::add_pair(int from, int to, const Eigen::Matrix3d& hff, const Eigen::Matrix3d& htt,
                             const Eigen::Matrix3d& hft, const Eigen::Vector3d& gf, const Eigen::Vector3d& gt) {
  add_unary(from, hff, gf);
  add_unary(to, htt, gt);
  const int bf = block(from), bt = block(to);
  if (bf < 0 || bt < 0) return;
  matrix_.add_off_diagonal(matrix_.find_slot(bf, bt), bf, hft);
}

}  // namespace umbra::optimization::scan_detail
