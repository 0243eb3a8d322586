#include <cstdlib>

#include "config/bindings.hpp"

namespace umbra::config {

void bind(ParamSet& p, const std::string& prefix, registration::IcpConfig& c) {
  const std::string k = prefix + ".";
  p.add_custom(
      k + "metric", [&c] { return std::string(registration::to_string(c.metric)); },
      [&c](const std::string& text) -> std::string {
        return registration::parse_icp_metric(text, &c.metric) ? "" : "'" + text + "' is not one of point_to_point | point_to_line";
      },
      "point_to_point | point_to_line", "",
      "error metric: the paper's point_to_point closed form, or point_to_line");
  p.add(k + "max_iterations", &c.max_iterations, {1, 1000}, "count", "more iterations than this: untrusted (paper: 30)");
  p.add(k + "min_correspondences", &c.min_correspondences, {3, 100000}, "count",
        "fewer final correspondences: untrusted (paper: 25)");
  p.add(k + "gate_sigmas", &c.gate_sigmas, {0.5, 20.0}, "sigma",
        "correspondence gate and prediction trust test, in sigmas of the prediction");
  p.add(k + "min_gate_m", &c.min_gate_m, {0.0, 100.0}, "m", "smallest correspondence search radius");
  p.add(k + "max_gate_m", &c.max_gate_m, {0.01, 100.0}, "m", "largest correspondence search radius");
  p.add(k + "max_normal_angle_deg", &c.max_normal_angle_deg, {0.0, 180.0}, "deg",
        "corresponding points' normals must agree within this");
  p.add(k + "m_estimator", &c.m_estimator, "use the paper's M-estimator weights (else all weights 1)");
  p.add(k + "convergence_translation_m", &c.convergence_translation_m, {1e-9, 1.0}, "m",
        "converged when an iteration moves less than this ...");
  p.add(k + "convergence_rotation_rad", &c.convergence_rotation_rad, {1e-10, 1.0}, "rad", "... and turns less than this");
  p.add(k + "convergence_sigma_fraction", &c.convergence_sigma_fraction, {0.0, 1.0}, "sigma",
        "... or when a step is shorter than this fraction of the estimate's own sigma");
  p.add(k + "probe_step_m", &c.probe_step_m, {0.0, 10.0}, "m",
        "probe the cost this far along the weakest and strongest directions to measure real information (0: off)");
  p.add(k + "unconstrained_probe_ratio", &c.unconstrained_probe_ratio, {0.0, 1.0}, "",
        "a weakest direction whose probed cost rises less than this share of the strongest is unconstrained");
  p.add(k + "off_minimum_fraction", &c.off_minimum_fraction, {0.0, 1.0}, "",
        "the weakest direction is unconstrained when a probe step along it lowers the cost by this share of the "
        "strongest direction's rise");
  p.add(k + "degeneracy_ratio", &c.degeneracy_ratio, {0.0, 1.0}, "",
        "directions with less than this share of the strongest information are unconstrained");
  p.add(k + "covariance_scale", &c.covariance_scale, {1e-3, 1e6}, "", "multiplies the estimated covariance");
  p.add(k + "min_sigma_translation_m", &c.min_sigma_translation_m, {0.0, 10.0}, "m", "covariance floor, translation");
  p.add(k + "min_sigma_rotation_rad", &c.min_sigma_rotation_rad, {0.0, 1.0}, "rad", "covariance floor, rotation");
  p.add(k + "unconstrained_sigma_m", &c.unconstrained_sigma_m, {0.01, 1e6}, "m",
        "sigma reported along an unconstrained direction");
  p.add(k + "inlier_distance_m", &c.inlier_distance_m, {0.0, 100.0}, "m",
        "final pairs closer than this count as inliers (match verification)");
  p.add(k + "point_range_noise_m", &c.point_range_noise_m, {0.0, 1.0}, "m",
        "point noise model (point_to_line): the laser's range sigma; with point_bearing_noise_deg, each pair "
        "weighed by its residual's variance (both 0: all pairs alike)");
  p.add(k + "point_bearing_noise_deg", &c.point_bearing_noise_deg, {0.0, 5.0}, "deg",
        "point noise model: the laser's bearing sigma");
}

void bind(ParamSet& p, const std::string& prefix, registration::CorrelativeConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "resolution_m", &c.resolution_m, {0.005, 10.0}, "m", "correlative search: finest translation step and grid cell");
  p.add(k + "sigma_m", &c.sigma_m, {0.001, 10.0}, "m", "likelihood field blur");
  p.add(k + "levels", &c.levels, {1, 12}, "count", "branch-and-bound pyramid levels");
  p.add(k + "max_source_range_m", &c.max_source_range_m, {0.1, 1000.0}, "m", "source points farther than this are left out");
  p.add(k + "max_source_points", &c.max_source_points, {1, 100000}, "points", "the source is thinned to at most this many");
  p.add(k + "min_score", &c.min_score, {0.0, 1.0}, "", "mean likelihood below this: no match");
  p.add(k + "max_evaluations", &c.max_evaluations, {0, 1e9}, "candidates",
        "the branch and bound stops after this many candidate scores, with the best found by then (0: never)");
  p.add(k + "distinct_ratio", &c.distinct_ratio, {0.0, 1.0}, "",
        "a candidate farther than distinct_m or distinct_rad from the best scoring this share of it makes the best ambiguous, no match (0: not searched)");
  p.add(k + "distinct_m", &c.distinct_m, {0.0, 1000.0}, "m", "... farther than this from the best");
  p.add(k + "distinct_rad", &c.distinct_rad, {0.0, 6.3}, "rad", "... or turned more than this");
}

