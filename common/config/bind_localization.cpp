#include "config/bindings.hpp"
#include "config/bindings_localization.hpp"

namespace umbra::config {

void bind(ParamSet& p, const std::string& prefix, filter::UkfConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "alpha", &c.alpha, {1e-4, 1.0}, "", "sigma point spread of the scaled unscented transform");
  p.add(k + "beta", &c.beta, {0.0, 10.0}, "", "prior knowledge of the distribution (2: Gaussian)");
  p.add(k + "kappa", &c.kappa, {-2.9, 100.0}, "", "secondary scaling (the state dimension, 3 to 5, plus kappa must stay positive)");
  p.add(k + "gate_chi2", &c.gate_chi2, {0.1, 1e9}, "",
        "innovations with a larger squared Mahalanobis distance are rejected (3 dof: 11.34 = 99 %, 16.27 = 99.9 %)");
}

void bind(ParamSet& p, const std::string& prefix, filter::OdometryCalibrationConfig& c) {
  const std::string k = prefix + ".";
  p.add_custom(
      k + "states", [&c] { return std::string(filter::to_string(c.states)); },
      [&c](const std::string& text) -> std::string {
        return filter::parse_calibration_states(text, &c.states)
                   ? ""
                   : "'" + text + "' is not one of none | scale | scale_and_heading_bias";
      },
      "none | scale | scale_and_heading_bias", "",
      "odometry errors the UKF estimates beside the pose: none, the scale s (true distance = odometry "
      "distance (1 + s)), or s and a heading bias b (true turn = odometry turn + b ds)");
  p.add(k + "initial_scale", &c.initial_scale, {-0.5, 0.5}, "",
        "the odometry's scale error as calibrated (0.01: it reads 1 % short)");
  p.add(k + "scale_sigma", &c.scale_sigma, {1e-6, 0.5}, "",
        "1-sigma of that calibration at the start (0.03 = 3 %); the sigma along a direction the map does not "
        "constrain grows by about this much per metre until matches estimate the scale");
  p.add(k + "initial_heading_bias_rad_per_m", &c.initial_heading_bias_rad_per_m, {-0.1, 0.1}, "rad/m",
        "the odometry's heading drift per metre as calibrated");
  p.add(k + "heading_bias_sigma_rad_per_m", &c.heading_bias_sigma_rad_per_m, {1e-9, 0.1}, "rad/m",
        "1-sigma of that heading drift at the start");
  p.add(k + "scale_random_walk_per_sqrt_km", &c.scale_random_walk_per_sqrt_km, {0.0, 1.0}, "1/sqrt(km)",
        "the scale may change (load, tyre pressure): its sigma grows by this over 1 km, with the square root of the "
        "distance");
  p.add(k + "heading_bias_random_walk_rad_per_m_per_sqrt_km", &c.heading_bias_random_walk_rad_per_m_per_sqrt_km,
        {0.0, 0.1}, "rad/m/sqrt(km)", "... and the heading bias's sigma by this");
}

