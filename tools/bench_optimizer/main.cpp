// bench_optimizer: times the Lu-Milios map optimisation of Yang et al. 2011, section 3.4
// (linearised constraints, V = (G^T C^-1 G)^-1 G^T C^-1 D solved with CHOLMOD, repeated)
// on a seeded synthetic drive, GPS pose priors at the entry and exit poses X_0, X_n:
//   lawnmower: odometry-like constraints to the next few frames, loop closures between
//     neighbouring lanes (a share of them gross outliers);
//   loop: a drive round the same loop again and again (a city block), the same odometry
//     constraints, and every few frames a loop closure to the frame at the same place one
//     lap earlier: the network of a mapper that links each pass to the previous one.
// --sizes N1,N2,... times each part (setup, analysis, linearisation, factorisation, solve,
// covariances) for each size and prints one markdown table; with --sandwich K a second
// table times the claims' sandwich covariance (mapping::claim_sandwich_terms) both ways.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "mapping/covariance_calibration.hpp"
#include "optimization/lu_milios.hpp"

namespace {

using umbra::Pose2;
namespace opt = umbra::optimization;

enum class GraphKind { kLawnmower, kLoop };

struct BenchConfig {
  GraphKind graph = GraphKind::kLawnmower;
  int nodes = 1000;
  std::vector<int> sizes;  ///< table mode: one row per size
  int lap_nodes = 500;     ///< loop: frames per lap (one per metre)
  int closure_every = 10;  ///< loop: frames between loop closures
  bool reuse = false;      ///< time repeated calls of one PoseOptimizer (analysis reused)
  int sandwich_every = 0;  ///< table mode: every K-th constraint claimed wider (0: no sandwich table)
  int constraints = 10000;
  int repeats = 5;
  int seed = 1;
  int odometry_span = 4;  ///< constraints i -> i+1 .. i+span
  double lane_length_m = 100.0;
  double lane_spacing_m = 3.0;
  double loop_radius_m = 5.0;
  double outlier_fraction = 0.01;  ///< of the loop closures
  double cauchy_scale = 3.0;       ///< on loop closures; 0 = no kernel
  opt::OptimizerConfig optimizer;
};

std::vector<Pose2> lawnmower(const BenchConfig& b) {
  const int per_lane = std::max(2, static_cast<int>(b.lane_length_m));  // one frame per metre
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < b.nodes; ++k) {
    const int lane = k / per_lane, along = k % per_lane;
    const double s = lane % 2 == 0 ? along : per_lane - 1 - along;
    points.emplace_back(s, lane * b.lane_spacing_m + 0.3 * std::sin(0.2 * s + lane));
  }
  std::vector<Pose2> poses;
  for (int k = 0; k < b.nodes; ++k) {
    const Eigen::Vector2d d = points[std::min(k + 1, b.nodes - 1)] - points[std::max(k - 1, 0)];
    poses.emplace_back(points[k].x(), points[k].y(), std::atan2(d.y(), d.x()));
  }
  return poses;
}

/// A circle of lap_nodes metres, driven round and round, the lane drifting by up to a
/// metre from lap to lap; one frame per metre.
std::vector<Pose2> loop_drive(const BenchConfig& b) {
  const double kTwoPi = 2.0 * M_PI;
  const double radius = b.lap_nodes / kTwoPi;
  std::vector<Pose2> poses;
  for (int k = 0; k < b.nodes; ++k) {
    const double a = kTwoPi * k / b.lap_nodes;
    const double r = radius + 0.5 * std::sin(0.7 * k / b.lap_nodes) + 0.3 * std::sin(0.2 * k);
    poses.emplace_back(r * std::cos(a), r * std::sin(a), umbra::wrap_angle(a + M_PI / 2));
  }
  return poses;
}

Pose2 noisy(const Pose2& z, double sigma_m, double sigma_rad, std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return {z.x + sigma_m * n(*rng), z.y + sigma_m * n(*rng), umbra::wrap_angle(z.heading + sigma_rad * n(*rng))};
}

Eigen::Matrix3d covariance(double sigma_m, double sigma_rad) {
  return Eigen::Vector3d(sigma_m * sigma_m, sigma_m * sigma_m, sigma_rad * sigma_rad).asDiagonal();
}