void bind(ParamSet& p, const std::string& prefix, filter::MotionNoiseConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "translation_sigma_per_m", &c.translation_sigma_per_m, {0.0, 10.0}, "m/m",
        "odometry translation error (1 sigma) per metre travelled");
  p.add(k + "rotation_sigma_per_rad", &c.rotation_sigma_per_rad, {0.0, 10.0}, "rad/rad",
        "odometry heading error per radian turned");
  p.add(k + "rotation_sigma_per_m", &c.rotation_sigma_per_m, {0.0, 10.0}, "rad/m",
        "odometry heading error per metre travelled");
  p.add(k + "min_translation_sigma_m", &c.min_translation_sigma_m, {0.0, 10.0}, "m", "floor per increment");
  p.add(k + "min_rotation_sigma_rad", &c.min_rotation_sigma_rad, {0.0, 1.0}, "rad", "floor per increment");
}

void bind(ParamSet& p, const std::string& prefix, geo::GpsFilterConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "weakest_quality", &c.weakest_quality, {"rtk_fixed", "rtk_float", "dgps", "gps"},
        "weakest GGA fix quality accepted");
  p.add(k + "max_hdop", &c.max_hdop, {0.1, 100.0}, "", "fixes with a larger HDOP are not used");
  p.add(k + "min_satellites", &c.min_satellites, {0, 64}, "count", "fixes with fewer satellites are not used");
  p.add(k + "sigma_rtk_fixed_m", &c.sigma_rtk_fixed_m, {1e-4, 100.0}, "m", "1-sigma horizontal error of an RTK fixed fix");
  p.add(k + "sigma_rtk_float_m", &c.sigma_rtk_float_m, {1e-4, 100.0}, "m", "... of an RTK float fix");
  p.add(k + "sigma_dgps_m", &c.sigma_dgps_m, {1e-4, 100.0}, "m", "... of a DGPS fix");
  p.add(k + "sigma_gps_m", &c.sigma_gps_m, {1e-4, 1000.0}, "m", "... of a plain GPS fix");
}

