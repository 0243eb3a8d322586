// CHOLMOD solves of the map optimisation's normal equations (Yang et al. 2011,
// section 3.4, V = (G^T C^-1 G)^-1 G^T C^-1 D; Lu & Milios 1997).
#include "optimization/sparse_solver.hpp"

#include <cholmod.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "optimization/marginals.hpp"

namespace umbra::optimization {
namespace {

constexpr int kB = SymmetricBlockMatrix::kBlock;

int cholmod_supernodal(CholeskyMethod method) {
  switch (method) {
    case CholeskyMethod::kSimplicial:
      return CHOLMOD_SIMPLICIAL;
    case CholeskyMethod::kSupernodal:
      return CHOLMOD_SUPERNODAL;
    case CholeskyMethod::kAuto:
      break;
  }
  return CHOLMOD_AUTO;
}

/// Owns one cholmod_common: cholmod_start on construction, cholmod_finish on
/// destruction. CHOLMOD never prints (print = 0, no error handler).
class CholmodCommon {
 public:
  explicit CholmodCommon(CholeskyMethod method) {
    cholmod_start(&common_);
    common_.print = 0;
    common_.error_handler = nullptr;
    common_.final_ll = 1;  // leave L L^T, so that inverse blocks come from L alone
    common_.supernodal = cholmod_supernodal(method);
  }
  ~CholmodCommon() { cholmod_finish(&common_); }
  CholmodCommon(const CholmodCommon&) = delete;
  CholmodCommon& operator=(const CholmodCommon&) = delete;
  cholmod_common* get() { return &common_; }

 private:
  cholmod_common common_{};
};

FactorReport failure(const char* what, int status) {
  return {FactorStatus::kFailed, std::string("CHOLMOD ") + what + " failed (status " + std::to_string(status) + ")",
          -1};
}

struct DenseDeleter {
  cholmod_common* common;
  void operator()(cholmod_dense* d) const { cholmod_free_dense(&d, common); }
};
using DensePtr = std::unique_ptr<cholmod_dense, DenseDeleter>;

struct SparseDeleter {
  cholmod_common* common;
  void operator()(cholmod_sparse* s) const { cholmod_free_sparse(&s, common); }
};
using SparsePtr = std::unique_ptr<cholmod_sparse, SparseDeleter>;

struct FactorDeleter {
  cholmod_common* common;
  void operator()(cholmod_factor* f) const { cholmod_free_factor(&f, common); }
};
using FactorPtr = std::unique_ptr<cholmod_factor, FactorDeleter>;

/// Solution and workspaces that cholmod_solve2 (re)allocates through its handles.
struct SolveWorkspace {
  explicit SolveWorkspace(cholmod_common* c) : common(c) {}
  cholmod_common* common;
  cholmod_dense* x = nullptr;
  cholmod_sparse* x_set = nullptr;
  cholmod_dense* y = nullptr;
  cholmod_dense* e = nullptr;
  SolveWorkspace(const SolveWorkspace&) = delete;
  SolveWorkspace& operator=(const SolveWorkspace&) = delete;
  ~SolveWorkspace() {
    cholmod_free_dense(&x, common);
    cholmod_free_sparse(&x_set, common);
    cholmod_free_dense(&y, common);
    cholmod_free_dense(&e, common);
  }
};

/// Sets the ordering methods cholmod_analyze tries, restoring the previous ones on scope exit.
class OrderingScope {
 public:
  OrderingScope(cholmod_common* c, int ordering) : c_(c), nmethods_(c->nmethods), ordering_(c->method[0].ordering) {
    if (ordering >= 0) c_->nmethods = 1, c_->method[0].ordering = ordering;
  }
  ~OrderingScope() { c_->nmethods = nmethods_, c_->method[0].ordering = ordering_; }
  OrderingScope(const OrderingScope&) = delete;
  OrderingScope& operator=(const OrderingScope&) = delete;