void add_odometry(const BenchConfig& b, const std::vector<Pose2>& truth, opt::PoseGraph* g, std::mt19937* rng) {
  for (int i = 0; i < b.nodes; ++i) {
    for (int d = 1; d <= b.odometry_span && i + d < b.nodes; ++d) {
      const double sm = 0.02 * std::sqrt(d), sr = 0.002 * std::sqrt(d);
      g->add_relative(i, i + d, noisy(truth[i].between(truth[i + d]), sm, sr, rng), covariance(sm, sr));
    }
  }
}

/// Appends loop closures; returns the indices (in g->relative) of the gross outliers.
std::vector<int> add_loop_closures(const BenchConfig& b, const std::vector<Pose2>& truth, opt::PoseGraph* g,
                                   std::mt19937* rng) {
  std::vector<std::pair<int, int>> candidates;
  for (int i = 0; i < b.nodes; ++i)
    for (int j = i + b.odometry_span + 1; j < b.nodes; ++j)
      if (umbra::translation_distance(truth[i], truth[j]) < b.loop_radius_m) candidates.emplace_back(i, j);
  std::shuffle(candidates.begin(), candidates.end(), *rng);
  const auto wanted = static_cast<std::size_t>(std::max(0, b.constraints - static_cast<int>(g->relative.size())));
  candidates.resize(std::min(candidates.size(), wanted));
  const opt::RobustKernel kernel =
      b.cauchy_scale > 0 ? opt::RobustKernel::cauchy(b.cauchy_scale) : opt::RobustKernel::none();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int> outliers;
  for (const auto& [i, j] : candidates) {
    Pose2 z = noisy(truth[i].between(truth[j]), 0.03, 0.003, rng);
    const bool outlier = u(*rng) < b.outlier_fraction;
    if (outlier) z = z * Pose2(2.0 + 3.0 * u(*rng), 1.0 - 2.0 * u(*rng), 0.2);
    const int k = g->add_relative(i, j, z, covariance(0.03, 0.003), kernel);
    if (outlier) outliers.push_back(k);
  }
  return outliers;
}

/// loop: every closure_every frames after the first lap, a closure to the frame one lap earlier.
std::vector<int> add_lap_closures(const BenchConfig& b, const std::vector<Pose2>& truth, opt::PoseGraph* g,
                                  std::mt19937* rng) {
  const opt::RobustKernel kernel =
      b.cauchy_scale > 0 ? opt::RobustKernel::cauchy(b.cauchy_scale) : opt::RobustKernel::none();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int> outliers;
  for (int j = b.lap_nodes; j < b.nodes; j += b.closure_every) {
    const int i = j - b.lap_nodes;
    Pose2 z = noisy(truth[i].between(truth[j]), 0.03, 0.003, rng);
    const bool outlier = u(*rng) < b.outlier_fraction;
    if (outlier) z = z * Pose2(2.0 + 3.0 * u(*rng), 1.0 - 2.0 * u(*rng), 0.2);
    const int k = g->add_relative(i, j, z, covariance(0.03, 0.003), kernel);
    if (outlier) outliers.push_back(k);
  }
  return outliers;
}

/// The same graph without the outliers and without any robust kernel.
opt::PoseGraph without_outliers(const opt::PoseGraph& g, const std::vector<int>& outliers) {
  opt::PoseGraph clean = g;
  clean.relative.clear();
  for (std::size_t k = 0; k < g.relative.size(); ++k) {
    if (std::find(outliers.begin(), outliers.end(), static_cast<int>(k)) != outliers.end()) continue;
    clean.relative.push_back(g.relative[k]);
    clean.relative.back().kernel = opt::RobustKernel::none();
  }
  return clean;
}