void bind(ParamSet& p, const std::string& prefix, mapping::GpsAnchorConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "mode", &c.mode, {"fixes", "poses", "paper"},
        "fixes: each fix constrains a frame's position; poses: entry and exit window poses anchor their frames; "
        "paper: entry pose anchors, eq. (3)-(4) ties the exit to it");
  add_vector2(p, k + "antenna_in_robot_m", &c.antenna_in_robot_m, {-20.0, 20.0}, "m",
              "GPS antenna position in the robot frame [x forward, y left]");
  p.add(k + "max_time_to_frame_s", &c.max_time_to_frame_s, {0.0, 60.0}, "s",
        "a fix farther in time from every map frame is not used");
  p.add(k + "window_gap_s", &c.window_gap_s, {0.0, 1e6}, "s", "fixes further apart start a new GPS window");
  p.add(k + "min_window_extent_m", &c.min_window_extent_m, {0.0, 1000.0}, "m",
        "a window must span this much travel to give a heading");
  p.add(k + "outlier_sigmas", &c.outlier_sigmas, {1.0, 1000.0}, "sigma",
        "fixes farther than this from their window's rigid fit to the odometry track are multipath");
  p.add(k + "min_outlier_m", &c.min_outlier_m, {0.0, 1000.0}, "m", "... and farther than this");
  p.add(k + "robust_scale", &c.robust_scale, {0.0, 1000.0}, "sigma",
        "Cauchy kernel on the GPS constraints (0: none, the fixes kept by the window test count in full)");
}

void bind(ParamSet& p, const std::string& prefix, mapping::FrameSelectionConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "min_travel_m", &c.min_travel_m, {0.0, 100.0}, "m", "a new map frame after this much travel ...");
  p.add(k + "min_turn_deg", &c.min_turn_deg, {0.0, 360.0}, "deg", "... or this much turn");
  p.add(k + "min_points", &c.min_points, {3, 100000}, "points", "scans with fewer preprocessed points are skipped");
}

void bind(ParamSet& p, const std::string& prefix, optimization::OptimizerConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "max_rounds", &c.max_rounds, {1, 100}, "count", "Lu-Milios re-linearisation rounds at most");
  p.add(k + "convergence_translation_m", &c.convergence_translation_m, {1e-12, 1.0}, "m",
        "converged when no pose moves more than this in a round ...");
  p.add(k + "convergence_heading_rad", &c.convergence_heading_rad, {1e-14, 1.0}, "rad", "... nor turns more than this");
  p.add(k + "compute_covariances", &c.compute_covariances, "marginal covariance of every map frame");
  p.add_custom(
      k + "cholesky", [&c] { return std::string(optimization::to_string(c.cholesky)); },
      [&c](const std::string& text) -> std::string {
        return optimization::parse_cholesky_method(text, &c.cholesky)
                   ? ""
                   : "'" + text + "' is not one of simplicial | supernodal | auto";
      },
      "simplicial | supernodal | auto", "", "CHOLMOD factorisation kind (auto: supernodal when the factor is dense)");
  p.add_custom(
      k + "ordering", [&c] { return std::string(optimization::to_string(c.ordering)); },
      [&c](const std::string& text) -> std::string {
        return optimization::parse_cholesky_ordering(text, &c.ordering)
                   ? ""
                   : "'" + text + "' is not one of auto | amd | metis | nesdis";
      },
      "auto | amd | metis | nesdis", "", "fill-reducing ordering of the poses (auto: AMD, METIS when AMD fills badly)");
}

