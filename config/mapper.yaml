# umbra mapper configuration (build/bin/mapper --print-config)
# Every key with its default, unit and allowed range. Unknown keys and
# out-of-range values are rejected. Override with --config FILE or --set key=value.

mounting:
  # laser position ahead of the robot origin (a log's own mounting wins unless source is config) [m] ([-20.0, 20.0])
  laser_x_m: 0.0
  # laser position left of the robot origin [m] ([-20.0, 20.0])
  laser_y_m: 0.0
  # laser yaw relative to the robot [rad] ([-3.15, 3.15])
  laser_heading_rad: 0.0
  # log: the log's mounting (CARMEN PARAM lines, a bag's /tf_static) when it has one, else these values; config: these values, whatever the log says (log | config)
  source: log

laser:
  # returns closer than this are the vehicle itself or noise [m] ([0.0, 10.0])
  min_range_m: 0.1
  # returns at or beyond min(this, the scan's max range) mean no return [m] ([0.5, 1000.0])
  max_range_m: 80.0

clustering:
  # adaptive breakpoint: shallowest incidence angle still seen as one surface [deg] ([1.0, 89.0])
  grazing_angle_deg: 10.0
  # range noise sigma of the laser (breakpoint adds 3 sigma) [m] ([0.0, 1.0])
  range_noise_m: 0.03
  # consecutive points closer than this never split a cluster [m] ([0.0, 10.0])
  min_break_distance_m: 0.1
  # a longer run of beams without return always splits a cluster [beams] ([0.0, 100.0])
  max_missing_beams: 2
  # clusters with fewer points are removed (paper: 5) [points] ([1.0, 1000.0])
  min_points: 5

normals:
  # neighbours on each side used for a point's line fit [points] ([1.0, 50.0])
  half_window: 3
  # neighbours farther than this from the point are not used [m] ([0.01, 100.0])
  max_neighbour_distance_m: 1.0
  # fewer neighbours: the point gets no normal and is dropped [points] ([1.0, 100.0])
  min_neighbours: 2
  # points whose line fit error exceeds this are dropped (high curvature, noise) [m] ([0.0, 10.0])
  max_fit_error_m: 0.075

foliage:
  # remove clusters that look like foliage (true | false)
  enabled: true
  # laser range noise sigma: the jitter a smooth surface shows head-on [m] ([0.0, 1.0])
  range_noise_m: 0.03
  # laser bearing noise sigma: adds r sin(incidence) sigma to the expected jitter [deg] ([0.0, 5.0])
  bearing_noise_deg: 0.0
  # incidence angle at which the expected jitter is capped [deg] ([0.0, 89.9])
  max_incidence_deg: 80.0
  # a cluster jittering or rough beyond this many times the expected jitter is foliage ... ([1.0, 100.0])
  max_noise_ratio: 3.0
  # ... and beyond this [m] ([0.0, 10.0])
  min_foliage_jitter_m: 0.15
  # ... and beyond this share of the cluster's median point spacing ([0.0, 100.0])
  spacing_ratio: 0.0
  # foliage must be both rough and jittery across its surface (false: either is enough) (true | false)
  require_both: true
  # a blob: spread across its principal axis above this ... [m] ([0.0, 100.0])
  min_blob_minor_spread_m: 0.15
  # ... and minor / major spread above this ... ([0.0, 1.0])
  min_blob_ratio: 0.6
  # ... and roughness at least this is foliage [m] ([0.0, 10.0])
  min_blob_roughness_m: 0.03

scan:
  # thin clusters so kept points are at least this far apart (0 = keep all) [m] ([0.0, 10.0])
  min_point_spacing_m: 0.0

frames:
  # a new map frame after this much travel ... [m] ([0.0, 100.0])
  min_travel_m: 1.0
  # ... or this much turn [deg] ([0.0, 360.0])
  min_turn_deg: 10.0
  # scans with fewer preprocessed points are skipped [points] ([3.0, 1e+05])
  min_points: 30