opt::PoseGraph build_graph(const BenchConfig& b, std::vector<Pose2>* truth, std::vector<int>* outliers) {
  std::mt19937 rng(static_cast<unsigned>(b.seed));
  *truth = b.graph == GraphKind::kLoop ? loop_drive(b) : lawnmower(b);
  opt::PoseGraph g;
  g.initial_poses.push_back(truth->front());
  add_odometry(b, *truth, &g, &rng);
  // Dead reckoning along the i -> i+1 constraints (the first of each node's group).
  for (const auto& c : g.relative)
    if (c.to == c.from + 1) g.initial_poses.push_back(g.initial_poses.back() * c.measurement);
  *outliers = b.graph == GraphKind::kLoop ? add_lap_closures(b, *truth, &g, &rng) : add_loop_closures(b, *truth, &g, &rng);
  g.add_prior(0, noisy(truth->front(), 0.05, 0.01, &rng), covariance(0.05, 0.01));
  g.add_prior(b.nodes - 1, noisy(truth->back(), 0.05, 0.01, &rng), covariance(0.05, 0.01));
  return g;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double rms_error_m(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::pow(umbra::translation_distance(a[i], b[i]), 2);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

opt::CholeskyMethod parse_method(const std::string& text) {
  if (text == "auto") return opt::CholeskyMethod::kAuto;
  if (text == "simplicial") return opt::CholeskyMethod::kSimplicial;
  if (text == "supernodal") return opt::CholeskyMethod::kSupernodal;
  throw umbra::app::UsageError("option --cholesky: expected auto, simplicial or supernodal, got '" + text + "'");
}

opt::CholeskyOrdering parse_ordering(const std::string& text) {
  if (text == "auto") return opt::CholeskyOrdering::kAuto;
  if (text == "amd") return opt::CholeskyOrdering::kAmd;
  if (text == "metis") return opt::CholeskyOrdering::kMetis;
  if (text == "nesdis") return opt::CholeskyOrdering::kNesdis;
  throw umbra::app::UsageError("option --ordering: expected auto, amd, metis or nesdis, got '" + text + "'");
}

opt::MarginalMethod parse_marginals(const std::string& text) {
  if (text == "takahashi") return opt::MarginalMethod::kTakahashi;
  if (text == "solves") return opt::MarginalMethod::kSparseSolves;
  throw umbra::app::UsageError("option --marginals: expected takahashi or solves, got '" + text + "'");
}

BenchConfig parse(int argc, char** argv, bool* help) {
  BenchConfig b;
  std::string nodes, constraints, repeats, seed, outliers, cauchy, method = "simplicial", ordering = "auto",
                                                                   marginals = "takahashi";
  std::string graph = "lawnmower", sizes, lap_nodes, closure_every, sandwich;
  bool no_covariances = false;
  umbra::app::Options o("bench_optimizer", "[OPTIONS]",
                        "Times the Lu-Milios pose optimisation (CHOLMOD) on a seeded synthetic drive and prints\n"
                        "the median wall time per round and for the covariances, and the peak RSS.");
  o.value("nodes", "N", "poses in the drive (default 1000)", &nodes);
  o.value("constraints", "M", "relative constraints in all, odometry plus loop closures (default 10000)", &constraints);
  o.value("repeats", "K", "optimisations timed (default 5)", &repeats);
  o.value("seed", "S", "random seed of the drive and its noise (default 1)", &seed);
  o.value("outlier-fraction", "F", "share of loop closures that are gross outliers (default 0.01)", &outliers);
  o.value("cauchy-scale", "K", "Cauchy kernel scale on loop closures, 0 for none (default 3)", &cauchy);
  o.value("cholesky", "KIND", "auto, simplicial or supernodal (default simplicial)", &method);
  o.value("ordering", "KIND", "fill-reducing ordering: auto, amd, metis or nesdis (default auto)", &ordering);
  o.value("marginals", "KIND", "covariances by takahashi (recurrence on L) or solves (sparse CHOLMOD solves)",
          &marginals);
  o.flag("no-covariances", "skip the marginal covariances", &no_covariances);
  o.value("graph", "KIND", "lawnmower (lanes side by side) or loop (laps of one loop, default lawnmower)", &graph);
  o.value("sizes", "N,N,...", "table mode: time every part for each number of poses (--constraints is then ignored)",
          &sizes);
  o.value("lap-nodes", "N", "loop: poses per lap, one per metre (default 500)", &lap_nodes);
  o.value("closure-every", "K", "loop: poses between loop closures to the lap before (default 10)", &closure_every);
  o.value("sandwich", "K",
          "table mode: also time the claims' sandwich covariance, every K-th constraint claimed wider "
          "(derivative of the Takahashi recurrence against one solve per direction)",
          &sandwich);
  o.flag("reuse", "table mode: also time a second call of one PoseOptimizer (symbolic analysis reused)", &b.reuse);
  *help = !o.parse(argc, argv);
  if (!nodes.empty()) b.nodes = umbra::app::parse_int("nodes", nodes);
  if (!constraints.empty()) b.constraints = umbra::app::parse_int("constraints", constraints);
  if (!repeats.empty()) b.repeats = umbra::app::parse_int("repeats", repeats);
  if (!seed.empty()) b.seed = umbra::app::parse_int("seed", seed);
  if (!outliers.empty()) b.outlier_fraction = umbra::app::parse_number("outlier-fraction", outliers);
  if (!cauchy.empty()) b.cauchy_scale = umbra::app::parse_number("cauchy-scale", cauchy);
  if (graph == "loop")
    b.graph = GraphKind::kLoop;
  else if (graph != "lawnmower")
    throw umbra::app::UsageError("option --graph: expected lawnmower or loop, got '" + graph + "'");
  if (!lap_nodes.empty()) b.lap_nodes = umbra::app::parse_int("lap-nodes", lap_nodes);
  if (!sandwich.empty()) b.sandwich_every = umbra::app::parse_int("sandwich", sandwich);
  if (b.sandwich_every < 0) throw umbra::app::UsageError("--sandwich must be >= 0");
  if (!closure_every.empty()) b.closure_every = umbra::app::parse_int("closure-every", closure_every);
  for (std::size_t from = 0; from < sizes.size();) {
    const std::size_t comma = std::min(sizes.find(',', from), sizes.size());
    b.sizes.push_back(umbra::app::parse_int("sizes", sizes.substr(from, comma - from)));
    if (b.sizes.back() < 2) throw umbra::app::UsageError("--sizes: every size must be >= 2");
    from = comma + 1;
  }
  if (b.lap_nodes < 3 || b.closure_every < 1) throw umbra::app::UsageError("--lap-nodes must be >= 3, --closure-every >= 1");
  if (b.nodes < 2 || b.repeats < 1 || b.constraints < 0)
    throw umbra::app::UsageError("--nodes must be >= 2, --repeats >= 1, --constraints >= 0");
  b.optimizer.cholesky = parse_method(method);
  b.optimizer.ordering = parse_ordering(ordering);
  b.optimizer.covariance_method = parse_marginals(marginals);
  b.optimizer.compute_covariances = !no_covariances;
  return b;
}

double cpu_time_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KiB on Linux
}

/// Medians over the repeats of each part of optimize(), ms of CPU time (OptimizationTimes;
/// rounds: per round), and the wall time of the whole call.
struct PartTimes {
  std::vector<double> setup, analyze, build, factorize, solve, covariance, evaluate, total, wall, reused_total;
};

std::string ms(const std::vector<double>& v, double per = 1.0) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(median(v) * 1e3 / per < 10 ? 2 : 1) << median(v) * 1e3 / per;
  return text.str();
}