void bind_network(ParamSet& p, const std::string& prefix, mapping::MappingConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "icp_covariance_scale", &c.icp_covariance_scale, {1e-3, 1e6}, "",
        "registration covariances are inflated by this before entering the network");
  p.add(k + "odometry_constraints", &c.odometry_constraints, "tie consecutive frames by odometry too");
  p.add(k + "robust_scale", &c.robust_scale, {0.01, 1000.0}, "sigma",
        "Cauchy kernel scale on registration constraints");
  p.add(k + "max_mahalanobis", &c.max_mahalanobis, {0.1, 1e6}, "sigma",
        "registration constraints further than this from the solution are dropped and the map solved again");
  p.add(k + "working_convergence_m", &c.working_convergence_m, {1e-12, 1.0}, "m",
        "the solves before the final one (loops, robust, dense, calibration) stop once no pose moves more than this ...");
  p.add(k + "working_convergence_deg", &c.working_convergence_deg, {1e-12, 10.0}, "deg",
        "... nor turns more than this");
  p.add(k + "calibrate_covariances", &c.calibration.enabled,
        "rescale the registration covariances to their residuals (variance components; the frames' covariances also by the residuals' redundancy)");
  p.add(k + "calibration_rounds", &c.calibration.rounds, {0, 20}, "count", "variance component rounds at most");
  p.add(k + "shared_scan_errors", &c.calibration.shared_scan_errors,
        "the frames' covariances count the registrations of one scan as one (covariance intersection: their errors are shared)");
  p.add(k + "claim_weak_directions", &c.calibration.claim_weak_directions,
        "the frames' covariances take each registration's claim (icp.claim_probe_step_m: wider along a direction its "
        "scans hardly constrain) in place of the covariance the estimate weighs it by");
  p.add(k + "claim_sandwich", &c.calibration.claim_sandwich,
        "... as the covariance of the estimate made with the estimate's weights (A^-1 J'WRWJ A^-1; false: the plain "
        "(J'R^-1 J)^-1, which understates it)");
  p.add(k + "sequential.neighbours", &c.sequential.neighbours, {1, 100}, "frames",
        "register each frame with this many predecessors");
  p.add(k + "sequential.local_map_path_m", &c.sequential.local_map_path_m, {0.0, 1000.0}, "m",
        "the link to the previous frame registers against a local map of the frames this far behind it (0: pairwise)");
  p.add(k + "sequential.local_map_max_frames", &c.sequential.local_map_max_frames, {1, 1000}, "frames",
        "... at most this many frames");
  p.add(k + "sequential.adapt_odometry_spread", &c.sequential.adapt_odometry_spread,
        "scale the odometry model to the measured spread of registration - odometry (ICP gate and odometry constraints)");
  p.add(k + "sequential.spread_window", &c.sequential.spread_window, {1, 100000}, "links",
        "the spread is the median over this many recent sequential links");
  p.add(k + "sequential.max_odometry_inflation", &c.sequential.max_odometry_inflation, {1.0, 1000.0}, "",
        "the odometry model is scaled by at most this");
  p.add(k + "sequential.correlative_fallback", &c.sequential.correlative_fallback,
        "when the sequential match fails, search the odometry's uncertainty with the correlative matcher");
  p.add(k + "sequential.fallback_min_window_m", &c.sequential.fallback_min_window_m, {0.0, 100.0}, "m",
        "that search covers at least this translation ...");
  p.add(k + "sequential.fallback_min_window_deg", &c.sequential.fallback_min_window_deg, {0.0, 180.0}, "deg",
        "... and this rotation (else 3 sigma of the odometry)");
  p.add(k + "sequential.fallback_refine_sigma_translation_m", &c.sequential.fallback_refine_sigma_translation_m,
        {0.001, 100.0}, "m", "ICP prediction sigma after that search");
  p.add(k + "sequential.fallback_refine_sigma_rotation_deg", &c.sequential.fallback_refine_sigma_rotation_deg,
        {0.001, 180.0}, "deg", "and its rotation sigma");
  p.add_custom(
      k + "sequential.long_gaps",
      [&c] {
        std::string t = "[";
        for (std::size_t i = 0; i < c.sequential.long_gaps.size(); ++i) t += (i ? ", " : "") + std::to_string(c.sequential.long_gaps[i]);
        return t + "]";
      },
      [&c](const std::string& text) -> std::string {
        std::string body = text;
        if (body.size() >= 2 && body.front() == '[' && body.back() == ']') body = body.substr(1, body.size() - 2);
        std::vector<int> gaps;
        std::size_t pos = 0;
        while (pos < body.size()) {
          const std::size_t comma = std::min(body.find(',', pos), body.size());
          const std::string item = body.substr(pos, comma - pos);
          char* end = nullptr;
          const long v = std::strtol(item.c_str(), &end, 10);
          if (end == item.c_str() || v < 1 || v > 100000) return "expected a list of frame gaps >= 1, got '" + text + "'";
          gaps.push_back(static_cast<int>(v));
          pos = comma + 1;
        }
        c.sequential.long_gaps = gaps;
        return {};
      },
      "list of frame gaps, each >= 1 ([] for none)", "frames", "further links along the same pass at these gaps");
  p.add(k + "sequential.max_long_link_m", &c.sequential.max_long_link_m, {0.0, 10000.0}, "m",
        "long links only while the path between the frames is shorter than this");
  p.add(k + "sequential.long_sigma_translation_m", &c.sequential.long_sigma_translation_m, {0.001, 100.0}, "m",
        "prediction sigma of a long link ...");
  p.add(k + "sequential.long_sigma_translation_per_m", &c.sequential.long_sigma_translation_per_m, {0.0, 1.0}, "m/m",
        "... growing with the path");
  p.add(k + "sequential.long_sigma_rotation_deg", &c.sequential.long_sigma_rotation_deg, {0.001, 180.0}, "deg",
        "rotation sigma of a long link ...");
  p.add(k + "sequential.long_sigma_rotation_deg_per_m", &c.sequential.long_sigma_rotation_deg_per_m, {0.0, 10.0},
        "deg/m", "... growing with the path");
  p.add(k + "sequential.light_revisits", &c.sequential.light_revisits,
        "after a frame that left no link (a ghost), register with the previous frame only");
  p.add(k + "sequential.min_inlier_ratio", &c.sequential.min_inlier_ratio, {0.0, 1.0}, "",
        "sequential matches explaining less of the scan are not used");
  auto& l = c.loops;
  p.add(k + "loops.enabled", &l.enabled, "close loops while building the network");
  p.add(k + "loops.min_index_gap", &l.min_index_gap, {1, 100000}, "frames", "frames closer in sequence are not loop candidates");
  p.add(k + "loops.base_radius_m", &l.base_radius_m, {0.0, 1000.0}, "m", "loop search radius right after a closure ...");
  p.add(k + "loops.radius_per_m", &l.radius_per_m, {0.0, 1.0}, "m/m", "... growing with the travel since the last closure");
  p.add(k + "loops.max_radius_m", &l.max_radius_m, {0.0, 1000.0}, "m", "largest loop search radius");
  p.add(k + "loops.max_centre_distance_m", &l.max_centre_distance_m, {0.0, 1000.0}, "m",
        "scan centres farther apart than this do not overlap");
  p.add(k + "loops.max_candidates", &l.max_candidates, {0, 100}, "frames", "loop candidates per frame");
  p.add(k + "loops.visit_gap", &l.visit_gap, {1, 100000}, "frames", "candidates closer in index are one visit");
  p.add(k + "loops.base_sigma_translation_m", &l.base_sigma_translation_m, {0.001, 100.0}, "m",
        "prediction sigma of a loop match right after a closure ...");
  p.add(k + "loops.sigma_translation_per_m", &l.sigma_translation_per_m, {0.0, 1.0}, "m/m", "... growing with travel");
  p.add(k + "loops.base_sigma_rotation_deg", &l.base_sigma_rotation_deg, {0.001, 180.0}, "deg", "rotation sigma likewise ...");
  p.add(k + "loops.sigma_rotation_deg_per_m", &l.sigma_rotation_deg_per_m, {0.0, 10.0}, "deg/m", "... growing with travel");
  p.add(k + "loops.max_sigma_translation_m", &l.max_sigma_translation_m, {0.001, 1000.0}, "m", "cap of the translation sigma");
  p.add(k + "loops.max_sigma_rotation_deg", &l.max_sigma_rotation_deg, {0.001, 180.0}, "deg", "cap of the rotation sigma");
  p.add(k + "loops.min_inlier_ratio", &l.min_inlier_ratio, {0.0, 1.0}, "", "a loop match must explain this share of the scan");
  p.add(k + "loops.reoptimise_correction_m", &l.reoptimise_correction_m, {0.0, 100.0}, "m",
        "re-optimise the network when a closure corrects a frame by more than this");
  p.add(k + "loops.local_solve_frames", &l.local_solve_frames, {0, 100000000}, "frames",
        "... solving the last this many frames, the others held (0: the whole network)");
  p.add(k + "loops.global_solve_spacing_m", &l.global_solve_spacing_m, {0.0, 1e9}, "m",
        "closures onto map frames no pass revisited solve the whole network, at most once per this travel ...");
  p.add(k + "loops.global_solve_spacing_per_frame_m", &l.global_solve_spacing_per_frame_m, {0.0, 1e6}, "m/frame",
        "... or once per this travel per frame in the network (constant solve cost per metre)");
  p.add(k + "loops.local_large_corrections", &l.local_large_corrections,
        "a large correction onto places revisited before solves the drive's frames since it last closed, not the whole network");
  p.add(k + "loops.snap_to_closures", &l.snap_to_closures,
        "a frame with a small closure takes the pose the closure gives it");
  p.add(k + "loops.correlative_above_sigma_m", &l.correlative_above_sigma_m, {0.0, 1000.0}, "m",
        "above this prediction sigma a correlative search seeds the loop match");
  p.add(k + "loops.refine_sigma_translation_m", &l.refine_sigma_translation_m, {0.001, 100.0}, "m",
        "ICP prediction sigma after the correlative search");
  p.add(k + "loops.refine_sigma_rotation_deg", &l.refine_sigma_rotation_deg, {0.001, 180.0}, "deg", "and its rotation sigma");
  config::bind(p, k + "loops.correlative", l.correlative);
  p.add(k + "loops.group_above_correction_m", &l.group_above_correction_m, {0.0, 1000.0}, "m",
        "closures correcting the estimate by more than this wait for agreeing closures of other frames");
  p.add(k + "loops.group_size", &l.group_size, {1, 100}, "closures", "agreeing closures needed");
  p.add(k + "loops.group_window_frames", &l.group_window_frames, {1, 100000}, "frames",
        "pending closures older than this are dropped");
  p.add(k + "loops.group_tolerance_m", &l.group_tolerance_m, {0.0, 100.0}, "m", "corrections agree within this ...");
  p.add(k + "loops.group_tolerance_deg", &l.group_tolerance_deg, {0.0, 180.0}, "deg", "... and this");
  auto& b = c.budget;
  p.add(k + "budget.enabled", &b.enabled, "a frame that only revisits a map frame's place is no map frame itself");
  p.add(k + "budget.radius_m", &b.radius_m, {0.0, 100.0}, "m",
        "a frame its loop closures place this close to a map frame of an earlier pass ...");
  p.add(k + "budget.heading_deg", &b.heading_deg, {0.0, 180.0}, "deg", "... and this close in heading is a revisit");
  p.add(k + "budget.visits_per_frame", &b.visits_per_frame, {0, 1000000}, "passes",
        "revisits of places that had this many passes of visitors already leave no link in the network");
  p.add(k + "budget.pass_gap_m", &b.pass_gap_m, {0.0, 1e9}, "m",
        "frames visiting a place with less travel than this between them are one pass");
  p.add(k + "budget.gps_lead_m", &b.gps_lead_m, {0.0, 1e9}, "m",
        "no ghosts within at most this odometry path before a GPS window (gps_lead_sigma_m; frames read ahead that far)");
  p.add(k + "budget.by_place", &b.by_place,
        "revisit by the nearest map frame to where the closures place a frame (place grid), not only by the closure's own");
  p.add(k + "budget.follow_frames", &b.follow_frames, {0, 100}, "frames",
        "after a ghost: ICP against this many nearest map frames, like the localizer ...");
  p.add(k + "budget.follow_radius_m", &b.follow_radius_m, {0.0, 100.0}, "m", "... within this distance ...");
  p.add(k + "budget.follow_heading_deg", &b.follow_heading_deg, {0.0, 180.0}, "deg", "... and heading of the prediction ...");
  p.add(k + "budget.follow_sigma_translation_m", &b.follow_sigma_translation_m, {0.001, 100.0}, "m",
        "... with this prediction sigma ...");
  p.add(k + "budget.follow_sigma_rotation_deg", &b.follow_sigma_rotation_deg, {0.001, 180.0}, "deg",
        "... and this one in heading");
  p.add(k + "budget.gps_lead_sigma_m", &b.gps_lead_sigma_m, {0.0, 1000.0}, "m",
        "no ghosts where the chain of consecutive registrations into the next GPS window places a frame within this sigma");
  p.add(k + "budget.thin_sigma_m", &b.thin_sigma_m, {0.0, 1000.0}, "m",
        "a place whose map frame's position sigma (last whole solve, each visitor pass since independent) is above this ...");
  p.add(k + "budget.thin_max_passes", &b.thin_max_passes, {0, 1000000}, "passes",
        "... takes visitor passes beyond visits_per_frame, up to this many (<= visits_per_frame: off)");
  auto& d = c.dense;
  p.add(k + "dense.enabled", &d.enabled, "register every remaining overlapping pair before the final solve");
  p.add(k + "dense.passes", &d.passes, {0, 20}, "count", "register, solve and repeat from the better poses");
  p.add(k + "dense.radius_m", &d.radius_m, {0.0, 1000.0}, "m", "pairs of frames closer than this ...");
  p.add(k + "dense.max_centre_distance_m", &d.max_centre_distance_m, {0.0, 1000.0}, "m", "... with scan centres closer than this");
  p.add(k + "dense.max_per_frame", &d.max_per_frame, {0, 100}, "frames", "at most this many per frame, one per visit");
  p.add(k + "dense.sigma_translation_m", &d.sigma_translation_m, {0.001, 100.0}, "m", "prediction sigma of the optimised poses");
  p.add(k + "dense.sigma_rotation_deg", &d.sigma_rotation_deg, {0.001, 180.0}, "deg", "rotation sigma likewise");
  auto& a = c.scan_adjustment;
  p.add(k + "scan_adjustment.enabled", &a.enabled,
        "after the final solve, fit the map frames' scans to each other directly (lines per cell, all poses at once)");
  p.add(k + "scan_adjustment.cell_size_m", &a.cell_size_m, {0.05, 100.0}, "m", "square cells, each holding one piece of wall ...");
  p.add(k + "scan_adjustment.normal_bins", &a.normal_bins, {1, 180}, "bins", "... per normal direction over 180 deg");
  p.add(k + "scan_adjustment.min_frames_per_cell", &a.min_frames_per_cell, {2, 100000}, "frames", "a cell fewer frames saw holds no line");
  p.add(k + "scan_adjustment.min_points_per_cell", &a.min_points_per_cell, {3, 100000}, "points", "... nor one with fewer points");
  p.add(k + "scan_adjustment.max_frames_per_cell", &a.max_frames_per_cell, {0, 100000}, "frames",
        "at most this many frames per cell, spread over those that saw it (0: all)");
  p.add(k + "scan_adjustment.max_line_rms_m", &a.max_line_rms_m, {0.0, 10.0}, "m", "a cell whose points lie farther from their line (RMS) is no straight wall");
  p.add(k + "scan_adjustment.point_sigma_m", &a.point_sigma_m, {1e-4, 10.0}, "m", "one point's distance to its line, 1 sigma");
  p.add(k + "scan_adjustment.point_range_noise_m", &a.point_range_noise_m, {0.0, 1.0}, "m",
        "the laser's range sigma per point (with point_bearing_noise_deg; both 0: every point point_sigma_m)");
  p.add(k + "scan_adjustment.point_bearing_noise_deg", &a.point_bearing_noise_deg, {0.0, 5.0}, "deg", "the laser's bearing sigma per point");
  p.add(k + "scan_adjustment.robust_scale", &a.robust_scale, {0.1, 1000.0}, "sigma", "Cauchy kernel on the point residuals");
  p.add(k + "scan_adjustment.max_rounds", &a.max_rounds, {1, 1000}, "count",
        "rounds of linearisation and damped solve per association of the points to cells");
  p.add(k + "scan_adjustment.associations", &a.associations, {1, 100}, "count",
        "the points go to cells this many times: at the solved map, then afresh at the adjusted one (more drift further)");
  p.add(k + "scan_adjustment.max_cell_size_m", &a.max_cell_size_m, {0.0, 1000.0}, "m",
        "long lines: cells start this large and split in four while their points fit no line (0: fixed cells)");
  p.add(k + "scan_adjustment.split_rms_sigmas", &a.split_rms_sigmas, {0.5, 100.0}, "sigma",
        "... a cell is split when its points' RMS distance to their line exceeds this many of their own sigmas");
  p.add(k + "scan_adjustment.offset_gap_m", &a.offset_gap_m, {0.01, 100.0}, "m",
        "a cell's points part into separate lines at gaps this wide along their normal");
  p.add(k + "scan_adjustment.along_gap_m", &a.along_gap_m, {0.0, 100.0}, "m",
        "... and at gaps this wide along their line, where no frame saw wall (0: never)");
  p.add(k + "scan_adjustment.split_pieces", &a.split_pieces, {0, 100}, "pieces",
        "... or when one of this many equal pieces along the line lies off it (0, 1: no such test) ...");
  p.add(k + "scan_adjustment.split_mean_sigmas", &a.split_mean_sigmas, {0.5, 100.0}, "sigma",
        "... by more than this many of its mean's standard errors ...");
  p.add(k + "scan_adjustment.split_floor_m", &a.split_floor_m, {0.0, 1.0}, "m", "... plus this");
  p.add(k + "scan_adjustment.split_trend", &a.split_trend,
        "... or when one piece's points trend across the line along it (a line tilted through two walls)");
  p.add(k + "scan_adjustment.variance_from_line", &a.variance_from_line,
        "each point's variance along its line's normal, not along its own noisy normal");
  p.add(k + "scan_adjustment.normal_bin_offset_deg", &a.normal_bin_offset_deg, {-180.0, 180.0}, "deg",
        "the normal bins' first edge from the x axis");
  p.add(k + "scan_adjustment.staggered_bins", &a.staggered_bins,
        "long lines: each point binned by its first line's normal, in whichever of two binnings half a bin apart has its edges farther");
  p.add(k + "scan_adjustment.use_returns", &a.use_returns,
        "measure every return of each map frame (to the laser's max range) against the lines, not only the preprocessed points");
  p.add(k + "scan_adjustment.return_gate_sigmas", &a.return_gate_sigmas, {0.5, 100.0}, "sigma",
        "a return joins the nearest line within this many of its sigmas ...");
  p.add(k + "scan_adjustment.line_margin_m", &a.line_margin_m, {0.0, 100.0}, "m", "... and within this distance of the line's ends");
  p.add(k + "scan_adjustment.max_range_m", &a.max_range_m, {0.1, 1000.0}, "m", "points and returns farther from their frame are left out");
  p.add(k + "scan_adjustment.registration_weight", &c.scan_adjustment_registration_weight, {0.0, 1.0}, "",
        "the registrations' share of their information in the adjustment (0: left out; the GPS and odometry stay)");
  p.add(k + "scan_adjustment.odometry_weight", &c.scan_adjustment_odometry_weight, {0.0, 1.0}, "",
        "the odometry's share of its information in the adjustment (0: left out)");
  p.add(k + "scan_adjustment.max_registration_d2", &c.scan_adjustment_max_registration_d2, {0.0, 1e6}, "",
        "undo the adjustment when the registrations (left out of it) contradict it: their median Mahalanobis square against the adjusted map above this (chi-square 3 dof: median 2.37; 0: never)");
}

}  // namespace umbra::config