 private:
  cholmod_common* c_;
  int nmethods_, ordering_;
};

int cholmod_ordering(CholeskyOrdering ordering) {
  switch (ordering) {
    case CholeskyOrdering::kAmd:
      return CHOLMOD_AMD;
    case CholeskyOrdering::kMetis:
      return CHOLMOD_METIS;
    case CholeskyOrdering::kNesdis:
      return CHOLMOD_NESDIS;
    case CholeskyOrdering::kAuto:
      break;
  }
  return -1;  // CHOLMOD's default strategy
}

/// The pattern of the block matrix (one entry per 3x3 block, upper triangle): column 3b
/// of the scalar matrix holds rows 3a, 3a+1, 3a+2 of every block row a above, then 3b.
SparsePtr block_pattern(const SymmetricBlockMatrix& m, cholmod_common* c) {
  const int nb = m.num_blocks();
  const auto& starts = m.column_starts();
  const auto& rows = m.row_indices();
  std::size_t nnz = 0;
  for (int b = 0; b < nb; ++b) nnz += static_cast<std::size_t>((starts[kB * b + 1] - starts[kB * b] - 1) / kB + 1);
  SparsePtr s(cholmod_allocate_sparse(static_cast<std::size_t>(nb), static_cast<std::size_t>(nb), nnz, 1, 1, 1,
                                      CHOLMOD_PATTERN, c),
              {c});
  if (!s) return s;
  auto* p = static_cast<int*>(s->p);
  auto* i = static_cast<int*>(s->i);
  int q = 0;
  for (int b = 0; b < nb; ++b) {
    p[b] = q;
    for (int k = starts[kB * b]; k < starts[kB * b + 1]; ++k)
      if (rows[k] % kB == 0) i[q++] = rows[k] / kB;
  }
  p[nb] = q;
  return s;
}

/// True when every pose's three variables are consecutive and in order in the ordering.
bool is_block_aligned(const cholmod_factor* l) {
  const int* perm = static_cast<const int*>(l->Perm);
  if (!perm) return true;
  for (std::size_t k = 0; k < l->n; k += kB) {
    if (perm[k] % kB != 0) return false;
    for (int c = 1; c < kB; ++c)
      if (perm[k + static_cast<std::size_t>(c)] != perm[k] + c) return false;
  }
  return true;
}

/// The block columns of a simplicial L L^T factor with a block-aligned ordering.
BlockFactor extract_blocks(const cholmod_factor* l) {
  const int nb = static_cast<int>(l->n) / kB;
  const int* p = static_cast<const int*>(l->p);
  const int* nz = static_cast<const int*>(l->nz);
  const int* row = static_cast<const int*>(l->i);
  const double* x = static_cast<const double*>(l->x);
  BlockFactor f;
  f.columns.resize(static_cast<std::size_t>(nb));
  std::vector<int> slot(static_cast<std::size_t>(nb), -1);
  for (int b = 0; b < nb; ++b) {
    BlockFactor::Column& column = f.columns[static_cast<std::size_t>(b)];
    column.diagonal.setZero();
    std::vector<std::pair<int, Eigen::Matrix3d>> entries;
    for (int cc = 0; cc < kB; ++cc) {
      const int col = kB * b + cc;
      for (int q = p[col]; q < p[col] + nz[col]; ++q) {
        const int r = row[q] / kB, rr = row[q] % kB;
        if (r == b) {
          column.diagonal(rr, cc) = x[q];
          continue;
        }
        int& s = slot[static_cast<std::size_t>(r)];
        if (s < 0) s = static_cast<int>(entries.size()), entries.emplace_back(r, Eigen::Matrix3d::Zero());
        entries[static_cast<std::size_t>(s)].second(rr, cc) = x[q];
      }
    }
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& c) { return a.first < c.first; });
    for (const auto& [r, block] : entries) {
      column.rows.push_back(r);
      column.blocks.push_back(block);
      slot[static_cast<std::size_t>(r)] = -1;
    }
  }
  return f;
}

// The original block of the factor's k-th block column (`perm`: CHOLMOD's permutation of
// the variables, nullptr for the natural order; block-aligned).
int original_block(const int* perm, std::size_t k) { return perm ? perm[kB * k] / kB : static_cast<int>(k); }

// Blocks in the factor's order back into the original one.
void unpermute_blocks(const std::vector<Eigen::Matrix3d>& permuted, const int* perm,
                      std::vector<Eigen::Matrix3d>* blocks) {
  blocks->assign(permuted.size(), Eigen::Matrix3d::Zero());
  for (std::size_t k = 0; k < permuted.size(); ++k)
    (*blocks)[static_cast<std::size_t>(original_block(perm, k))] = permuted[k];
}

}  // namespace

