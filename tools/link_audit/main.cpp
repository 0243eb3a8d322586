// link_audit: the mapper's registration links against exact truth (simulated drives).
//   link_audit --log LOG --truth GT.tum [--config FILE] [--set key=value] --out CSV
// Reads the drive's map frames as the mapper does (same preprocessing, same frame
// selection), runs the front end (front_end.hpp) on them exactly as the map builder
// does (no loop closing, no solve), and writes every link it made with its error
// against the truth's relative pose and its own reported covariance. Besides the front
// end ("frontend" rows) it registers reference experiments that isolate the causes of a
// bias: plain pairwise ICP from the odometry guess ("pair_odo") and from the true
// relative pose ("pair_true") at several frame gaps, and the local map placed by the
// true poses ("local_true"). Errors are in the reference frame j: along (x, forward),
// across (y, left), heading; d2 is the Mahalanobis square of (along, across, heading).
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "core/angles.hpp"
#include "io/pose_file.hpp"
#include "mapper/frame_collector.hpp"
#include "mapper/mapper_config.hpp"
#include "mapping/front_end.hpp"
#include "mapping/motion_prior.hpp"
#include "mapping/network.hpp"

namespace {

using umbra::Pose2;
namespace mapping = umbra::mapping;
namespace registration = umbra::registration;

Pose2 truth_at(const umbra::Trajectory& t, double time_s) {
  auto it = std::lower_bound(t.begin(), t.end(), time_s,
                             [](const umbra::TimedPose& p, double s) { return p.timestamp_s < s; });
  if (it == t.begin()) return t.front().pose;
  if (it == t.end()) return t.back().pose;
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double s = (time_s - a.timestamp_s) / std::max(1e-12, b.timestamp_s - a.timestamp_s);
  return Pose2(a.pose.x + s * (b.pose.x - a.pose.x), a.pose.y + s * (b.pose.y - a.pose.y),
               umbra::wrap_angle(a.pose.heading + s * umbra::angle_diff(b.pose.heading, a.pose.heading)));
}

// The covariance of p^-1 from that of p (x, y, heading): J C J^T with
// J = [-R^T, perp(R^T t); 0, -1].
Eigen::Matrix3d inverse_covariance(const Pose2& p, const Eigen::Matrix3d& c) {
  const Eigen::Matrix2d rt = p.rotation().transpose();
  const Eigen::Vector2d v = rt * p.translation();
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  j.topLeftCorner<2, 2>() = -rt;
  j(0, 2) = -v.y(), j(1, 2) = v.x();
  j(2, 2) = -1.0;
  return j * c * j.transpose();
}

struct Row {
  std::string kind;
  int from = 0, to = 0;
  Pose2 measured;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  Pose2 odometry;  // the odometry's relative pose of the same pair
};

void write_row(std::FILE* out, const Row& r, const std::vector<Pose2>& truth, const std::vector<double>& travel,
               const std::vector<double>& times) {
  const Pose2 t = truth[static_cast<std::size_t>(r.from)].between(truth[static_cast<std::size_t>(r.to)]);
  const Eigen::Vector3d e(r.measured.x - t.x, r.measured.y - t.y, umbra::angle_diff(r.measured.heading, t.heading));
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(r.covariance);
  const double d2 = ldlt.info() == Eigen::Success ? e.dot(ldlt.solve(e)) : -1.0;
  std::fprintf(out, "%s,%d,%d,%.3f,%.6f,%.6f,%.8f,%.6f,%.6f,%.8f,%.4f,%.6f,%.6f,%.8f,%.4f,%.4f,%.6f,%.6f\n", r.kind.c_str(),
               r.from, r.to, travel[static_cast<std::size_t>(r.to)], e.x(), e.y(), e.z(), std::sqrt(r.covariance(0, 0)),
               std::sqrt(r.covariance(1, 1)), std::sqrt(r.covariance(2, 2)), d2, r.odometry.x - t.x,
               r.odometry.y - t.y, umbra::angle_diff(r.odometry.heading, t.heading), t.x, t.y,
               times[static_cast<std::size_t>(r.from)], times[static_cast<std::size_t>(r.to)]);
}

int run(int argc, char** argv) {
  std::string log, truth_path, out_path;
  std::vector<std::string> configs, sets;
  bool print_config = false, skip_references = false, reverse = false;
  umbra::app::Options opt("link_audit", "--log LOG --truth GT.tum --out CSV [--config FILE] [--set key=value]",
                          "The front end's links (and reference registrations) against exact truth.");
  opt.value("log", "LOG", "simulated drive", &log, true);
  opt.value("truth", "GT.tum", "its exact truth", &truth_path, true);
  opt.value("out", "CSV", "one row per link", &out_path, true);
  opt.flag("frontend-only", "only the front end's links", &skip_references);
  opt.flag("reverse", "also each reference pair the other way round, inverted (pair_rev rows)", &reverse);
  opt.config_options(&configs, &sets, &print_config);
  if (!opt.parse(argc, argv)) return 0;
  umbra::mapper::MapperConfig config;
  umbra::config::ParamSet params = umbra::mapper::bind(config);
  params.apply(configs, sets);
  if (print_config) return std::cout << params.to_yaml("link_audit configuration (the mapper's)"), 0;

  umbra::mapper::CollectedDrive drive = umbra::mapper::collect_frames(log, config, umbra::io::LogOptions{});
  const umbra::Trajectory gt = umbra::io::read_tum(truth_path);
  const auto& frames = drive.frames;
  const int n = static_cast<int>(frames.size());
  std::vector<Pose2> truth;
  std::vector<double> travel(1, 0.0);
  std::vector<double> times;
  for (const auto& f : frames) truth.push_back(truth_at(gt, f.timestamp_s)), times.push_back(f.timestamp_s);
  for (int k = 1; k < n; ++k)
    travel.push_back(travel.back() + umbra::translation_distance(truth[static_cast<std::size_t>(k - 1)],
                                                                 truth[static_cast<std::size_t>(k)]));

  {  // where the points are: ranges of the preprocessed points, all frames
    const double edges[] = {10, 20, 30, 40, 60, 80};
    std::size_t count[7] = {0};
    for (const auto& f : frames)
      for (const auto& p : f.scan.points) {
        std::size_t b = 0;
        while (b < 6 && p.norm() > edges[b]) ++b;
        ++count[b];
      }
    std::fprintf(stderr, "link_audit: points per frame by range <10 %.1f, <20 %.1f, <30 %.1f, <40 %.1f, <60 %.1f, <80 %.1f m\n",
                 count[0] / double(n), count[1] / double(n), count[2] / double(n), count[3] / double(n),
                 count[4] / double(n), count[5] / double(n));
  }
  std::FILE* out = std::fopen(out_path.c_str(), "w");
  if (!out) throw umbra::app::UsageError("cannot write " + out_path);
  std::fprintf(out, "kind,from,to,travel_m,e_along,e_across,e_heading,s_along,s_across,s_heading,d2,"
                    "odo_along,odo_across,odo_heading,true_along,true_across,t_from,t_to\n");
  auto odo_rel = [&](int j, int k) {
    return frames[static_cast<std::size_t>(j)].odometry.between(frames[static_cast<std::size_t>(k)].odometry);
  };

  // The front end as the map builder runs it.
  const mapping::MappingConfig& mc = config.mapping;
  mapping::FrontEnd front(mc.sequential, mc.odometry_noise, mc.icp, mc.loops.correlative, mc.icp_covariance_scale);
  mapping::Network network;
  for (int k = 0; k < n; ++k) {
    network.append(frames[static_cast<std::size_t>(k)]);
    network.pose(k) = frames[static_cast<std::size_t>(k)].odometry;
    if (k == 0) continue;
    const std::size_t first = network.links().size();
    front.add_frame(k, mc.odometry_constraints, &network);
    for (std::size_t i = first; i < network.links().size(); ++i) {
      const mapping::Link& l = network.links()[i];
      const bool odo = l.kind == mapping::NetworkEdge::Kind::kOdometry;
      write_row(out, {odo ? "odometry" : (l.from == k - 1 ? "frontend_prev" : "frontend_" + std::to_string(k - l.from)),
                      l.from, l.to, l.measurement, l.covariance, odo_rel(l.from, l.to)},
                truth, travel, times);
    }
  }
  std::fprintf(stderr, "link_audit: %d frames, %zu front-end links\n", n, network.links().size());
  if (!skip_references) {
    const int gaps[] = {1, 2, 3, 5, 8, 13, 21, 34};
    for (int k = 1; k < n; ++k) {
      for (int gap : gaps) {
        const int j = k - gap;
        if (j < 0) break;
        const registration::ReferenceScan ref(frames[static_cast<std::size_t>(j)].scan);
        registration::IcpPrior prior = mapping::odometry_prior(frames[static_cast<std::size_t>(j)].odometry,
                                                               frames[static_cast<std::size_t>(k)].odometry,
                                                               mc.odometry_noise);
        const registration::IcpResult a = registration::align(ref, frames[static_cast<std::size_t>(k)].scan, prior, mc.icp);
        if (a.trusted)
          write_row(out, {"pair_odo_" + std::to_string(gap), j, k, a.pose, mc.icp_covariance_scale * a.covariance,
                          odo_rel(j, k)},
                    truth, travel, times);
        prior.guess = truth[static_cast<std::size_t>(j)].between(truth[static_cast<std::size_t>(k)]);
        const registration::IcpResult b = registration::align(ref, frames[static_cast<std::size_t>(k)].scan, prior, mc.icp);
        if (b.trusted)
          write_row(out, {"pair_true_" + std::to_string(gap), j, k, b.pose, mc.icp_covariance_scale * b.covariance,
                          odo_rel(j, k)},
                    truth, travel, times);
        // The same pair the other way round (frame j's scan onto frame k's), inverted: a
        // bias that changes sign comes from which scan is the reference.
        if (reverse) {
          const registration::ReferenceScan back(frames[static_cast<std::size_t>(k)].scan);
          registration::IcpPrior rp = prior;
          rp.guess = prior.guess.inverse();
          const registration::IcpResult r = registration::align(back, frames[static_cast<std::size_t>(j)].scan, rp, mc.icp);
          if (r.trusted)
            write_row(out, {"pair_rev_" + std::to_string(gap), j, k, r.pose.inverse(),
                            mc.icp_covariance_scale * inverse_covariance(r.pose, r.covariance), odo_rel(j, k)},
                      truth, travel, times);
        }
      }
      // The local map placed by the truth, registered from the odometry guess.
      const registration::ReferenceScan lm =
          mapping::local_map(frames, truth, travel, k - 1, mc.sequential.local_map_path_m, mc.sequential.local_map_max_frames);
      const registration::IcpPrior prior = mapping::odometry_prior(
          frames[static_cast<std::size_t>(k - 1)].odometry, frames[static_cast<std::size_t>(k)].odometry, mc.odometry_noise);
      const registration::IcpResult c = registration::align(lm, frames[static_cast<std::size_t>(k)].scan, prior, mc.icp);
      if (c.trusted)
        write_row(out, {"local_true", k - 1, k, c.pose, mc.icp_covariance_scale * c.covariance, odo_rel(k - 1, k)},
                  truth, travel, times);
    }
  }
  std::fclose(out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return umbra::app::run_main("link_audit", [&] { return run(argc, argv); }); }
