# umbra localizer configuration (build/bin/localizer --print-config)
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
  convergence_translation_m: 5e-04
  # ... and turns less than this [rad] ([1e-10, 1.0])
  convergence_rotation_rad: 5e-05
  # ... or when a step is shorter than this fraction of the estimate's own sigma [sigma] ([0.0, 1.0])
  convergence_sigma_fraction: 0.01
  # probe the cost this far along the weakest and strongest directions to measure real information (0: off) [m] ([0.0, 10.0])
  probe_step_m: 0.3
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

matching:
  # map frames tried per scan at most, nearest scan centre first [frames] ([1.0, 50.0])
  candidate_frames: 5
  # verified matches (against different frames) combined per scan at most (a re-acquisition combines at least recovery.min_agreeing_frames) [frames] ([1.0, 50.0])
  fuse_frames: 2
  # verified matches of one scan agree when their positions differ by less than this ... [m] ([0.0, 100.0])
  consistency_translation_m: 0.2
  # ... and their headings by less than this; a match the others contradict is dropped [rad] ([0.0, 3.2])
  consistency_rotation_rad: 0.035
  # no map frame centre this close to the scan centre: the scan is not matched; no map frame position this close to the predicted position: outside the map (lost) [m] ([0.1, 1000.0])
  max_centre_distance_m: 15.0
  # a match explaining less of the scan is not verified (the next frame is tried) ([0.0, 1.0])
  min_inlier_ratio: 0.3
  # a direction of a match's covariance with a larger 1-sigma (heading: 1 rad counts as 1 m) is unconstrained: left out when matches are compared and of the UKF update (ICP reports icp.unconstrained_sigma_m there, an untrusted match fusion.untrusted_sigma_m) [m] ([0.001, 1e+06])
  unobserved_sigma_m: 10.0
  # floor of the ICP prior's translation sigma (from the predicted covariance) [m] ([0.0, 100.0])
  min_prior_sigma_translation_m: 0.1
  # floor of the ICP prior's rotation sigma [rad] ([0.0, 3.2])
  min_prior_sigma_rotation_rad: 0.02
  # cap of the ICP prior's translation sigma (wider: the recovery search's job) [m] ([0.0, 100.0])
  max_prior_sigma_translation_m: 1.0
  # cap of the ICP prior's rotation sigma [rad] ([0.0, 3.2])
  max_prior_sigma_rotation_rad: 0.2
  # each map frame is matched together with this many neighbours on each side along its drive (0: alone) [frames] ([0.0, 50.0])
  submap_neighbours: 2
  # ... those within this distance of the frame [m] ([0.0, 1000.0])
  submap_max_distance_m: 8.0
  # ... their points only where no nearer frame has one in a cell of this size [m] ([0.001, 10.0])
  submap_cell_m: 0.1

ukf:
  # sigma point spread of the scaled unscented transform ([1e-04, 1.0])
  alpha: 1.0
  # prior knowledge of the distribution (2: Gaussian) ([0.0, 10.0])
  beta: 2.0
  # secondary scaling (the state dimension, 3 to 5, plus kappa must stay positive) ([-2.9, 100.0])
  kappa: 0.0
  # innovations with a larger squared Mahalanobis distance are rejected (3 dof: 11.34 = 99 %, 16.27 = 99.9 %) ([0.1, 1e+09])
  gate_chi2: 16.27

odometry_calibration:
  # odometry errors the UKF estimates beside the pose: none, the scale s (true distance = odometry distance (1 + s)), or s and a heading bias b (true turn = odometry turn + b ds) (none | scale | scale_and_heading_bias)
  states: scale_and_heading_bias
  # the odometry's scale error as calibrated (0.01: it reads 1 % short) ([-0.5, 0.5])
  initial_scale: 0.0
  # 1-sigma of that calibration at the start (0.03 = 3 %); the sigma along a direction the map does not constrain grows by about this much per metre until matches estimate the scale ([1e-06, 0.5])
  scale_sigma: 0.03
  # the odometry's heading drift per metre as calibrated [rad/m] ([-0.1, 0.1])
  initial_heading_bias_rad_per_m: 0.0
  # 1-sigma of that heading drift at the start [rad/m] ([1e-09, 0.1])
  heading_bias_sigma_rad_per_m: 0.002
  # the scale may change (load, tyre pressure): its sigma grows by this over 1 km, with the square root of the distance [1/sqrt(km)] ([0.0, 1.0])
  scale_random_walk_per_sqrt_km: 0.002
  # ... and the heading bias's sigma by this [rad/m/sqrt(km)] ([0.0, 0.1])
  heading_bias_random_walk_rad_per_m_per_sqrt_km: 2e-04

