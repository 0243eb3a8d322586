#include "mapper/mapper_config.hpp"

namespace umbra::mapper {
namespace {

void bind_self_check(config::ParamSet& p, mapping::SelfCheckConfig& c) {
  const std::string k = "self_check.";
  p.add(k + "neighbour_span", &c.neighbour_span, {1, 20}, "frames", "frames up to this many apart are neighbours");
  p.add(k + "revisit_min_index_gap", &c.revisit_min_index_gap, {1, 100000}, "frames",
        "revisits: frames at least this far apart in sequence ...");
  p.add(k + "revisit_min_path_m", &c.revisit_min_path_m, {0.0, 100000.0}, "m", "... and along the path ...");
  p.add(k + "revisit_path_ratio", &c.revisit_path_ratio, {1.0, 1000.0}, "",
        "... and at least this times their distance along the path ...");
  p.add(k + "revisit_max_distance_m", &c.revisit_max_distance_m, {0.1, 1000.0}, "m", "... whose poses lie this close");
  p.add(k + "revisit_max_per_frame", &c.revisit_max_per_frame, {1, 100}, "frames",
        "revisits per frame, nearest first, one per earlier pass");
  p.add(k + "correspondence_gate_m", &c.correspondence_gate_m, {0.01, 100.0}, "m",
        "a point farther than this from every point of the other scan has no correspondence");
  p.add(k + "max_normal_angle_deg", &c.max_normal_angle_deg, {0.0, 90.0}, "deg", "corresponding normals agree within this");
  p.add(k + "min_correspondences", &c.min_correspondences, {1, 100000}, "count", "fewer: the pair does not overlap");
  p.add(k + "min_overlap", &c.min_overlap, {0.0, 1.0}, "", "share of the later scan's points with a correspondence");
  p.add(k + "degeneracy_ratio", &c.degeneracy_ratio, {0.0, 1.0}, "",
        "a pair whose weakest information is below this share of the strongest is degenerate");
  p.add(k + "min_revisit_pairs", &c.min_revisit_pairs, {0, 1000000}, "pairs", "fewer revisits: consistency not tested");
  p.add(k + "max_revisit_ratio", &c.max_revisit_ratio, {1.0, 1000.0}, "",
        "suspect when the revisit residual median exceeds this times the neighbour median ...");
  p.add(k + "min_revisit_excess_m", &c.min_revisit_excess_m, {0.0, 10.0}, "m", "... and the neighbour median plus this");
  p.add(k + "inconsistent_pair_ratio", &c.inconsistent_pair_ratio, {1.0, 1000.0}, "",
        "a revisit pair above this times the neighbour median counts as inconsistent (a figure only)");
  p.add(k + "max_gps_normalised_rms", &c.max_gps_normalised_rms, {0.1, 1e6}, "sigma",
        "suspect when the GPS residuals' RMS Mahalanobis distance exceeds this");
  p.add(k + "max_degenerate_share", &c.max_degenerate_share, {0.0, 1.0}, "",
        "suspect when more neighbour pairs than this share are degenerate");
  p.add(k + "max_frame_sigma_m", &c.max_frame_sigma_m, {0.001, 1e6}, "m",
        "suspect when a frame's own position sigma (sqrt(var x + var y)) exceeds this");
}

}  // namespace

config::ParamSet bind(MapperConfig& c) {
  config::ParamSet p;
  config::bind(p, "mounting", c.mounting);
  config::bind(p, "", c.scan);
  config::bind(p, "frames", c.frames);
  config::bind(p, "odometry", c.mapping.odometry_noise);
  p.add("odometry.max_gap_s", &c.max_odometry_gap_s, {0.0, 3600.0}, "s",
        "scans and fixes farther in time from any odometry message are dropped");
  config::bind(p, "icp", c.mapping.icp);
  p.add("icp.claim_probe_step_m", &c.mapping.icp.claim_probe_step_m, {0.0, 10.0}, "m",
        "what the map claims about each match: probe its cost this far along the weakest and strongest directions "
        "and widen the claim where the weakest holds less than its linearised information (0: the claim is the "
        "covariance; the estimate never uses it)");
  config::bind_network(p, "network", c.mapping);
  config::bind(p, "gps", c.gps_filter);
  config::bind(p, "gps", c.mapping.gps);
  config::bind(p, "optimizer", c.mapping.optimizer);
  bind_self_check(p, c.self_check);
  p.add("output.picture_width_px", &c.picture_width_px, {0, 20000}, "px", "width of the map picture (0: none)");
  return p;
}

}  // namespace umbra::mapper