void table_row(BenchConfig b, int nodes) {
  b.nodes = nodes;
  if (b.graph == GraphKind::kLawnmower) b.constraints = b.odometry_span * nodes + nodes / 10;
  std::vector<Pose2> truth;
  std::vector<int> outliers;
  const opt::PoseGraph graph = build_graph(b, &truth, &outliers);
  PartTimes t;
  opt::OptimizationResult last;
  for (int k = 0; k < b.repeats; ++k) {
    opt::PoseOptimizer optimizer;
    const auto wall_start = std::chrono::steady_clock::now();
    last = optimizer.optimize(graph, b.optimizer);
    t.wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
    if (!last.ok()) throw std::runtime_error(std::string("optimisation failed: ") + last.message);
    const opt::OptimizationTimes& x = last.times;
    const double rounds = std::max(1, last.rounds);
    t.setup.push_back(x.setup_s), t.analyze.push_back(x.analyze_s), t.build.push_back(x.build_s / (rounds + 1));
    t.factorize.push_back(x.factorize_s / rounds), t.solve.push_back(x.solve_s / rounds);
    t.covariance.push_back(x.covariance_s), t.evaluate.push_back(x.evaluate_s), t.total.push_back(x.total_s);
    if (b.reuse) {
      const opt::OptimizationResult again = optimizer.optimize(graph, b.optimizer);
      if (!again.analysis_reused) throw std::runtime_error("the second call did not reuse the analysis");
      t.reused_total.push_back(again.times.total_s);
    }
  }
  std::cout << "| " << nodes << " | " << graph.relative.size() << " | " << std::setprecision(3)
            << last.solver.factor_nonzeros / 1e6 << " | " << last.rounds << " | " << ms(t.setup) << " | "
            << ms(t.analyze) << " | " << ms(t.build) << " | " << ms(t.factorize) << " | " << ms(t.solve) << " | "
            << ms(t.covariance) << " | " << ms(t.evaluate) << " | " << ms(t.total) << " | " << ms(t.wall) << " | "
            << (b.reuse ? ms(t.reused_total) : "-") << " | " << std::setprecision(4)
            << rms_error_m(last.poses, truth) << " | " << peak_rss_kib() / 1024 << " |" << std::endl;
}