odometry:
  # odometry translation error (1 sigma) per metre travelled [m/m] ([0.0, 10.0])
  translation_sigma_per_m: 0.03
  # odometry heading error per radian turned [rad/rad] ([0.0, 10.0])
  rotation_sigma_per_rad: 0.05
  # odometry heading error per metre travelled [rad/m] ([0.0, 10.0])
  rotation_sigma_per_m: 0.005
  # floor per increment [m] ([0.0, 10.0])
  min_translation_sigma_m: 0.01
  # floor per increment [rad] ([0.0, 1.0])
  min_rotation_sigma_rad: 0.002
  # scans and fixes farther in time from any odometry message are dropped [s] ([0.0, 3600.0])
  max_gap_s: 5.0

icp:
  # error metric: the paper's point_to_point closed form, or point_to_line (point_to_point | point_to_line)
  metric: point_to_line
  # more iterations than this: untrusted (paper: 30) [count] ([1.0, 1000.0])
  max_iterations: 30
  # fewer final correspondences: untrusted (paper: 25) [count] ([3.0, 1e+05])
  min_correspondences: 25
  # correspondence gate and prediction trust test, in sigmas of the prediction [sigma] ([0.5, 20.0])
  gate_sigmas: 3.0
  # smallest correspondence search radius [m] ([0.0, 100.0])
  min_gate_m: 0.25
  # largest correspondence search radius [m] ([0.01, 100.0])
  max_gate_m: 5.0
  # corresponding points' normals must agree within this [deg] ([0.0, 180.0])
  max_normal_angle_deg: 45.0
  # use the paper's M-estimator weights (else all weights 1) (true | false)
  m_estimator: true
  # converged when an iteration moves less than this ... [m] ([1e-09, 1.0])
  convergence_translation_m: 1e-04
  # ... and turns less than this [rad] ([1e-10, 1.0])
  convergence_rotation_rad: 1e-05
  # ... or when a step is shorter than this fraction of the estimate's own sigma [sigma] ([0.0, 1.0])
  convergence_sigma_fraction: 0.01
  # probe the cost this far along the weakest and strongest directions to measure real information (0: off) [m] ([0.0, 10.0])
  probe_step_m: 0.0
  # a weakest direction whose probed cost rises less than this share of the strongest is unconstrained ([0.0, 1.0])
  unconstrained_probe_ratio: 0.05
  # the weakest direction is unconstrained when a probe step along it lowers the cost by this share of the strongest direction's rise ([0.0, 1.0])
  off_minimum_fraction: 0.01
  # directions with less than this share of the strongest information are unconstrained ([0.0, 1.0])
  degeneracy_ratio: 0.002
  # multiplies the estimated covariance ([0.001, 1e+06])
  covariance_scale: 1.0
  # covariance floor, translation [m] ([0.0, 10.0])
  min_sigma_translation_m: 0.005
  # covariance floor, rotation [rad] ([0.0, 1.0])
  min_sigma_rotation_rad: 5e-04
  # sigma reported along an unconstrained direction [m] ([0.01, 1e+06])
  unconstrained_sigma_m: 100.0
  # final pairs closer than this count as inliers (match verification) [m] ([0.0, 100.0])
  inlier_distance_m: 0.15
  # point noise model (point_to_line): the laser's range sigma; with point_bearing_noise_deg, each pair weighed by its residual's variance (both 0: all pairs alike) [m] ([0.0, 1.0])
  point_range_noise_m: 0.0
  # point noise model: the laser's bearing sigma [deg] ([0.0, 5.0])
  point_bearing_noise_deg: 0.0
  # what the map claims about each match: probe its cost this far along the weakest and strongest directions and widen the claim where the weakest holds less than its linearised information (0: the claim is the covariance; the estimate never uses it) [m] ([0.0, 10.0])
  claim_probe_step_m: 0.3

