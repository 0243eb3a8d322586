// Block pattern of the normal matrix and its CHOLMOD solves (Yang et al. 2011,
// section 3.4: V = (G^T C^-1 G)^-1 G^T C^-1 D, solved, never inverted).
#include "optimization/sparse_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>
#include <set>

#include "optimization/block_matrix.hpp"
#include "optimization/marginals.hpp"

namespace umbra::optimization {
namespace {

// A random symmetric positive-definite block matrix over the pattern of `pairs`,
// built as sum over pairs of J^T J with random 3x6 Jacobians plus a diagonal lift.
struct RandomSystem {
  SymmetricBlockMatrix sparse;
  Eigen::MatrixXd dense;
};

RandomSystem random_system(int blocks, const std::vector<std::pair<int, int>>& pairs, std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  RandomSystem s{SymmetricBlockMatrix(blocks, pairs), Eigen::MatrixXd::Zero(3 * blocks, 3 * blocks)};
  auto random3 = [&] {
    Eigen::Matrix3d m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = n(*rng);
    return m;
  };
  for (const auto& [a, b] : pairs) {
    const Eigen::Matrix3d ja = random3(), jb = random3();
    s.sparse.add_diagonal(a, ja.transpose() * ja);
    s.sparse.add_diagonal(b, jb.transpose() * jb);
    s.sparse.add_off_diagonal(s.sparse.find_slot(a, b), a, ja.transpose() * jb);
    s.dense.block<3, 3>(3 * a, 3 * a) += ja.transpose() * ja;
    s.dense.block<3, 3>(3 * b, 3 * b) += jb.transpose() * jb;
    s.dense.block<3, 3>(3 * a, 3 * b) += ja.transpose() * jb;
    s.dense.block<3, 3>(3 * b, 3 * a) += jb.transpose() * ja;
  }
  for (int a = 0; a < blocks; ++a) {
    s.sparse.add_diagonal(a, Eigen::Matrix3d::Identity());
    s.dense.block<3, 3>(3 * a, 3 * a) += Eigen::Matrix3d::Identity();
  }
  return s;
}

std::vector<std::pair<int, int>> ring_with_chords(int blocks) {
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < blocks; ++a) pairs.emplace_back(a, (a + 1) % blocks);
  for (int a = 0; a + 7 < blocks; a += 3) pairs.emplace_back(a + 7, a);  // reversed order on purpose
  pairs.emplace_back(2, 3);                                              // duplicate
  return pairs;
}

// Analyzes and factorizes s.sparse with `solver`, its ordering block-aligned (fatal failures
// otherwise: call through ASSERT_NO_FATAL_FAILURE).
void factor_block_aligned(SparseCholesky* solver, const RandomSystem& s) {
  ASSERT_TRUE(solver->analyze(s.sparse).ok());
  ASSERT_TRUE(solver->stats().block_aligned);
  ASSERT_TRUE(solver->factorize(s.sparse).ok());
}

TEST(SymmetricBlockMatrix, PatternIsSortedUpperTriangle) {
  const SymmetricBlockMatrix m(4, {{3, 1}, {0, 1}, {1, 0}});
  const auto& p = m.column_starts();
  const auto& i = m.row_indices();
  ASSERT_EQ(p.size(), 13u);
  // Columns of block 0: diagonal only (1, 2, 3 entries); block 1: block 0 above + diagonal.
  EXPECT_EQ(p[3] - p[0], 6);
  EXPECT_EQ(p[4] - p[3], 3 + 1);
  for (int col = 0; col < 12; ++col) {
    for (int k = p[col]; k < p[col + 1]; ++k) {
      EXPECT_LE(i[k], col);
      if (k > p[col]) {
        EXPECT_LT(i[k - 1], i[k]);
      }
    }
  }
  EXPECT_GE(m.find_slot(1, 3), 0);
  EXPECT_EQ(m.find_slot(1, 3), m.find_slot(3, 1));
  EXPECT_EQ(m.find_slot(0, 2), -1);
  EXPECT_EQ(m.find_slot(2, 2), -1);
}

TEST(SymmetricBlockMatrix, OffDiagonalBlocksLandTransposedWhenGivenFromBelow) {
  SymmetricBlockMatrix m(3, {{2, 0}});
  Eigen::Matrix3d b;
  b << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  m.add_off_diagonal(m.find_slot(0, 2), 2, b);  // block (2, 0) = b, so block (0, 2) = b^T
  const Eigen::MatrixXd d = m.to_dense();
  EXPECT_LT((d.block<3, 3>(6, 0) - b).norm(), 1e-15);
  EXPECT_LT((d.block<3, 3>(0, 6) - b.transpose()).norm(), 1e-15);
}

TEST(SparseCholesky, SolveMatchesDenseLdltOverRepeatedFactorisations) {
  std::mt19937 rng(3);
  const int blocks = 40;
  const auto pairs = ring_with_chords(blocks);
  SparseCholesky solver;
  ASSERT_TRUE(solver.analyze(SymmetricBlockMatrix(blocks, pairs)).ok());
  for (int round = 0; round < 3; ++round) {  // same pattern, new values: analysed once
    const RandomSystem s = random_system(blocks, pairs, &rng);
    EXPECT_LT((s.sparse.to_dense() - s.dense).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_TRUE(solver.factorize(s.sparse).ok());
    const Eigen::VectorXd b = Eigen::VectorXd::Random(3 * blocks);
    Eigen::VectorXd x;
    ASSERT_TRUE(solver.solve(b, &x).ok());
    const Eigen::VectorXd reference = s.dense.ldlt().solve(b);
    EXPECT_LT((x - reference).norm() / reference.norm(), 1e-10);
  }
  EXPECT_EQ(solver.stats().dimension, 3 * blocks);
  EXPECT_GT(solver.stats().factor_nonzeros, 0.0);
}

TEST(SparseCholesky, InverseDiagonalBlocksMatchDenseInverse) {
  const int blocks = 30;
  for (CholeskyMethod method : {CholeskyMethod::kSimplicial, CholeskyMethod::kSupernodal}) {
    for (CholeskyOrdering ordering :
         {CholeskyOrdering::kAuto, CholeskyOrdering::kAmd, CholeskyOrdering::kMetis, CholeskyOrdering::kNesdis}) {
      for (MarginalMethod marginals : {MarginalMethod::kTakahashi, MarginalMethod::kSparseSolves}) {
        std::mt19937 rng(4);
        const auto pairs = ring_with_chords(blocks);
        const RandomSystem s = random_system(blocks, pairs, &rng);
        SparseCholesky solver(SolverOptions{method, ordering});
        ASSERT_NO_FATAL_FAILURE(factor_block_aligned(&solver, s));
        std::vector<Eigen::Matrix3d> inv;
        ASSERT_TRUE(solver.inverse_diagonal_blocks(&inv, marginals).ok());
        ASSERT_EQ(inv.size(), static_cast<std::size_t>(blocks));
        const Eigen::MatrixXd reference = s.dense.ldlt().solve(Eigen::MatrixXd::Identity(3 * blocks, 3 * blocks));
        for (int a = 0; a < blocks; ++a)
          EXPECT_LT((inv[a] - reference.block<3, 3>(3 * a, 3 * a)).cwiseAbs().maxCoeff(), 1e-12) << "block " << a;
        // The factor is still usable afterwards (the blocks used a copy).
        Eigen::VectorXd x;
        EXPECT_TRUE(solver.solve(Eigen::VectorXd::Ones(3 * blocks), &x).ok());
        EXPECT_LT((s.dense * x - Eigen::VectorXd::Ones(3 * blocks)).norm(), 1e-9);
      }
    }
  }
}

// The diagonal blocks of A^-1 B A^-1 (the map's sandwich covariance) by the derivative of
// the Takahashi recurrence, against the dense product; B of low rank on part of A's
// pattern (as the claims' B is) and B indefinite on all of it.
TEST(SparseCholesky, SandwichDiagonalBlocksMatchTheDenseProduct) {
  const int blocks = 30;
  for (CholeskyMethod method : {CholeskyMethod::kSimplicial, CholeskyMethod::kSupernodal}) {
    for (CholeskyOrdering ordering : {CholeskyOrdering::kAmd, CholeskyOrdering::kMetis, CholeskyOrdering::kNesdis}) {
      std::mt19937 rng(11);
      std::normal_distribution<double> unit(0.0, 1.0);
      const auto pairs = ring_with_chords(blocks);
      const RandomSystem a = random_system(blocks, pairs, &rng);
      SparseCholesky solver(SolverOptions{method, ordering});
      ASSERT_NO_FATAL_FAILURE(factor_block_aligned(&solver, a));
      const Eigen::MatrixXd a_inv = a.dense.ldlt().solve(Eigen::MatrixXd::Identity(3 * blocks, 3 * blocks));
      // Low rank: g g^T for a few pairs of the pattern (a direction on each end of a link).
      SymmetricBlockMatrix low(blocks, pairs);
      Eigen::MatrixXd low_dense = Eigen::MatrixXd::Zero(3 * blocks, 3 * blocks);
      for (std::size_t p = 0; p < pairs.size(); p += 4) {
        const auto [i, j] = pairs[p];
        Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * blocks);
        const Eigen::Vector3d gi(unit(rng), unit(rng), unit(rng)), gj(unit(rng), unit(rng), unit(rng));
        g.segment<3>(3 * i) = gi, g.segment<3>(3 * j) = gj;
        low_dense += g * g.transpose();
        low.add_diagonal(i, gi * gi.transpose());
        low.add_diagonal(j, gj * gj.transpose());
        low.add_off_diagonal(low.find_slot(i, j), i, gi * gj.transpose());
      }
      // Indefinite: random symmetric blocks everywhere on the pattern.
      SymmetricBlockMatrix mixed(blocks, pairs);
      Eigen::MatrixXd mixed_dense = Eigen::MatrixXd::Zero(3 * blocks, 3 * blocks);
      for (int i = 0; i < blocks; ++i) {
        Eigen::Matrix3d m;
        for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = unit(rng);
        m = 0.5 * (m + m.transpose()).eval();
        mixed.add_diagonal(i, m);
        mixed_dense.block<3, 3>(3 * i, 3 * i) += m;
      }
      for (const auto& [i, j] : pairs) {
        if (i == 2 && j == 3) continue;  // the duplicate: one block
        Eigen::Matrix3d m;
        for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = unit(rng);
        mixed.add_off_diagonal(mixed.find_slot(i, j), i, m);
        mixed_dense.block<3, 3>(3 * i, 3 * j) += m;
        mixed_dense.block<3, 3>(3 * j, 3 * i) += m.transpose();
      }
      for (const auto* b : {&low, &mixed}) {
        const Eigen::MatrixXd reference = a_inv * (b == &low ? low_dense : mixed_dense) * a_inv;
        std::vector<Eigen::Matrix3d> out;
        ASSERT_TRUE(solver.sandwich_diagonal_blocks(*b, &out).ok());
        ASSERT_EQ(out.size(), static_cast<std::size_t>(blocks));
        const double scale = reference.cwiseAbs().maxCoeff();
        ASSERT_GT(scale, 1e-6);
        for (int k = 0; k < blocks; ++k)
          EXPECT_LT((out[static_cast<std::size_t>(k)] - reference.block<3, 3>(3 * k, 3 * k)).cwiseAbs().maxCoeff(),
                    1e-12 * scale)
              << "block " << k << " " << to_string(method) << " " << to_string(ordering);
      }
      // The factor still solves after them; used up (keep_factor false), the same blocks and no more solves.
      Eigen::VectorXd x;
      EXPECT_TRUE(solver.solve(Eigen::VectorXd::Ones(3 * blocks), &x).ok());
      std::vector<Eigen::Matrix3d> kept, used;
      ASSERT_TRUE(solver.sandwich_diagonal_blocks(mixed, &kept).ok());
      ASSERT_TRUE(solver.sandwich_diagonal_blocks(mixed, &used, /*keep_factor=*/false).ok());
      ASSERT_EQ(used.size(), kept.size());
      for (std::size_t k = 0; k < kept.size(); ++k) EXPECT_EQ(used[k], kept[k]) << "block " << k;
      EXPECT_FALSE(solver.solve(Eigen::VectorXd::Ones(3 * blocks), &x).ok());
      EXPECT_FALSE(solver.sandwich_diagonal_blocks(mixed, &used).ok());
    }
  }
}

TEST(SparseCholesky, SandwichRejectsAMatrixOutsideTheFactorsPatternOrSize) {
  std::mt19937 rng(3);
  const std::vector<std::pair<int, int>> chain{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}};
  const RandomSystem a = random_system(6, chain, &rng);
  SparseCholesky solver(SolverOptions{CholeskyMethod::kSimplicial, CholeskyOrdering::kAmd});
  std::vector<Eigen::Matrix3d> out;
  EXPECT_FALSE(solver.sandwich_diagonal_blocks(a.sparse, &out).ok());  // no factor yet
  ASSERT_TRUE(solver.analyze(a.sparse).ok());
  ASSERT_TRUE(solver.factorize(a.sparse).ok());
  SymmetricBlockMatrix far(6, {{0, 5}});  // a chain's factor has no fill between its ends
  far.add_off_diagonal(far.find_slot(0, 5), 0, Eigen::Matrix3d::Identity());
  EXPECT_FALSE(solver.sandwich_diagonal_blocks(far, &out).ok());
  EXPECT_FALSE(solver.sandwich_diagonal_blocks(SymmetricBlockMatrix(5, {}), &out).ok());
  EXPECT_TRUE(solver.sandwich_diagonal_blocks(SymmetricBlockMatrix(6, {}), &out).ok());  // B = 0
  ASSERT_EQ(out.size(), 6u);
  for (const auto& m : out) EXPECT_TRUE(m.isZero(0.0));
}