const char* to_string(CholeskyMethod method) {
  switch (method) {
    case CholeskyMethod::kSimplicial:
      return "simplicial";
    case CholeskyMethod::kSupernodal:
      return "supernodal";
    case CholeskyMethod::kAuto:
      break;
  }
  return "auto";
}

const char* to_string(CholeskyOrdering ordering) {
  switch (ordering) {
    case CholeskyOrdering::kAmd:
      return "amd";
    case CholeskyOrdering::kMetis:
      return "metis";
    case CholeskyOrdering::kNesdis:
      return "nesdis";
    case CholeskyOrdering::kAuto:
      break;
  }
  return "auto";
}

bool parse_cholesky_method(const std::string& text, CholeskyMethod* out) {
  for (CholeskyMethod m : {CholeskyMethod::kAuto, CholeskyMethod::kSimplicial, CholeskyMethod::kSupernodal})
    if (text == to_string(m)) return *out = m, true;
  return false;
}

bool parse_cholesky_ordering(const std::string& text, CholeskyOrdering* out) {
  for (CholeskyOrdering o :
       {CholeskyOrdering::kAuto, CholeskyOrdering::kAmd, CholeskyOrdering::kMetis, CholeskyOrdering::kNesdis})
    if (text == to_string(o)) return *out = o, true;
  return false;
}

struct SparseCholesky::Impl {
  explicit Impl(const SolverOptions& o)
      : common(o.method), options(o), matrix(nullptr, {common.get()}), factor(nullptr, {common.get()}) {}
  // Declared first: destroyed last, after the objects it allocated.
  mutable CholmodCommon common;
  SolverOptions options;
  SparsePtr matrix;
  FactorPtr factor;
  bool factorized = false;
  SolverStats stats;

  cholmod_common* c() const { return common.get(); }
  FactorReport order_blocks(const SymmetricBlockMatrix& m, std::vector<int>* perm);
  FactorReport solve_blocks(cholmod_factor* simplicial, std::vector<Eigen::Matrix3d>* blocks) const;
};

SparseCholesky::SparseCholesky(const SolverOptions& options) : impl_(std::make_unique<Impl>(options)) {}
SparseCholesky::~SparseCholesky() = default;

FactorReport SparseCholesky::Impl::order_blocks(const SymmetricBlockMatrix& m, std::vector<int>* perm) {
  SparsePtr pattern = block_pattern(m, c());
  if (!pattern) return failure("allocate_sparse", c()->status);
  FactorPtr symbolic(nullptr, {c()});
  {
    const OrderingScope scope(c(), cholmod_ordering(options.ordering));
    symbolic.reset(cholmod_analyze(pattern.get(), c()));
  }
  if (!symbolic || c()->status < CHOLMOD_OK) return failure("analyze (block ordering)", c()->status);
  const int* block_perm = static_cast<const int*>(symbolic->Perm);
  perm->resize(static_cast<std::size_t>(m.dimension()));
  for (int k = 0; k < m.num_blocks(); ++k)
    for (int cc = 0; cc < kB; ++cc) (*perm)[static_cast<std::size_t>(kB * k + cc)] = kB * block_perm[k] + cc;
  return {};
}

FactorReport SparseCholesky::block_ordering(const SymmetricBlockMatrix& m, std::vector<int>* order) {
  // The ordering of analyze() itself, as CHOLMOD finally uses it (postordered), so that
  // the matrix assembled in this order is factorised exactly as analyze() + factorize()
  // would factorise the original.
  if (FactorReport r = analyze(m); !r.ok()) return r;
  Impl& s = *impl_;
  std::vector<int> perm;
  if (s.stats.block_aligned && s.factor->Perm) {
    const int* p = static_cast<const int*>(s.factor->Perm);
    perm.assign(p, p + m.dimension());
  } else if (FactorReport r = s.order_blocks(m, &perm); !r.ok()) {
    return r;
  }
  s.factor.reset();
  s.matrix.reset();
  order->resize(static_cast<std::size_t>(m.num_blocks()));
  for (std::size_t k = 0; k < order->size(); ++k) (*order)[k] = perm[kB * k] / kB;
  return {};
}

FactorReport SparseCholesky::analyze(const SymmetricBlockMatrix& m) { return analyze_with(m, false); }

FactorReport SparseCholesky::analyze_in_given_order(const SymmetricBlockMatrix& m) { return analyze_with(m, true); }