network:
  # registration covariances are inflated by this before entering the network ([0.001, 1e+06])
  icp_covariance_scale: 4.0
  # tie consecutive frames by odometry too (true | false)
  odometry_constraints: true
  # Cauchy kernel scale on registration constraints [sigma] ([0.01, 1000.0])
  robust_scale: 3.0
  # registration constraints further than this from the solution are dropped and the map solved again [sigma] ([0.1, 1e+06])
  max_mahalanobis: 4.0
  # the solves before the final one (loops, robust, dense, calibration) stop once no pose moves more than this ... [m] ([1e-12, 1.0])
  working_convergence_m: 1e-04
  # ... nor turns more than this [deg] ([1e-12, 10.0])
  working_convergence_deg: 0.001
  # rescale the registration covariances to their residuals (variance components; the frames' covariances also by the residuals' redundancy) (true | false)
  calibrate_covariances: true
  # variance component rounds at most [count] ([0.0, 20.0])
  calibration_rounds: 3
  # the frames' covariances count the registrations of one scan as one (covariance intersection: their errors are shared) (true | false)
  shared_scan_errors: true
  # the frames' covariances take each registration's claim (icp.claim_probe_step_m: wider along a direction its scans hardly constrain) in place of the covariance the estimate weighs it by (true | false)
  claim_weak_directions: true
  # ... as the covariance of the estimate made with the estimate's weights (A^-1 J'WRWJ A^-1; false: the plain (J'R^-1 J)^-1, which understates it) (true | false)
  claim_sandwich: true
  sequential:
    # register each frame with this many predecessors [frames] ([1.0, 100.0])
    neighbours: 3
    # the link to the previous frame registers against a local map of the frames this far behind it (0: pairwise) [m] ([0.0, 1000.0])
    local_map_path_m: 25.0
    # ... at most this many frames [frames] ([1.0, 1000.0])
    local_map_max_frames: 30
    # scale the odometry model to the measured spread of registration - odometry (ICP gate and odometry constraints) (true | false)
    adapt_odometry_spread: true
    # the spread is the median over this many recent sequential links [links] ([1.0, 1e+05])
    spread_window: 50
    # the odometry model is scaled by at most this ([1.0, 1000.0])
    max_odometry_inflation: 10.0
    # when the sequential match fails, search the odometry's uncertainty with the correlative matcher (true | false)
    correlative_fallback: true
    # that search covers at least this translation ... [m] ([0.0, 100.0])
    fallback_min_window_m: 0.5
    # ... and this rotation (else 3 sigma of the odometry) [deg] ([0.0, 180.0])
    fallback_min_window_deg: 5.0
    # ICP prediction sigma after that search [m] ([0.001, 100.0])
    fallback_refine_sigma_translation_m: 0.2
    # and its rotation sigma [deg] ([0.001, 180.0])
    fallback_refine_sigma_rotation_deg: 1.5
    # further links along the same pass at these gaps [frames] (list of frame gaps, each >= 1 ([] for none))
    long_gaps: [5, 8, 13, 21, 34]
    # long links only while the path between the frames is shorter than this [m] ([0.0, 10000.0])
    max_long_link_m: 40.0
    # prediction sigma of a long link ... [m] ([0.001, 100.0])
    long_sigma_translation_m: 0.1
    # ... growing with the path [m/m] ([0.0, 1.0])
    long_sigma_translation_per_m: 0.01
    # rotation sigma of a long link ... [deg] ([0.001, 180.0])
    long_sigma_rotation_deg: 0.5
    # ... growing with the path [deg/m] ([0.0, 10.0])
    long_sigma_rotation_deg_per_m: 0.02
    # after a frame that left no link (a ghost), register with the previous frame only (true | false)
    light_revisits: true
    # sequential matches explaining less of the scan are not used ([0.0, 1.0])
    min_inlier_ratio: 0.3
  loops:
    # close loops while building the network (true | false)
    enabled: true
    # frames closer in sequence are not loop candidates [frames] ([1.0, 1e+05])
    min_index_gap: 10
    # loop search radius right after a closure ... [m] ([0.0, 1000.0])
    base_radius_m: 5.0
    # ... growing with the travel since the last closure [m/m] ([0.0, 1.0])
    radius_per_m: 0.02
    # largest loop search radius [m] ([0.0, 1000.0])
    max_radius_m: 30.0
    # scan centres farther apart than this do not overlap [m] ([0.0, 1000.0])
    max_centre_distance_m: 15.0
    # loop candidates per frame [frames] ([0.0, 100.0])
    max_candidates: 3
    # candidates closer in index are one visit [frames] ([1.0, 1e+05])
    visit_gap: 10
    # prediction sigma of a loop match right after a closure ... [m] ([0.001, 100.0])
    base_sigma_translation_m: 0.3
    # ... growing with travel [m/m] ([0.0, 1.0])
    sigma_translation_per_m: 0.01
    # rotation sigma likewise ... [deg] ([0.001, 180.0])
    base_sigma_rotation_deg: 2.0
    # ... growing with travel [deg/m] ([0.0, 10.0])
    sigma_rotation_deg_per_m: 0.02
    # cap of the translation sigma [m] ([0.001, 1000.0])
    max_sigma_translation_m: 8.0
    # cap of the rotation sigma [deg] ([0.001, 180.0])
    max_sigma_rotation_deg: 15.0
    # a loop match must explain this share of the scan ([0.0, 1.0])
    min_inlier_ratio: 0.5
    # re-optimise the network when a closure corrects a frame by more than this [m] ([0.0, 100.0])
    reoptimise_correction_m: 0.2
    # ... solving the last this many frames, the others held (0: the whole network) [frames] ([0.0, 1e+08])
    local_solve_frames: 50
    # closures onto map frames no pass revisited solve the whole network, at most once per this travel ... [m] ([0.0, 1e+09])
    global_solve_spacing_m: 25.0
    # ... or once per this travel per frame in the network (constant solve cost per metre) [m/frame] ([0.0, 1e+06])
    global_solve_spacing_per_frame_m: 0.02
    # a large correction onto places revisited before solves the drive's frames since it last closed, not the whole network (true | false)
    local_large_corrections: true
    # a frame with a small closure takes the pose the closure gives it (true | false)
    snap_to_closures: false
    # above this prediction sigma a correlative search seeds the loop match [m] ([0.0, 1000.0])
    correlative_above_sigma_m: 0.3
    # ICP prediction sigma after the correlative search [m] ([0.001, 100.0])
    refine_sigma_translation_m: 0.2
    # and its rotation sigma [deg] ([0.001, 180.0])
    refine_sigma_rotation_deg: 1.5
    correlative:
      # correlative search: finest translation step and grid cell [m] ([0.005, 10.0])
      resolution_m: 0.2
      # likelihood field blur [m] ([0.001, 10.0])
      sigma_m: 0.2
      # branch-and-bound pyramid levels [count] ([1.0, 12.0])
      levels: 5
      # source points farther than this are left out [m] ([0.1, 1000.0])
      max_source_range_m: 40.0
      # the source is thinned to at most this many [points] ([1.0, 1e+05])
      max_source_points: 200
      # mean likelihood below this: no match ([0.0, 1.0])
      min_score: 0.45
      # the branch and bound stops after this many candidate scores, with the best found by then (0: never) [candidates] ([0.0, 1e+09])
      max_evaluations: 0
      # a candidate farther than distinct_m or distinct_rad from the best scoring this share of it makes the best ambiguous, no match (0: not searched) ([0.0, 1.0])
      distinct_ratio: 0.0
      # ... farther than this from the best [m] ([0.0, 1000.0])
      distinct_m: 1.0
      # ... or turned more than this [rad] ([0.0, 6.3])
      distinct_rad: 0.1
    # closures correcting the estimate by more than this wait for agreeing closures of other frames [m] ([0.0, 1000.0])
    group_above_correction_m: 0.5
    # agreeing closures needed [closures] ([1.0, 100.0])
    group_size: 3
    # pending closures older than this are dropped [frames] ([1.0, 1e+05])
    group_window_frames: 10
    # corrections agree within this ... [m] ([0.0, 100.0])
    group_tolerance_m: 0.5
    # ... and this [deg] ([0.0, 180.0])
    group_tolerance_deg: 2.0
  budget:
    # a frame that only revisits a map frame's place is no map frame itself (true | false)
    enabled: true
    # a frame its loop closures place this close to a map frame of an earlier pass ... [m] ([0.0, 100.0])
    radius_m: 2.5
    # ... and this close in heading is a revisit [deg] ([0.0, 180.0])
    heading_deg: 30.0
    # revisits of places that had this many passes of visitors already leave no link in the network [passes] ([0.0, 1e+06])
    visits_per_frame: 1
    # frames visiting a place with less travel than this between them are one pass [m] ([0.0, 1e+09])
    pass_gap_m: 30.0
    # no ghosts within at most this odometry path before a GPS window (gps_lead_sigma_m; frames read ahead that far) [m] ([0.0, 1e+09])
    gps_lead_m: 2000.0
    # revisit by the nearest map frame to where the closures place a frame (place grid), not only by the closure's own (true | false)
    by_place: true
    # after a ghost: ICP against this many nearest map frames, like the localizer ... [frames] ([0.0, 100.0])
    follow_frames: 2
    # ... within this distance ... [m] ([0.0, 100.0])
    follow_radius_m: 6.0
    # ... and heading of the prediction ... [deg] ([0.0, 180.0])
    follow_heading_deg: 45.0
    # ... with this prediction sigma ... [m] ([0.001, 100.0])
    follow_sigma_translation_m: 0.2
    # ... and this one in heading [deg] ([0.001, 180.0])
    follow_sigma_rotation_deg: 1.5
    # no ghosts where the chain of consecutive registrations into the next GPS window places a frame within this sigma [m] ([0.0, 1000.0])
    gps_lead_sigma_m: 0.2
    # a place whose map frame's position sigma (last whole solve, each visitor pass since independent) is above this ... [m] ([0.0, 1000.0])
    thin_sigma_m: 0.3
    # ... takes visitor passes beyond visits_per_frame, up to this many (<= visits_per_frame: off) [passes] ([0.0, 1e+06])
    thin_max_passes: 3
  dense:
    # register every remaining overlapping pair before the final solve (true | false)
    enabled: true
    # register, solve and repeat from the better poses [count] ([0.0, 20.0])
    passes: 2
    # pairs of frames closer than this ... [m] ([0.0, 1000.0])
    radius_m: 10.0
    # ... with scan centres closer than this [m] ([0.0, 1000.0])
    max_centre_distance_m: 15.0
    # at most this many per frame, one per visit [frames] ([0.0, 100.0])
    max_per_frame: 6
    # prediction sigma of the optimised poses [m] ([0.001, 100.0])
    sigma_translation_m: 0.2
    # rotation sigma likewise [deg] ([0.001, 180.0])
    sigma_rotation_deg: 2.0
  scan_adjustment:
    # after the final solve, fit the map frames' scans to each other directly (lines per cell, all poses at once) (true | false)
    enabled: true
    # square cells, each holding one piece of wall ... [m] ([0.05, 100.0])
    cell_size_m: 1.0
    # ... per normal direction over 180 deg [bins] ([1.0, 180.0])
    normal_bins: 8
    # a cell fewer frames saw holds no line [frames] ([2.0, 1e+05])
    min_frames_per_cell: 3
    # ... nor one with fewer points [points] ([3.0, 1e+05])
    min_points_per_cell: 6
    # at most this many frames per cell, spread over those that saw it (0: all) [frames] ([0.0, 1e+05])
    max_frames_per_cell: 0
    # a cell whose points lie farther from their line (RMS) is no straight wall [m] ([0.0, 10.0])
    max_line_rms_m: 0.06
    # one point's distance to its line, 1 sigma [m] ([1e-04, 10.0])
    point_sigma_m: 0.03
    # the laser's range sigma per point (with point_bearing_noise_deg; both 0: every point point_sigma_m) [m] ([0.0, 1.0])
    point_range_noise_m: 0.0
    # the laser's bearing sigma per point [deg] ([0.0, 5.0])
    point_bearing_noise_deg: 0.0
    # Cauchy kernel on the point residuals [sigma] ([0.1, 1000.0])
    robust_scale: 3.0
    # rounds of linearisation and damped solve per association of the points to cells [count] ([1.0, 1000.0])
    max_rounds: 15
    # the points go to cells this many times: at the solved map, then afresh at the adjusted one (more drift further) [count] ([1.0, 100.0])
    associations: 2
    # long lines: cells start this large and split in four while their points fit no line (0: fixed cells) [m] ([0.0, 1000.0])
    max_cell_size_m: 64.0
    # ... a cell is split when its points' RMS distance to their line exceeds this many of their own sigmas [sigma] ([0.5, 100.0])
    split_rms_sigmas: 1.2
    # a cell's points part into separate lines at gaps this wide along their normal [m] ([0.01, 100.0])
    offset_gap_m: 0.5
    # ... and at gaps this wide along their line, where no frame saw wall (0: never) [m] ([0.0, 100.0])
    along_gap_m: 0.0
    # ... or when one of this many equal pieces along the line lies off it (0, 1: no such test) ... [pieces] ([0.0, 100.0])
    split_pieces: 4
    # ... by more than this many of its mean's standard errors ... [sigma] ([0.5, 100.0])
    split_mean_sigmas: 3.0
    # ... plus this [m] ([0.0, 1.0])
    split_floor_m: 0.005
    # ... or when one piece's points trend across the line along it (a line tilted through two walls) (true | false)
    split_trend: true
    # each point's variance along its line's normal, not along its own noisy normal (true | false)
    variance_from_line: true
    # the normal bins' first edge from the x axis [deg] ([-180.0, 180.0])
    normal_bin_offset_deg: 0.0
    # long lines: each point binned by its first line's normal, in whichever of two binnings half a bin apart has its edges farther (true | false)
    staggered_bins: false
    # measure every return of each map frame (to the laser's max range) against the lines, not only the preprocessed points (true | false)
    use_returns: false
    # a return joins the nearest line within this many of its sigmas ... [sigma] ([0.5, 100.0])
    return_gate_sigmas: 3.0
    # ... and within this distance of the line's ends [m] ([0.0, 100.0])
    line_margin_m: 1.0
    # points and returns farther from their frame are left out [m] ([0.1, 1000.0])
    max_range_m: 1000.0
    # the registrations' share of their information in the adjustment (0: left out; the GPS and odometry stay) ([0.0, 1.0])
    registration_weight: 0.0
    # the odometry's share of its information in the adjustment (0: left out) ([0.0, 1.0])
    odometry_weight: 1.0
    # undo the adjustment when the registrations (left out of it) contradict it: their median Mahalanobis square against the adjusted map above this (chi-square 3 dof: median 2.37; 0: never) ([0.0, 1e+06])
    max_registration_d2: 11.0