TEST(Takahashi, DiagonalBlocksOfAHandBuiltFactorMatchTheDenseInverse) {
  // A full (hence chordal) lower block-triangular factor of 6 blocks, and an arrow one.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (bool arrow : {false, true}) {
    const int nb = 6;
    BlockFactor f;
    f.columns.resize(nb);
    Eigen::MatrixXd l = Eigen::MatrixXd::Zero(3 * nb, 3 * nb);
    for (int j = 0; j < nb; ++j) {
      Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c <= r; ++c) d(r, c) = r == c ? 1.5 + u(rng) * 0.5 : u(rng);
      f.columns[j].diagonal = d;
      l.block<3, 3>(3 * j, 3 * j) = d;
      for (int i = j + 1; i < nb; ++i) {
        if (arrow && i != nb - 1) continue;
        Eigen::Matrix3d b;
        for (int k = 0; k < 9; ++k) b(k / 3, k % 3) = u(rng);
        f.columns[j].rows.push_back(i);
        f.columns[j].blocks.push_back(b);
        l.block<3, 3>(3 * i, 3 * j) = b;
      }
    }
    const Eigen::MatrixXd a = l * l.transpose();
    const Eigen::MatrixXd inv = a.ldlt().solve(Eigen::MatrixXd::Identity(3 * nb, 3 * nb));
    const std::vector<Eigen::Matrix3d> diag = takahashi_diagonal_blocks(f);
    ASSERT_EQ(diag.size(), static_cast<std::size_t>(nb));
    for (int j = 0; j < nb; ++j) {
      const Eigen::Matrix3d reference = inv.block<3, 3>(3 * j, 3 * j);
      EXPECT_LT((diag[j] - reference).norm(), 1e-10 * reference.norm()) << j;
    }
  }
}