fusion:
  # prediction between scans: the odometry's relative pose (eq. 5 for arc-shaped steps), or eq. 5 from ds, dr (relative_pose | arc)
  process_model: relative_pose
  # the ICP covariance times this is the UKF's measurement noise ([0.001, 1e+06])
  measurement_covariance_scale: 4.0
  # uncertainty of a map frame's position, added to every match's noise (with the frame's covariance) [m] ([0.0, 100.0])
  map_sigma_translation_m: 0.03
  # ... and of its heading [rad] ([0.0, 3.2])
  map_sigma_rotation_rad: 0.006
  # measurement noise of an untrusted match (section 2's tests failed): very large (above matching.unobserved_sigma_m, nothing of it is fused) [m] ([1.0, 1e+09])
  untrusted_sigma_m: 1000.0
  # ... and of its heading [rad] ([1.0, 1e+09])
  untrusted_sigma_rad: 1000.0
  # a match constraining a direction where the prediction's 1-sigma is above this ... [m] ([0.0, 1e+06])
  new_direction_sigma_m: 0.25
  # ... and moving the estimate along it by more than this many of those sigmas ... ([0.0, 1e+06])
  new_direction_max_sigmas: 2.0
  # ... must combine this many agreeing map frames, or that direction is left out of the update [frames] ([1.0, 50.0])
  new_direction_min_frames: 2
  # scans in a row without an accepted match before the status is lost [scans] ([1.0, 1e+06])
  lost_after_scans: 25
  # position 1-sigma above this: lost [m] ([0.01, 1e+06])
  lost_sigma_m: 1.0
  # scans with a larger share of NaN / invalid ranges are not matched (the filter only predicts) ([0.0, 1.0])
  max_invalid_beam_ratio: 0.0
  # matchable scans that must each verify after a re-acquisition jump before the status is matched [scans] ([1.0, 1000.0])
  confirm_scans: 3
  # scans that fail to confirm a re-acquisition jump, at most; one more and the jump is undone [scans] ([0.0, 1000.0])
  probation_max_misses: 1
  # scans with fewer preprocessed points are not matched [points] ([1.0, 1e+05])
  min_scan_points: 20

recovery:
  correlative:
    # correlative search: finest translation step and grid cell [m] ([0.005, 10.0])
    resolution_m: 0.1
    # likelihood field blur [m] ([0.001, 10.0])
    sigma_m: 0.15
    # branch-and-bound pyramid levels [count] ([1.0, 12.0])
    levels: 5
    # source points farther than this are left out [m] ([0.1, 1000.0])
    max_source_range_m: 20.0
    # the source is thinned to at most this many [points] ([1.0, 1e+05])
    max_source_points: 200
    # mean likelihood below this: no match ([0.0, 1.0])
    min_score: 0.6
    # the branch and bound stops after this many candidate scores, with the best found by then (0: never) [candidates] ([0.0, 1e+09])
    max_evaluations: 0
    # a candidate farther than distinct_m or distinct_rad from the best scoring this share of it makes the best ambiguous, no match (0: not searched) ([0.0, 1.0])
    distinct_ratio: 0.0
    # ... farther than this from the best [m] ([0.0, 1000.0])
    distinct_m: 1.0
    # ... or turned more than this [rad] ([0.0, 6.3])
    distinct_rad: 0.1
  # the map's points are thinned to one per cell for the search [m] ([0.01, 10.0])
  cloud_cell_m: 0.1
  # fewer map points around the prediction: no search on this scan [points] ([1.0, 1e+06])
  min_reference_points: 50
  # first search window, +- about the dead-reckoned prediction [m] ([0.01, 1000.0])
  start_translation_m: 1.0
  # first rotation window, +- [rad] ([0.001, 3.2])
  start_rotation_rad: 0.25
  # window factor after each failed round ([1.01, 10.0])
  growth: 2.0
  # widest translation window, +- [m] ([0.01, 1000.0])
  max_translation_m: 8.0
  # widest rotation window, +- [rad] ([0.001, 3.2])
  max_rotation_rad: 3.141592653589793
  # wider rotation windows are split into parts searched on successive scans (one search per scan) [rad] ([0.001, 3.2])
  max_rotation_per_search_rad: 0.5
  # cap of the translation window once grown by the lever arm of the heading hypotheses [m] ([0.01, 1000.0])
  max_window_m: 16.0
  # a search that went this far from where it began takes a new anchor [m] ([0.0, 1e+06])
  reanchor_distance_m: 50.0
  # the map grid of a search is built this much wider than it needs and kept for the next searches [m] ([0.0, 1000.0])
  grid_margin_m: 3.0
  # the map grid's memory is reserved at load time for search windows up to this (+-); wider ones allocate [m] ([0.0, 1000.0])
  grid_reserve_window_m: 4.0
  # a kept map grid is searched while it holds the map this far about every pose of the window, else rebuilt [m] ([0.0, 1000.0])
  grid_min_source_reach_m: 10.0
  # a new search first verifies the prediction itself (ICP with the re-acquisition tests, no grid) (true | false)
  probe_prediction: true
  # a search that computed at most this many candidate scores verifies its hit on the same scan (else the next) [scores] ([0.0, 1e+09])
  verify_at_once_max_evaluations: 3000
  # ICP prior sigma about a correlative hit [m] ([0.001, 100.0])
  refine_sigma_translation_m: 0.2
  # ... and its rotation [rad] ([1e-04, 3.2])
  refine_sigma_rotation_rad: 0.03
  # a re-acquisition must explain this much of the scan (with ICP trusted) ([0.0, 1.0])
  min_inlier_ratio: 0.6
  # verified map frames that must agree on a re-acquisition (fewer when fewer are in reach) [frames] ([1.0, 50.0])
  min_agreeing_frames: 2
  # a re-acquired pose must be this well constrained (ICP 1-sigma) in every direction ... [m] ([0.001, 100.0])
  max_sigma_translation_m: 0.25
  # ... and in heading [rad] ([1e-04, 3.2])
  max_sigma_rotation_rad: 0.02