void bind(ParamSet& p, const std::string& prefix, localization::MapMatcherConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "candidate_frames", &c.candidate_frames, {1, 50}, "frames",
        "map frames tried per scan at most, nearest scan centre first");
  p.add(k + "fuse_frames", &c.fuse_frames, {1, 50}, "frames",
        "verified matches (against different frames) combined per scan at most (a re-acquisition combines at least recovery.min_agreeing_frames)");
  p.add(k + "consistency_translation_m", &c.consistency_translation_m, {0.0, 100.0}, "m",
        "verified matches of one scan agree when their positions differ by less than this ...");
  p.add(k + "consistency_rotation_rad", &c.consistency_rotation_rad, {0.0, 3.2}, "rad",
        "... and their headings by less than this; a match the others contradict is dropped");
  p.add(k + "max_centre_distance_m", &c.max_centre_distance_m, {0.1, 1000.0}, "m",
        "no map frame centre this close to the scan centre: the scan is not matched; no map frame position this close to the predicted position: outside the map (lost)");
  p.add(k + "min_inlier_ratio", &c.min_inlier_ratio, {0.0, 1.0}, "",
        "a match explaining less of the scan is not verified (the next frame is tried)");
  p.add(k + "unobserved_sigma_m", &c.unobserved_sigma_m, {1e-3, 1e6}, "m",
        "a direction of a match's covariance with a larger 1-sigma (heading: 1 rad counts as 1 m) is "
        "unconstrained: left out when matches are compared and of the UKF update (ICP reports "
        "icp.unconstrained_sigma_m there, an untrusted match fusion.untrusted_sigma_m)");
  p.add(k + "min_prior_sigma_translation_m", &c.min_prior_sigma_translation_m, {0.0, 100.0}, "m",
        "floor of the ICP prior's translation sigma (from the predicted covariance)");
  p.add(k + "min_prior_sigma_rotation_rad", &c.min_prior_sigma_rotation_rad, {0.0, 3.2}, "rad",
        "floor of the ICP prior's rotation sigma");
  p.add(k + "max_prior_sigma_translation_m", &c.max_prior_sigma_translation_m, {0.0, 100.0}, "m",
        "cap of the ICP prior's translation sigma (wider: the recovery search's job)");
  p.add(k + "max_prior_sigma_rotation_rad", &c.max_prior_sigma_rotation_rad, {0.0, 3.2}, "rad",
        "cap of the ICP prior's rotation sigma");
  p.add(k + "submap_neighbours", &c.submap.neighbours, {0, 50}, "frames",
        "each map frame is matched together with this many neighbours on each side along its drive (0: alone)");
  p.add(k + "submap_max_distance_m", &c.submap.max_distance_m, {0.0, 1000.0}, "m",
        "... those within this distance of the frame");
  p.add(k + "submap_cell_m", &c.submap.cell_m, {0.001, 10.0}, "m",
        "... their points only where no nearer frame has one in a cell of this size");
}

void bind(ParamSet& p, const std::string& prefix, localization::RecoveryConfig& c) {
  const std::string k = prefix + ".";
  config::bind(p, k + "correlative", c.correlative);
  p.add(k + "cloud_cell_m", &c.cloud_cell_m, {0.01, 10.0}, "m",
        "the map's points are thinned to one per cell for the search");
  p.add(k + "min_reference_points", &c.min_reference_points, {1, 1000000}, "points",
        "fewer map points around the prediction: no search on this scan");
  p.add(k + "start_translation_m", &c.start_translation_m, {0.01, 1000.0}, "m",
        "first search window, +- about the dead-reckoned prediction");
  p.add(k + "start_rotation_rad", &c.start_rotation_rad, {0.001, 3.2}, "rad", "first rotation window, +-");
  p.add(k + "growth", &c.growth, {1.01, 10.0}, "", "window factor after each failed round");
  p.add(k + "max_translation_m", &c.max_translation_m, {0.01, 1000.0}, "m", "widest translation window, +-");
  p.add(k + "max_rotation_rad", &c.max_rotation_rad, {0.001, 3.2}, "rad", "widest rotation window, +-");
  p.add(k + "max_rotation_per_search_rad", &c.max_rotation_per_search_rad, {0.001, 3.2}, "rad",
        "wider rotation windows are split into parts searched on successive scans (one search per scan)");
  p.add(k + "max_window_m", &c.max_window_m, {0.01, 1000.0}, "m",
        "cap of the translation window once grown by the lever arm of the heading hypotheses");
  p.add(k + "reanchor_distance_m", &c.reanchor_distance_m, {0.0, 1e6}, "m",
        "a search that went this far from where it began takes a new anchor");
  p.add(k + "grid_margin_m", &c.grid_margin_m, {0.0, 1000.0}, "m",
        "the map grid of a search is built this much wider than it needs and kept for the next searches");
  p.add(k + "grid_reserve_window_m", &c.grid_reserve_window_m, {0.0, 1000.0}, "m",
        "the map grid's memory is reserved at load time for search windows up to this (+-); wider ones allocate");
  p.add(k + "grid_min_source_reach_m", &c.grid_min_source_reach_m, {0.0, 1000.0}, "m",
        "a kept map grid is searched while it holds the map this far about every pose of the window, else rebuilt");
  p.add(k + "probe_prediction", &c.probe_prediction,
        "a new search first verifies the prediction itself (ICP with the re-acquisition tests, no grid)");
  p.add(k + "verify_at_once_max_evaluations", &c.verify_at_once_max_evaluations, {0, 1000000000}, "scores",
        "a search that computed at most this many candidate scores verifies its hit on the same scan (else the next)");
  p.add(k + "refine_sigma_translation_m", &c.refine_sigma_translation_m, {0.001, 100.0}, "m",
        "ICP prior sigma about a correlative hit");
  p.add(k + "refine_sigma_rotation_rad", &c.refine_sigma_rotation_rad, {0.0001, 3.2}, "rad", "... and its rotation");
  p.add(k + "min_inlier_ratio", &c.min_inlier_ratio, {0.0, 1.0}, "",
        "a re-acquisition must explain this much of the scan (with ICP trusted)");
  p.add(k + "min_agreeing_frames", &c.min_agreeing_frames, {1, 50}, "frames",
        "verified map frames that must agree on a re-acquisition (fewer when fewer are in reach)");
  p.add(k + "max_sigma_translation_m", &c.max_sigma_translation_m, {0.001, 100.0}, "m",
        "a re-acquired pose must be this well constrained (ICP 1-sigma) in every direction ...");
  p.add(k + "max_sigma_rotation_rad", &c.max_sigma_rotation_rad, {0.0001, 3.2}, "rad", "... and in heading");
}