TEST(SparseCholesky, IndefiniteMatrixIsReportedWithItsColumn) {
  SymmetricBlockMatrix m(2, {{0, 1}});
  m.add_diagonal(0, Eigen::Matrix3d::Identity());
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(1, 1) = -1.0;  // column 4 of the matrix
  m.add_diagonal(1, d);
  SparseCholesky solver;
  ASSERT_TRUE(solver.analyze(m).ok());
  const FactorReport report = solver.factorize(m);
  EXPECT_EQ(report.status, FactorStatus::kNotPositiveDefinite);
  EXPECT_FALSE(report.message.empty());
  EXPECT_EQ(report.failed_column, 4);
  Eigen::VectorXd x;
  EXPECT_EQ(solver.solve(Eigen::VectorXd::Ones(6), &x).status, FactorStatus::kFailed);
}

TEST(SparseCholesky, FactorizeBeforeAnalyzeFails) {
  SymmetricBlockMatrix m(1, {});
  m.add_diagonal(0, Eigen::Matrix3d::Identity());
  SparseCholesky solver;
  EXPECT_EQ(solver.factorize(m).status, FactorStatus::kFailed);
}

}  // namespace
}  // namespace umbra::optimization

namespace umbra::optimization {
namespace {

// The same system assembled with its blocks renumbered in elimination order and
// factorised as it is gives the solution and inverse blocks of analyze() on the original.
TEST(SparseCholesky, MatrixAssembledInEliminationOrderSolvesTheSameSystem) {
  std::mt19937 rng(5);
  const int blocks = 60;
  const auto pairs = ring_with_chords(blocks);
  const RandomSystem s = random_system(blocks, pairs, &rng);
  SparseCholesky permuting;
  ASSERT_TRUE(permuting.analyze(s.sparse).ok());
  ASSERT_TRUE(permuting.factorize(s.sparse).ok());
  SparseCholesky ordered;
  std::vector<int> order;
  ASSERT_TRUE(ordered.block_ordering(s.sparse, &order).ok());
  ASSERT_EQ(order.size(), static_cast<std::size_t>(blocks));
  std::vector<int> position(blocks, -1);
  for (int k = 0; k < blocks; ++k) position[order[k]] = k;
  for (int p : position) ASSERT_GE(p, 0) << "not a permutation";
  EXPECT_FALSE(order == [&] {  // a ring with chords is not left in natural order
    std::vector<int> natural(blocks);
    for (int k = 0; k < blocks; ++k) natural[k] = k;
    return natural;
  }());
  std::vector<std::pair<int, int>> renumbered;
  for (const auto& [a, b] : pairs) renumbered.emplace_back(position[a], position[b]);
  SymmetricBlockMatrix m(blocks, renumbered);
  const Eigen::MatrixXd dense = s.sparse.to_dense();
  for (int a = 0; a < blocks; ++a) m.add_diagonal(position[a], dense.block<3, 3>(3 * a, 3 * a));
  std::set<std::pair<int, int>> linked;  // each pair once (ring_with_chords repeats one)
  for (const auto& [a, b] : pairs) linked.emplace(std::min(a, b), std::max(a, b));
  for (const auto& [a, b] : linked)
    m.add_off_diagonal(m.find_slot(position[a], position[b]), position[a], dense.block<3, 3>(3 * a, 3 * b));
  ASSERT_TRUE(ordered.analyze_in_given_order(m).ok());
  ASSERT_TRUE(ordered.factorize(m).ok());
  EXPECT_TRUE(ordered.stats().block_aligned);
  EXPECT_DOUBLE_EQ(ordered.stats().factor_nonzeros, permuting.stats().factor_nonzeros);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(3 * blocks);
  Eigen::VectorXd pb(3 * blocks), x, px;
  for (int a = 0; a < blocks; ++a) pb.segment<3>(3 * position[a]) = b.segment<3>(3 * a);
  ASSERT_TRUE(permuting.solve(b, &x).ok());
  ASSERT_TRUE(ordered.solve(pb, &px).ok());
  std::vector<Eigen::Matrix3d> inv, pinv;
  ASSERT_TRUE(permuting.inverse_diagonal_blocks(&inv).ok());
  ASSERT_TRUE(ordered.inverse_diagonal_blocks(&pinv).ok());
  for (int a = 0; a < blocks; ++a) {
    EXPECT_LT((px.segment<3>(3 * position[a]) - x.segment<3>(3 * a)).norm(), 1e-12 * x.norm()) << a;
    EXPECT_LT((pinv[position[a]] - inv[a]).cwiseAbs().maxCoeff(), 1e-12 * inv[a].cwiseAbs().maxCoeff()) << a;
  }
}

TEST(SolverOptionNames, RoundTripAndRejectUnknownNames) {
  for (CholeskyMethod m : {CholeskyMethod::kAuto, CholeskyMethod::kSimplicial, CholeskyMethod::kSupernodal}) {
    CholeskyMethod parsed = m == CholeskyMethod::kAuto ? CholeskyMethod::kSimplicial : CholeskyMethod::kAuto;
    EXPECT_TRUE(parse_cholesky_method(to_string(m), &parsed)) << to_string(m);
    EXPECT_EQ(parsed, m);
  }
  for (CholeskyOrdering o :
       {CholeskyOrdering::kAuto, CholeskyOrdering::kAmd, CholeskyOrdering::kMetis, CholeskyOrdering::kNesdis}) {
    CholeskyOrdering parsed = o == CholeskyOrdering::kAuto ? CholeskyOrdering::kAmd : CholeskyOrdering::kAuto;
    EXPECT_TRUE(parse_cholesky_ordering(to_string(o), &parsed)) << to_string(o);
    EXPECT_EQ(parsed, o);
  }
  CholeskyMethod method = CholeskyMethod::kSupernodal;
  EXPECT_FALSE(parse_cholesky_method("Simplicial", &method));
  EXPECT_EQ(method, CholeskyMethod::kSupernodal);
  CholeskyOrdering ordering = CholeskyOrdering::kMetis;
  EXPECT_FALSE(parse_cholesky_ordering("colamd", &ordering));
  EXPECT_EQ(ordering, CholeskyOrdering::kMetis);
}

}  // namespace
}  // namespace umbra::optimization