gps:
  # weakest GGA fix quality accepted (rtk_fixed | rtk_float | dgps | gps)
  weakest_quality: rtk_float
  # fixes with a larger HDOP are not used ([0.1, 100.0])
  max_hdop: 2.0
  # fixes with fewer satellites are not used [count] ([0.0, 64.0])
  min_satellites: 5
  # 1-sigma horizontal error of an RTK fixed fix [m] ([1e-04, 100.0])
  sigma_rtk_fixed_m: 0.02
  # ... of an RTK float fix [m] ([1e-04, 100.0])
  sigma_rtk_float_m: 0.3
  # ... of a DGPS fix [m] ([1e-04, 100.0])
  sigma_dgps_m: 0.8
  # ... of a plain GPS fix [m] ([1e-04, 1000.0])
  sigma_gps_m: 3.0
  # fixes: each fix constrains a frame's position; poses: entry and exit window poses anchor their frames; paper: entry pose anchors, eq. (3)-(4) ties the exit to it (fixes | poses | paper)
  mode: fixes
  # GPS antenna position in the robot frame [x forward, y left] [m] (2 numbers [x, y])
  antenna_in_robot_m: [0.0, 0.0]
  # a fix farther in time from every map frame is not used [s] ([0.0, 60.0])
  max_time_to_frame_s: 2.5
  # fixes further apart start a new GPS window [s] ([0.0, 1e+06])
  window_gap_s: 20.0
  # a window must span this much travel to give a heading [m] ([0.0, 1000.0])
  min_window_extent_m: 2.0
  # fixes farther than this from their window's rigid fit to the odometry track are multipath [sigma] ([1.0, 1000.0])
  outlier_sigmas: 5.0
  # ... and farther than this [m] ([0.0, 1000.0])
  min_outlier_m: 0.5
  # Cauchy kernel on the GPS constraints (0: none, the fixes kept by the window test count in full) [sigma] ([0.0, 1000.0])
  robust_scale: 10.0