void bind(ParamSet& p, const std::string& prefix, localization::MapWideConfig& c) {
  const std::string k = prefix + ".";
  config::bind(p, k + "correlative", c.correlative);
  p.add(k + "after_widest_rounds", &c.after_widest_rounds, {0, 1000}, "rounds",
        "failed widest rounds of the recovery about the prediction before the search over the whole map begins (0: never)");
  p.add(k + "scan_share", &c.scan_share, {0.0, 1.0}, "",
        "share of the searching scans the map-wide search takes once due (the rest: the recovery about the prediction)");
  p.add(k + "centre_spacing_m", &c.centre_spacing_m, {0.1, 1000.0}, "m",
        "the map frames' positions are thinned to search centres this far apart (each axis)");
  p.add(k + "window_m", &c.window_m, {0.1, 1000.0}, "m",
        "each centre is searched +- this over all headings (a vehicle within window_m - centre_spacing_m of a map frame is covered)");
  p.add(k + "first_ring_m", &c.first_ring_m, {0.1, 1e6}, "m", "the first ring: centres within this of the prediction");
  p.add(k + "ring_growth", &c.ring_growth, {1.01, 100.0}, "", "each next ring reaches this many times as far");
  p.add(k + "part_half_width_rad", &c.part_half_width_rad, {0.01, 3.2}, "rad",
        "the heading circle of a centre is searched in parts of at most this half-width (above pi: one part), each part's best hit verified");
  p.add(k + "max_candidates_per_scan", &c.max_candidates_per_scan, {1, 100000000}, "candidates",
        "one scan's piece scores at most about this many top-level candidates (a part that needs more is sliced)");
  p.add(k + "confirm_scans", &c.confirm_scans, {1, 10000}, "scans",
        "matchable scans that must confirm a map-wide hit beyond recovery.max_translation_m of the prediction (fusion.confirm_scans for others)");
  p.add(k + "place_share", &c.place_share, {0.0, 1.0}, "",
        "share of the centres taken by their look (the not yet searched centre whose map frames' ranges look most like the scan's) instead of ring by ring (0: rings only)");
  p.add(k + "place.min_range_m", &c.place.min_range_m, {0.0, 1000.0}, "m", "a look counts the points' ranges from this ...");
  p.add(k + "place.max_range_m", &c.place.max_range_m, {0.01, 10000.0}, "m", "... to this, in 16 log-spaced bins");
}