void table(const BenchConfig& b) {
  std::cout << "graph " << (b.graph == GraphKind::kLoop ? "loop" : "lawnmower") << ", median of " << b.repeats
            << " runs, CPU time (OptimizationTimes); build, factorise and solve per round (build: rounds + 1 "
               "linearisations)\n\n"
            << "| poses | relative constraints | nnz(L) [M] | rounds | setup [ms] | analyse [ms] | build [ms] | "
               "factorise [ms] | solve [ms] | covariances [ms] | evaluate [ms] | whole call [ms] | its wall time [ms] | "
               "again, analysis reused [ms] | RMS error [m] | peak RSS [MiB] |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|" << std::endl;
  for (int n : b.sizes) table_row(b, n);
}

// One row of the sandwich table: the final solve (outliers out, no kernels: as the
// mapper's), every K-th relative constraint claimed wider by (5 cm)^2 along a seeded
// random direction, mapping::claim_sandwich_terms by each method, CPU time of one call.
void sandwich_row(BenchConfig b, int nodes) {
  b.nodes = nodes;
  if (b.graph == GraphKind::kLawnmower) b.constraints = b.odometry_span * nodes + nodes / 10;
  std::vector<Pose2> truth;
  std::vector<int> outliers;
  const opt::PoseGraph graph = without_outliers(build_graph(b, &truth, &outliers), outliers);
  opt::OptimizerConfig oc = b.optimizer;
  oc.compute_covariances = true;
  const opt::OptimizationResult r = opt::optimize(graph, oc);
  if (!r.ok()) throw std::runtime_error(std::string("optimisation failed: ") + r.message);
  std::mt19937 rng(static_cast<unsigned>(b.seed));
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Eigen::Matrix3d> extra(graph.relative.size(), Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < extra.size(); i += static_cast<std::size_t>(b.sandwich_every)) {
    const Eigen::Vector3d u = Eigen::Vector3d(n(rng), n(rng), 0.1 * n(rng)).normalized();
    extra[i] = 0.05 * 0.05 * u * u.transpose();
  }
  std::vector<Eigen::Matrix3d> fast = r.covariances, slow = r.covariances;
  const double c0 = cpu_time_s();
  const int directions = umbra::mapping::claim_sandwich_terms(graph, extra, oc, r, &fast);
  const double c1 = cpu_time_s();
  const int again = umbra::mapping::claim_sandwich_terms(graph, extra, oc, r, &slow, umbra::mapping::SandwichMethod::kSolves);
  const double c2 = cpu_time_s();
  if (directions < 0 || again != directions) throw std::runtime_error("the sandwich failed");
  double worst = 0.0;
  for (std::size_t k = 0; k < fast.size(); ++k)
    if (slow[k].cwiseAbs().maxCoeff() > 0.0)
      worst = std::max(worst, (fast[k] - slow[k]).cwiseAbs().maxCoeff() / slow[k].cwiseAbs().maxCoeff());
  std::cout << "| " << nodes << " | " << directions << " | " << std::setprecision(3) << r.solver.factor_nonzeros / 1e6
            << " | " << std::fixed << std::setprecision(1) << (c1 - c0) * 1e3 << " | " << (c2 - c1) * 1e3 << " | "
            << std::scientific << std::setprecision(1) << worst << " |" << std::defaultfloat << std::endl;
}