FactorReport SparseCholesky::analyze_with(const SymmetricBlockMatrix& m, bool natural) {
  Impl& s = *impl_;
  const auto start = std::chrono::steady_clock::now();
  const auto n = static_cast<std::size_t>(m.dimension());
  const std::size_t nnz = m.row_indices().size();
  s.factor.reset();
  s.factorized = false;
  s.matrix.reset(cholmod_allocate_sparse(n, n, nnz, 1, 1, 1, CHOLMOD_REAL, s.c()));
  if (!s.matrix) return failure("allocate_sparse", s.c()->status);
  std::copy(m.column_starts().begin(), m.column_starts().end(), static_cast<int*>(s.matrix->p));
  std::copy(m.row_indices().begin(), m.row_indices().end(), static_cast<int*>(s.matrix->i));
  std::fill_n(static_cast<double*>(s.matrix->x), nnz, 0.0);
  std::vector<int> perm;
  if (!natural)
    if (FactorReport r = s.order_blocks(m, &perm); !r.ok()) return r;
  {
    const OrderingScope scope(s.c(), natural ? CHOLMOD_NATURAL : CHOLMOD_GIVEN);
    s.factor.reset(cholmod_analyze_p(s.matrix.get(), natural ? nullptr : perm.data(), nullptr, 0, s.c()));
  }
  if (!s.factor || s.c()->status < CHOLMOD_OK) return failure("analyze", s.c()->status);
  s.stats.dimension = m.dimension();
  s.stats.matrix_nonzeros = static_cast<long>(nnz);
  s.stats.factor_nonzeros = s.c()->lnz;
  s.stats.factor_flops = s.c()->fl;
  s.stats.supernodal = s.factor->is_super != 0;
  s.stats.block_aligned = is_block_aligned(s.factor.get());
  s.stats.analyze_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {};
}

bool SparseCholesky::analysed_pattern_equals(const SymmetricBlockMatrix& m) const {
  const Impl& s = *impl_;
  if (!s.factor || !s.matrix || s.matrix->ncol != static_cast<std::size_t>(m.dimension()) ||
      s.matrix->nzmax != m.row_indices().size())
    return false;
  const int* p = static_cast<const int*>(s.matrix->p);
  const int* i = static_cast<const int*>(s.matrix->i);
  return std::equal(m.column_starts().begin(), m.column_starts().end(), p) &&
         std::equal(m.row_indices().begin(), m.row_indices().end(), i);
}

FactorReport SparseCholesky::factorize(const SymmetricBlockMatrix& m) {
  Impl& s = *impl_;
  s.factorized = false;
  if (!s.factor) return {FactorStatus::kFailed, "factorize() before analyze()", -1};
  if (m.values().size() != s.matrix->nzmax) return {FactorStatus::kFailed, "pattern differs from the analysed one", -1};
  std::copy(m.values().begin(), m.values().end(), static_cast<double*>(s.matrix->x));
  const int ok = cholmod_factorize(s.matrix.get(), s.factor.get(), s.c());
  const int status = s.c()->status;
  if (!ok || status < CHOLMOD_OK) return failure("factorize", status);
  if (status == CHOLMOD_NOT_POSDEF || s.factor->minor < s.factor->n) {
    const auto minor = s.factor->minor;
    const int* perm = static_cast<const int*>(s.factor->Perm);
    const int column = perm ? perm[minor] : static_cast<int>(minor);
    return {FactorStatus::kNotPositiveDefinite,
            "normal matrix is not positive definite (pivot " + std::to_string(minor) + " of " +
                std::to_string(s.factor->n) + ")",
            column};
  }
  s.factorized = true;
  return {};
}

FactorReport SparseCholesky::solve(const Eigen::VectorXd& b, Eigen::VectorXd* x) const {
  const Impl& s = *impl_;
  if (!s.factorized) return {FactorStatus::kFailed, "solve() without a valid factorisation", -1};
  const auto n = static_cast<std::size_t>(b.size());
  if (n != s.factor->n) return {FactorStatus::kFailed, "right-hand side has the wrong size", -1};
  DensePtr rhs(cholmod_allocate_dense(n, 1, n, CHOLMOD_REAL, s.c()), {s.c()});
  if (!rhs) return failure("allocate_dense", s.c()->status);
  std::copy(b.data(), b.data() + b.size(), static_cast<double*>(rhs->x));
  DensePtr sol(cholmod_solve(CHOLMOD_A, s.factor.get(), rhs.get(), s.c()), {s.c()});
  if (!sol || s.c()->status < CHOLMOD_OK) return failure("solve", s.c()->status);
  *x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(sol->x), b.size());
  return {};
}