optimizer:
  # Lu-Milios re-linearisation rounds at most [count] ([1.0, 100.0])
  max_rounds: 10
  # converged when no pose moves more than this in a round ... [m] ([1e-12, 1.0])
  convergence_translation_m: 1e-06
  # ... nor turns more than this [rad] ([1e-14, 1.0])
  convergence_heading_rad: 1e-08
  # marginal covariance of every map frame (true | false)
  compute_covariances: true
  # CHOLMOD factorisation kind (auto: supernodal when the factor is dense) (simplicial | supernodal | auto)
  cholesky: simplicial
  # fill-reducing ordering of the poses (auto: AMD, METIS when AMD fills badly) (auto | amd | metis | nesdis)
  ordering: auto

self_check:
  # frames up to this many apart are neighbours [frames] ([1.0, 20.0])
  neighbour_span: 3
  # revisits: frames at least this far apart in sequence ... [frames] ([1.0, 1e+05])
  revisit_min_index_gap: 10
  # ... and along the path ... [m] ([0.0, 1e+05])
  revisit_min_path_m: 20.0
  # ... and at least this times their distance along the path ... ([1.0, 1000.0])
  revisit_path_ratio: 3.0
  # ... whose poses lie this close [m] ([0.1, 1000.0])
  revisit_max_distance_m: 5.0
  # revisits per frame, nearest first, one per earlier pass [frames] ([1.0, 100.0])
  revisit_max_per_frame: 3
  # a point farther than this from every point of the other scan has no correspondence [m] ([0.01, 100.0])
  correspondence_gate_m: 3.0
  # corresponding normals agree within this [deg] ([0.0, 90.0])
  max_normal_angle_deg: 45.0
  # fewer: the pair does not overlap [count] ([1.0, 1e+05])
  min_correspondences: 25
  # share of the later scan's points with a correspondence ([0.0, 1.0])
  min_overlap: 0.3
  # a pair whose weakest information is below this share of the strongest is degenerate ([0.0, 1.0])
  degeneracy_ratio: 0.002
  # fewer revisits: consistency not tested [pairs] ([0.0, 1e+06])
  min_revisit_pairs: 10
  # suspect when the revisit residual median exceeds this times the neighbour median ... ([1.0, 1000.0])
  max_revisit_ratio: 2.0
  # ... and the neighbour median plus this [m] ([0.0, 10.0])
  min_revisit_excess_m: 0.03
  # a revisit pair above this times the neighbour median counts as inconsistent (a figure only) ([1.0, 1000.0])
  inconsistent_pair_ratio: 4.0
  # suspect when the GPS residuals' RMS Mahalanobis distance exceeds this [sigma] ([0.1, 1e+06])
  max_gps_normalised_rms: 3.0
  # suspect when more neighbour pairs than this share are degenerate ([0.0, 1.0])
  max_degenerate_share: 0.5
  # suspect when a frame's own position sigma (sqrt(var x + var y)) exceeds this [m] ([0.001, 1e+06])
  max_frame_sigma_m: 0.8

output:
  # width of the map picture (0: none) [px] ([0.0, 20000.0])
  picture_width_px: 1600