void bind(ParamSet& p, const std::string& prefix, localization::TrackingSearchConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "enabled", &c.enabled, "where tracking ICP does not verify, search the prediction's uncertainty and refine by ICP");
  config::bind(p, k + "correlative", c.correlative);
  p.add(k + "window_sigmas", &c.window_sigmas, {0.0, 100.0}, "sigma",
        "search window: this many of the prediction's 1-sigmas, +-");
  p.add(k + "min_translation_m", &c.min_translation_m, {0.0, 100.0}, "m", "... at least this, +-");
  p.add(k + "max_translation_m", &c.max_translation_m, {0.0, 100.0}, "m", "... at most this, +-");
  p.add(k + "min_rotation_rad", &c.min_rotation_rad, {0.0, 3.2}, "rad", "rotation window at least this, +-");
  p.add(k + "max_rotation_rad", &c.max_rotation_rad, {0.0, 3.2}, "rad", "... at most this, +-");
  p.add(k + "refine_sigma_translation_m", &c.refine_sigma_translation_m, {0.001, 100.0}, "m",
        "ICP prior sigma about the search's hit");
  p.add(k + "refine_sigma_rotation_rad", &c.refine_sigma_rotation_rad, {0.0001, 3.2}, "rad", "... and its rotation");
}

void bind(ParamSet& p, const std::string& prefix, localization::HeadingSearchConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "part_half_width_rad", &c.part_half_width_rad, {0.01, 3.2}, "rad",
        "start without heading: the heading circle is searched in parts of at most this half-width, one per scan");
  p.add(k + "position_sigmas", &c.position_sigmas, {0.0, 100.0}, "",
        "translation window: this many 1-sigmas of the start position (plus the path since times the half-width)");
  p.add(k + "min_translation_m", &c.min_translation_m, {0.01, 1000.0}, "m", "... at least this, +-");
  p.add(k + "max_translation_m", &c.max_translation_m, {0.01, 1000.0}, "m", "... at most this, +-");
  p.add(k + "grid_margin_m", &c.grid_margin_m, {0.0, 1000.0}, "m",
        "the map grid about the start position is built this much wider than a search needs and kept (one build, searches on the next scans)");
  p.add(k + "max_candidates_per_scan", &c.max_candidates_per_scan, {1, 100000000}, "candidates",
        "one scan's search scores at most about this many top-level candidates; a part that needs more is searched in slices over scans");
  p.add(k + "bounded_covariance", &c.bounded_covariance,
        "a heading hit must also meet recovery.max_sigma_translation_m / _rotation_rad (off: not degenerate is enough)");
  p.add(k + "fix_gate_sigmas", &c.fix_gate_sigmas, {0.1, 1000.0}, "",
        "a fix farther than this many 1-sigmas from an unconfirmed heading hit undoes it ...");
  p.add(k + "fix_gate_min_m", &c.fix_gate_min_m, {0.0, 1000.0}, "m", "... and farther than this");
  p.add(k + "unknown_heading_sigma_rad", &c.unknown_heading_sigma_rad, {0.01, 10.0}, "rad",
        "heading 1-sigma reported while the heading is unknown (status initializing)");
}

void bind(ParamSet& p, const std::string& prefix, localization::GpsInitConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "min_fixes", &c.min_fixes, {2, 10000}, "fixes", "accepted fixes needed before the start");
  p.add(k + "max_fixes", &c.max_fixes, {2, 10000}, "fixes", "the heading fit uses the first this many fixes at most");
  p.add(k + "min_extent_m", &c.min_extent_m, {0.0, 10000.0}, "m", "the odometry track must span this much");
  p.add(k + "max_rms_m", &c.max_rms_m, {0.0, 1000.0}, "m", "fit residual (RMS) above this: wait for more fixes");
  p.add(k + "outlier_m", &c.outlier_m, {0.01, 1000.0}, "m",
        "a fix this far from the consensus of the others is left out of the start (multipath)");
  add_vector2(p, k + "antenna_in_robot_m", &c.antenna_in_robot_m, {-20.0, 20.0}, "m",
              "GPS antenna position in the robot frame [x forward, y left]");
  p.add(k + "covariance_scale", &c.covariance_scale, {0.01, 1e6}, "",
        "inflates the fit's covariance (odometry errors over the window)");
  p.add(k + "min_sigma_translation_m", &c.min_sigma_translation_m, {0.0, 100.0}, "m", "floor of the start's position sigma");
  p.add(k + "min_sigma_rotation_rad", &c.min_sigma_rotation_rad, {0.0, 3.2}, "rad", "floor of the start's heading sigma");
  p.add(k + "guess_min_extent_m", &c.guess_min_extent_m, {0.0, 10000.0}, "m",
        "before the fit is ready, a tentative one (the heading reported while initializing, the first searched) "
        "once two fixes span this much track");
}