FactorReport SparseCholesky::inverse_diagonal_blocks(std::vector<Eigen::Matrix3d>* blocks,
                                                     MarginalMethod method) const {
  const Impl& s = *impl_;
  if (!s.factorized) return {FactorStatus::kFailed, "inverse_diagonal_blocks() without a valid factorisation", -1};
  // Both methods read a simplicial L L^T: convert a copy, keep the factor as it is.
  FactorPtr copy(cholmod_copy_factor(s.factor.get(), s.c()), {s.c()});
  if (!copy) return failure("copy_factor", s.c()->status);
  if (!cholmod_change_factor(CHOLMOD_REAL, 1, 0, 1, 1, copy.get(), s.c()))
    return failure("change_factor", s.c()->status);
  if (method == MarginalMethod::kSparseSolves || !s.stats.block_aligned) return s.solve_blocks(copy.get(), blocks);
  unpermute_blocks(takahashi_diagonal_blocks(extract_blocks(copy.get())), static_cast<const int*>(copy->Perm), blocks);
  return {};
}

namespace {

/// `b` in the factor's (elimination) order and pattern, as takahashi_sandwich_diagonal_blocks
/// takes it; false when an entry of `b` is outside L's pattern.
bool permuted_like(const SymmetricBlockMatrix& b, const BlockFactor& l, const int* perm, BlockFactor* out) {
  const int nb = b.num_blocks();
  std::vector<int> position(static_cast<std::size_t>(nb));
  for (int k = 0; k < nb; ++k) position[static_cast<std::size_t>(original_block(perm, static_cast<std::size_t>(k)))] = k;
  out->columns.resize(l.columns.size());
  for (std::size_t j = 0; j < l.columns.size(); ++j) {
    out->columns[j].diagonal.setZero();
    out->columns[j].rows = l.columns[j].rows;
    out->columns[j].blocks.assign(l.columns[j].rows.size(), Eigen::Matrix3d::Zero());
  }
  const std::vector<int>& starts = b.column_starts();
  for (int col = 0; col < b.dimension(); ++col) {
    const int pc = position[static_cast<std::size_t>(col / kB)], cc = col % kB;
    for (int q = starts[static_cast<std::size_t>(col)]; q < starts[static_cast<std::size_t>(col) + 1]; ++q) {
      const int row = b.row_indices()[static_cast<std::size_t>(q)];
      const double v = b.values()[static_cast<std::size_t>(q)];
      const int pr = position[static_cast<std::size_t>(row / kB)], rr = row % kB;
      if (pr == pc) {  // the upper triangle of a diagonal block: both halves
        out->columns[static_cast<std::size_t>(pc)].diagonal(rr, cc) = v;
        out->columns[static_cast<std::size_t>(pc)].diagonal(cc, rr) = v;
        continue;
      }
      const int lo = std::min(pr, pc), hi = std::max(pr, pc);
      BlockFactor::Column& column = out->columns[static_cast<std::size_t>(lo)];
      const auto it = std::lower_bound(column.rows.begin(), column.rows.end(), hi);
      if (it == column.rows.end() || *it != hi) return false;
      Eigen::Matrix3d& block = column.blocks[static_cast<std::size_t>(it - column.rows.begin())];
      if (pr > pc)
        block(rr, cc) = v;  // block (pr, pc) is B_{row block, col block}
      else
        block(cc, rr) = v;  // block (pc, pr) is its transpose
    }
  }
  return true;
}

}  // namespace