map_wide:
  correlative:
    # correlative search: finest translation step and grid cell [m] ([0.005, 10.0])
    resolution_m: 0.2
    # likelihood field blur [m] ([0.001, 10.0])
    sigma_m: 0.2
    # branch-and-bound pyramid levels [count] ([1.0, 12.0])
    levels: 6
    # source points farther than this are left out [m] ([0.1, 1000.0])
    max_source_range_m: 20.0
    # the source is thinned to at most this many [points] ([1.0, 1e+05])
    max_source_points: 200
    # mean likelihood below this: no match ([0.0, 1.0])
    min_score: 0.6
    # the branch and bound stops after this many candidate scores, with the best found by then (0: never) [candidates] ([0.0, 1e+09])
    max_evaluations: 250000
    # a candidate farther than distinct_m or distinct_rad from the best scoring this share of it makes the best ambiguous, no match (0: not searched) ([0.0, 1.0])
    distinct_ratio: 0.9
    # ... farther than this from the best [m] ([0.0, 1000.0])
    distinct_m: 1.0
    # ... or turned more than this [rad] ([0.0, 6.3])
    distinct_rad: 0.1
  # failed widest rounds of the recovery about the prediction before the search over the whole map begins (0: never) [rounds] ([0.0, 1000.0])
  after_widest_rounds: 1
  # share of the searching scans the map-wide search takes once due (the rest: the recovery about the prediction) ([0.0, 1.0])
  scan_share: 0.5
  # the map frames' positions are thinned to search centres this far apart (each axis) [m] ([0.1, 1000.0])
  centre_spacing_m: 4.0
  # each centre is searched +- this over all headings (a vehicle within window_m - centre_spacing_m of a map frame is covered) [m] ([0.1, 1000.0])
  window_m: 6.0
  # the first ring: centres within this of the prediction [m] ([0.1, 1e+06])
  first_ring_m: 16.0
  # each next ring reaches this many times as far ([1.01, 100.0])
  ring_growth: 2.0
  # the heading circle of a centre is searched in parts of at most this half-width (above pi: one part), each part's best hit verified [rad] ([0.01, 3.2])
  part_half_width_rad: 3.2
  # one scan's piece scores at most about this many top-level candidates (a part that needs more is sliced) [candidates] ([1.0, 1e+08])
  max_candidates_per_scan: 12000
  # matchable scans that must confirm a map-wide hit beyond recovery.max_translation_m of the prediction (fusion.confirm_scans for others) [scans] ([1.0, 10000.0])
  confirm_scans: 10
  # share of the centres taken by their look (the not yet searched centre whose map frames' ranges look most like the scan's) instead of ring by ring (0: rings only) ([0.0, 1.0])
  place_share: 0.5
  place:
    # a look counts the points' ranges from this ... [m] ([0.0, 1000.0])
    min_range_m: 0.5
    # ... to this, in 16 log-spaced bins [m] ([0.01, 10000.0])
    max_range_m: 80.0