void bind(ParamSet& p, const std::string& prefix, localization::InitialPoseConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "sigma_translation_m", &c.sigma_translation_m, {0.001, 1000.0}, "m",
        "1-sigma of an --initial-pose / --initial-pose-xy position");
  p.add(k + "sigma_rotation_rad", &c.sigma_rotation_rad, {0.0001, 3.2}, "rad", "... and of its heading");
}

void bind(ParamSet& p, const std::string& prefix, localization::MapMatchingOnlyConfig& c) {
  const std::string k = prefix + ".";
  p.add(k + "prior_sigma_translation_m", &c.prior_sigma_translation_m, {0.001, 100.0}, "m",
        "--compare-map-matching: ICP prior sigma about the last match moved by odometry");
  p.add(k + "prior_sigma_rotation_rad", &c.prior_sigma_rotation_rad, {0.0001, 3.2}, "rad", "... and its rotation");
}

void bind_fusion(ParamSet& p, const std::string& prefix, localization::LocalizerConfig& c) {
  const std::string k = prefix + ".";
  p.add_custom(
      k + "process_model", [&c] { return std::string(localization::to_string(c.process_model)); },
      [&c](const std::string& text) -> std::string {
        return localization::parse_process_model(text, &c.process_model)
                   ? ""
                   : "'" + text + "' is not one of relative_pose | arc";
      },
      "relative_pose | arc", "",
      "prediction between scans: the odometry's relative pose (eq. 5 for arc-shaped steps), or eq. 5 from ds, dr");
  p.add(k + "measurement_covariance_scale", &c.measurement_covariance_scale, {1e-3, 1e6}, "",
        "the ICP covariance times this is the UKF's measurement noise");
  p.add(k + "map_sigma_translation_m", &c.map_sigma_translation_m, {0.0, 100.0}, "m",
        "uncertainty of a map frame's position, added to every match's noise (with the frame's covariance)");
  p.add(k + "map_sigma_rotation_rad", &c.map_sigma_rotation_rad, {0.0, 3.2}, "rad", "... and of its heading");
  p.add(k + "untrusted_sigma_m", &c.untrusted_sigma_m, {1.0, 1e9}, "m",
        "measurement noise of an untrusted match (section 2's tests failed): very large (above "
        "matching.unobserved_sigma_m, nothing of it is fused)");
  p.add(k + "untrusted_sigma_rad", &c.untrusted_sigma_rad, {1.0, 1e9}, "rad", "... and of its heading");
  p.add(k + "new_direction_sigma_m", &c.new_direction_sigma_m, {0.0, 1e6}, "m",
        "a match constraining a direction where the prediction's 1-sigma is above this ...");
  p.add(k + "new_direction_max_sigmas", &c.new_direction_max_sigmas, {0.0, 1e6}, "",
        "... and moving the estimate along it by more than this many of those sigmas ...");
  p.add(k + "new_direction_min_frames", &c.new_direction_min_frames, {1, 50}, "frames",
        "... must combine this many agreeing map frames, or that direction is left out of the update");
  p.add(k + "lost_after_scans", &c.lost_after_scans, {1, 1000000}, "scans",
        "scans in a row without an accepted match before the status is lost");
  p.add(k + "lost_sigma_m", &c.lost_sigma_m, {0.01, 1e6}, "m", "position 1-sigma above this: lost");
  p.add(k + "max_invalid_beam_ratio", &c.max_invalid_beam_ratio, {0.0, 1.0}, "",
        "scans with a larger share of NaN / invalid ranges are not matched (the filter only predicts)");
  p.add(k + "confirm_scans", &c.confirm_scans, {1, 1000}, "scans",
        "matchable scans that must each verify after a re-acquisition jump before the status is matched");
  p.add(k + "probation_max_misses", &c.probation_max_misses, {0, 1000}, "scans",
        "scans that fail to confirm a re-acquisition jump, at most; one more and the jump is undone");
  p.add(k + "min_scan_points", &c.min_scan_points, {1, 100000}, "points",
        "scans with fewer preprocessed points are not matched");
}

}  // namespace umbra::config