FactorReport SparseCholesky::sandwich_diagonal_blocks(SymmetricBlockMatrix b, std::vector<Eigen::Matrix3d>* blocks,
                                                      bool keep_factor) {
  Impl& s = *impl_;
  if (!s.factorized) return {FactorStatus::kFailed, "sandwich_diagonal_blocks() without a valid factorisation", -1};
  if (!s.stats.block_aligned) return {FactorStatus::kFailed, "sandwich_diagonal_blocks() needs a block-aligned ordering", -1};
  if (static_cast<std::size_t>(b.dimension()) != s.factor->n)
    return {FactorStatus::kFailed, "sandwich_diagonal_blocks(): B has the wrong size", -1};
  // The recurrence reads a simplicial L L^T: a converted copy, or the factor itself when
  // it need not stay (its memory is then gone before the recurrence's own is allocated).
  FactorPtr copy(keep_factor ? cholmod_copy_factor(s.factor.get(), s.c()) : s.factor.release(), {s.c()});
  if (!keep_factor) s.factorized = false, s.matrix.reset();  // A's values go too: analyze() again
  if (!copy) return failure("copy_factor", s.c()->status);
  if (!cholmod_change_factor(CHOLMOD_REAL, 1, 0, 1, 1, copy.get(), s.c()))
    return failure("change_factor", s.c()->status);
  const BlockFactor l = extract_blocks(copy.get());
  std::vector<int> order;  // the copy goes before the recurrence's own storage is allocated
  if (copy->Perm) order.assign(static_cast<const int*>(copy->Perm), static_cast<const int*>(copy->Perm) + copy->n);
  copy.reset();
  const int* perm = order.empty() ? nullptr : order.data();
  BlockFactor d;
  if (!permuted_like(b, l, perm, &d))
    return {FactorStatus::kFailed, "sandwich_diagonal_blocks(): B has entries outside the factor's pattern", -1};
  { const SymmetricBlockMatrix gone = std::move(b); }  // B is in `d` now
  const std::vector<Eigen::Matrix3d> permuted = takahashi_sandwich_diagonal_blocks(l, &d);
  if (permuted.size() != l.columns.size())
    return {FactorStatus::kFailed, "sandwich_diagonal_blocks(): the factor's pattern is not chordal", -1};
  unpermute_blocks(permuted, perm, blocks);
  return {};
}

FactorReport SparseCholesky::Impl::solve_blocks(cholmod_factor* l, std::vector<Eigen::Matrix3d>* blocks) const {
  const auto n = l->n;
  const int dim = static_cast<int>(n);
  std::vector<int> iperm(n);
  const int* perm = static_cast<const int*>(l->Perm);
  for (int k = 0; k < dim; ++k) iperm[static_cast<std::size_t>(perm ? perm[k] : k)] = k;

  DensePtr rhs(cholmod_zeros(n, 1, CHOLMOD_REAL, c()), {c()});
  SparsePtr rhs_set(cholmod_allocate_sparse(n, 1, 1, 1, 1, 0, CHOLMOD_PATTERN, c()), {c()});
  if (!rhs || !rhs_set) return failure("allocate", c()->status);
  SolveWorkspace work(c());
  auto* b = static_cast<double*>(rhs->x);
  static_cast<int*>(rhs_set->p)[0] = 0;
  static_cast<int*>(rhs_set->p)[1] = 1;

  Eigen::Matrix<double, Eigen::Dynamic, 3> columns = Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(dim, 3);
  std::vector<char> touched_flag(n, 0);
  std::vector<int> touched;
  blocks->assign(n / kB, Eigen::Matrix3d::Zero());
  for (int block = 0; block < dim / kB; ++block) {
    touched.clear();
    for (int col = 0; col < kB; ++col) {
      const int k = iperm[static_cast<std::size_t>(kB * block + col)];  // the row of P e_j
      b[k] = 1.0;
      static_cast<int*>(rhs_set->i)[0] = k;
      const int ok =
          cholmod_solve2(CHOLMOD_L, l, rhs.get(), rhs_set.get(), &work.x, &work.x_set, &work.y, &work.e, c());
      b[k] = 0.0;
      if (!ok || c()->status < CHOLMOD_OK) return failure("solve2", c()->status);
      const int count = static_cast<const int*>(work.x_set->p)[1];
      const int* rows = static_cast<const int*>(work.x_set->i);
      const double* values = static_cast<const double*>(work.x->x);
      for (int q = 0; q < count; ++q) {
        const auto r = static_cast<std::size_t>(rows[q]);
        if (!touched_flag[r]) touched_flag[r] = 1, touched.push_back(rows[q]);
        columns(rows[q], col) = values[r];
      }
    }
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (int r : touched) {
      sum += columns.row(r).transpose() * columns.row(r);
      columns.row(r).setZero();
      touched_flag[static_cast<std::size_t>(r)] = 0;
    }
    (*blocks)[static_cast<std::size_t>(block)] = sum;
  }
  return {};
}

SolverStats SparseCholesky::stats() const { return impl_->stats; }

}  // namespace umbra::optimization