tracking_search:
  # where tracking ICP does not verify, search the prediction's uncertainty and refine by ICP (true | false)
  enabled: true
  correlative:
    # correlative search: finest translation step and grid cell [m] ([0.005, 10.0])
    resolution_m: 0.1
    # likelihood field blur [m] ([0.001, 10.0])
    sigma_m: 0.15
    # branch-and-bound pyramid levels [count] ([1.0, 12.0])
    levels: 4
    # source points farther than this are left out [m] ([0.1, 1000.0])
    max_source_range_m: 15.0
    # the source is thinned to at most this many [points] ([1.0, 1e+05])
    max_source_points: 150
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
  # search window: this many of the prediction's 1-sigmas, +- [sigma] ([0.0, 100.0])
  window_sigmas: 3.0
  # ... at least this, +- [m] ([0.0, 100.0])
  min_translation_m: 0.5
  # ... at most this, +- [m] ([0.0, 100.0])
  max_translation_m: 2.0
  # rotation window at least this, +- [rad] ([0.0, 3.2])
  min_rotation_rad: 0.05
  # ... at most this, +- [rad] ([0.0, 3.2])
  max_rotation_rad: 0.2
  # ICP prior sigma about the search's hit [m] ([0.001, 100.0])
  refine_sigma_translation_m: 0.2
  # ... and its rotation [rad] ([1e-04, 3.2])
  refine_sigma_rotation_rad: 0.03

heading_search:
  # start without heading: the heading circle is searched in parts of at most this half-width, one per scan [rad] ([0.01, 3.2])
  part_half_width_rad: 0.8
  # translation window: this many 1-sigmas of the start position (plus the path since times the half-width) ([0.0, 100.0])
  position_sigmas: 3.0
  # ... at least this, +- [m] ([0.01, 1000.0])
  min_translation_m: 1.5
  # ... at most this, +- [m] ([0.01, 1000.0])
  max_translation_m: 12.0
  # the map grid about the start position is built this much wider than a search needs and kept (one build, searches on the next scans) [m] ([0.0, 1000.0])
  grid_margin_m: 3.0
  # one scan's search scores at most about this many top-level candidates; a part that needs more is searched in slices over scans [candidates] ([1.0, 1e+08])
  max_candidates_per_scan: 12000
  # a heading hit must also meet recovery.max_sigma_translation_m / _rotation_rad (off: not degenerate is enough) (true | false)
  bounded_covariance: false
  # a fix farther than this many 1-sigmas from an unconfirmed heading hit undoes it ... ([0.1, 1000.0])
  fix_gate_sigmas: 4.0
  # ... and farther than this [m] ([0.0, 1000.0])
  fix_gate_min_m: 1.0
  # heading 1-sigma reported while the heading is unknown (status initializing) [rad] ([0.01, 10.0])
  unknown_heading_sigma_rad: 1.8137993642342178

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

gps_init:
  # accepted fixes needed before the start [fixes] ([2.0, 10000.0])
  min_fixes: 3
  # the heading fit uses the first this many fixes at most [fixes] ([2.0, 10000.0])
  max_fixes: 30
  # the odometry track must span this much [m] ([0.0, 10000.0])
  min_extent_m: 3.0
  # fit residual (RMS) above this: wait for more fixes [m] ([0.0, 1000.0])
  max_rms_m: 0.25
  # a fix this far from the consensus of the others is left out of the start (multipath) [m] ([0.01, 1000.0])
  outlier_m: 1.0
  # GPS antenna position in the robot frame [x forward, y left] [m] (2 numbers [x, y])
  antenna_in_robot_m: [0.0, 0.0]
  # inflates the fit's covariance (odometry errors over the window) ([0.01, 1e+06])
  covariance_scale: 4.0
  # floor of the start's position sigma [m] ([0.0, 100.0])
  min_sigma_translation_m: 0.05
  # floor of the start's heading sigma [rad] ([0.0, 3.2])
  min_sigma_rotation_rad: 0.01
  # before the fit is ready, a tentative one (the heading reported while initializing, the first searched) once two fixes span this much track [m] ([0.0, 10000.0])
  guess_min_extent_m: 1.0

initial_pose:
  # 1-sigma of an --initial-pose / --initial-pose-xy position [m] ([0.001, 1000.0])
  sigma_translation_m: 0.5
  # ... and of its heading [rad] ([1e-04, 3.2])
  sigma_rotation_rad: 0.1

compare:
  # --compare-map-matching: ICP prior sigma about the last match moved by odometry [m] ([0.001, 100.0])
  prior_sigma_translation_m: 0.3
  # ... and its rotation [rad] ([1e-04, 3.2])
  prior_sigma_rotation_rad: 0.05