void sandwich_table(const BenchConfig& b) {
  std::cout << "\nthe claims' sandwich, one relative constraint in " << b.sandwich_every
            << " claimed wider along one direction; CPU time of one claim_sandwich_terms call (its "
               "own factorisation included)\n\n"
            << "| poses | directions | nnz(L) [M] | Takahashi derivative [ms] | one solve per direction [ms] | "
               "largest difference (of the node's largest entry) |\n"
            << "|---|---|---|---|---|---|" << std::endl;
  for (int n : b.sizes) sandwich_row(b, n);
}

int run(int argc, char** argv) {
  bool help = false;
  const BenchConfig b = parse(argc, argv, &help);
  if (help) return 0;
  if (!b.sizes.empty()) {
    table(b);
    if (b.sandwich_every > 0) sandwich_table(b);
    return 0;
  }
  std::vector<Pose2> truth;
  std::vector<int> outliers;
  const opt::PoseGraph graph = build_graph(b, &truth, &outliers);
  std::vector<double> round_s, solve_s, cov_s, analyze_s, call_s, cpu_s;
  opt::OptimizationResult last;
  for (int k = 0; k < b.repeats; ++k) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_time_s();
    last = opt::optimize(graph, b.optimizer);
    call_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    cpu_s.push_back(cpu_time_s() - cpu_start);
    if (!last.ok()) throw std::runtime_error(std::string("optimisation failed: ") + last.message);
    double total = 0.0;
    for (const auto& s : last.round_stats) round_s.push_back(s.time_s), total += s.time_s;
    solve_s.push_back(total);
    cov_s.push_back(last.covariance_time_s);
    analyze_s.push_back(last.solver.analyze_time_s);
  }
  std::cout << std::setprecision(4) << "graph: " << graph.num_nodes() << " nodes, " << graph.relative.size()
            << " relative constraints, " << graph.priors.size() << " pose priors\n"
            << "solver: " << (last.solver.supernodal ? "supernodal" : "simplicial") << ", dimension "
            << last.solver.dimension << ", nnz(A upper) " << last.solver.matrix_nonzeros << ", nnz(L) "
            << last.solver.factor_nonzeros << ", flops per factorisation " << last.solver.factor_flops << "\n"
            << "rounds: " << last.rounds << (last.converged ? " (converged)" : " (not converged)") << ", chi2 "
            << last.round_stats.front().chi2_before << " -> " << last.round_stats.back().chi2_after << "\n"
            << "rms position error vs truth: initial " << rms_error_m(graph.initial_poses, truth) << " m, final "
            << rms_error_m(last.poses, truth) << " m\n"
            << "rms position difference to the solution without the " << outliers.size() << " outliers (no kernel): "
            << rms_error_m(last.poses, opt::optimize(without_outliers(graph, outliers)).poses) << " m\n"
            << "median over " << b.repeats << " runs: analyse " << median(analyze_s) * 1e3 << " ms, round "
            << median(round_s) * 1e3 << " ms, all rounds " << median(solve_s) * 1e3 << " ms, covariances "
            << median(cov_s) * 1e3 << " ms, whole optimize() call " << median(call_s) * 1e3 << " ms (CPU time "
            << median(cpu_s) * 1e3 << " ms)\n"
            << "peak RSS: " << peak_rss_kib() / 1024.0 << " MiB\n"
            << "last run, per round: chi2 before -> after, robust cost after, max update m / rad, ms\n";
  for (std::size_t k = 0; k < last.round_stats.size(); ++k) {
    const opt::RoundStats& s = last.round_stats[k];
    std::cout << "  " << k + 1 << ": " << s.chi2_before << " -> " << s.chi2_after << ", " << s.robust_cost_after << ", "
              << s.max_update_translation_m << " / " << s.max_update_heading_rad << ", " << s.time_s * 1e3 << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return umbra::app::run_main("bench_optimizer", [&] { return run(argc, argv); });
}
