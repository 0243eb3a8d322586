# street.yaml -- the synthetic street of Yang et al. 2011, section 5.1 (Figs. 9-13):
# buildings (polygons) along both sides of a street, tree trunks (circles) and foliage
# along it, a vehicle on a waved curve, GPS blocked between the entry and the exit.
#
#   build/bin/simulate --world config/worlds/street.yaml --out DIR [--seed N]
#
# writes DIR/street-map.log.gz, street-loc.log.gz, street-map.gt.tum, street-loc.gt.tum
# and street.origin, laid out like ../shared/datasets (see its README.md).
#
# Frames: x east, y north, metres from `origin`; headings counter-clockwise from east.
# Every key is checked: an unknown key or an out-of-range value stops the simulator
# with the file, the line and the key. Sensor keys left out take the values shown here
# (they are the defaults); drive keys' defaults are given in their comments.

# Names the output files: NAME-map.log.gz, NAME-loc.log.gz, NAME.origin.
name: street

# Geodetic origin of the east/north frame (WGS84). A realistic place: near the Xuhui
# campus of Shanghai Jiao Tong University, where the paper's vehicle was built. The
# street itself is synthetic. Altitude is above the ellipsoid.
origin:
  latitude_deg: 31.2005
  longitude_deg: 121.4310
  altitude_m: 14.0

# The laser: the paper's SICK LMS 291 (80 m, 180 degrees at 0.5 degree: 361 beams from
# -90 degrees, both ends included) with its Gaussian noise of 4 cm and 0.2 degree.
# A beam that hits nothing is written as max_range_m + no_return_margin_m (81.91 m:
# readers take any range >= max_range_m as "no return").
laser:
  max_range_m: 80.0        # [0.1, 1000] m
  fov_deg: 180.0           # [0.1, 360] deg, a whole number of resolution_deg
  resolution_deg: 0.5      # [0.01, 10] deg
  range_noise_m: 0.04      # [0, 1] m, one sigma
  angle_noise_deg: 0.2     # [0, 5] deg, one sigma
  no_return_margin_m: 1.91 # [0, 100] m

# Where the laser sits on the vehicle (robot origin: middle of the rear axle; x forward,
# y left). Applied in the ray casting and written as the PARAM robot_frontlaser_* lines.
mounting:
  x_m: 0.0       # [-20, 20] m
  y_m: 0.0       # [-20, 20] m
  yaw_deg: 0.0   # [-180, 180] deg

# Wheel odometry, eq. (5): per step a distance ds and a turn dr, measured with a fixed
# scale error, a fixed turn bias per metre and zero-mean noise whose variance grows
# with the distance and the turn. Accumulated from 0 0 0 in the odometer's own frame.
odometry:
  scale_error: 0.01                # [-0.5, 0.5]: measured ds = (1 + scale_error) ds
  turn_bias_rad_per_m: 5.0e-5      # [-0.1, 0.1] rad/m, + = counter-clockwise
  ds_variance_m2_per_m: 1.0e-4     # [0, 1] m^2 per metre driven
  ds_variance_m2_per_rad: 1.0e-4   # [0, 1] m^2 per radian turned
  dr_variance_rad2_per_m: 1.0e-6   # [0, 1] rad^2 per metre driven
  dr_variance_rad2_per_rad: 1.0e-4 # [0, 1] rad^2 per radian turned
  step_m: 0.05                     # [0.001, 1] m, integration step along the path

# GPS: one GGA fix per 1/rate_hz, from the first scan on. Inside a drive's entry and
# exit windows the receiver has an RTK fix (`fix`); in between it reports quality 0
# with no position (`blocked`), as under the buildings of the paper's Fig. 16.
gps:
  rate_hz: 1.0              # [0.01, 100] Hz
  sigma_horizontal_m: 0.02  # [0, 100] m, one sigma per axis (east, north)
  sigma_vertical_m: 0.03    # [0, 100] m
  minute_decimals: 5        # [1, 8]: ddmm.mmmmm in the log (1e-5 minute ~ 1.9 cm)
  fix:
    quality: 4              # [1, 8]: 1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float
    satellites: 12          # [0, 99]
    hdop: 0.8               # [0, 99.9]
  blocked:                  # quality 0, latitude and longitude 0
    satellites: 2           # [0, 99]
    hdop: 99.9              # [0, 99.9]

# The two drives over the same street. Each follows its path (waypoints joined by
# straight lines, corners rounded by arcs of corner_radius_m, then offset to the left
# by lateral_offset_m + amplitude_m * sin(2 pi u / wavelength_m + phase_deg), u the
# distance along the base line) at its speed profile ([arc length m, speed m/s] knots,
# linear in between, constant beyond). The laser scans at laser_rate_hz from
# start_time_s on; the drive ends with the path. GPS windows: RTK fixes over the
# first gps_entry_m and the last gps_exit_m metres of the path (0: none).
# Defaults: start_time_s 100, laser_rate_hz 3, gps_entry_m 15, gps_exit_m 15 (map) /
# 0 (loc), speed_profile [[0, 3.0]], corner_radius_m 10, lateral_offset_m 0, wave
# amplitude_m 0, wavelength_m 100, phase_deg 0. |lateral_offset_m| + amplitude_m must
# stay below corner_radius_m. A path with `closed: true` is a loop (every corner
# rounded, the first too) driven `laps` times round (default 1; see cityloop.yaml).
# A drive's `gps_faults` (float fixes, multipath jumps, dropouts) are documented in
# street-gps-faults.yaml, moving objects (`movers:`) in street-movers.yaml; both build
# on this file with `base: street.yaml` (its keys replace this file's, maps merge).
drives:
  # Mapping drive: east along the street in the right-hand lane, ~1 km, GPS at the
  # entry and the exit (defaults: gps_entry_m 15, gps_exit_m 15). About one scan per
  # metre, like the paper's mapping runs. Dead reckoning drifts by metres at the end.
  map:
    start_time_s: 100.0
    laser_rate_hz: 3.0
    gps_entry_m: 15.0
    gps_exit_m: 15.0
    speed_profile: [[0, 2.0], [40, 3.5], [500, 4.0], [900, 3.0], [1000, 2.0]]
    path:
      waypoints: [[-5, 0], [380, 0], [700, 90], [1005, 90]]
      corner_radius_m: 80.0
      lateral_offset_m: -1.75
      wave: {amplitude_m: 1.2, wavelength_m: 90.0, phase_deg: 0.0}
  # Localization drive: the same street, same direction, another line through it (a
  # different offset, amplitude, wavelength and phase) and speed; GPS at the entry
  # only (defaults: gps_entry_m 15, gps_exit_m 0).
  loc:
    start_time_s: 100.0
    laser_rate_hz: 5.0
    gps_entry_m: 15.0
    gps_exit_m: 0.0
    speed_profile: [[0, 2.5], [50, 3.2], [800, 3.5]]
    path:
      waypoints: [[-5, 0], [380, 0], [700, 90], [1005, 90]]
      corner_radius_m: 80.0
      lateral_offset_m: -1.0
      wave: {amplitude_m: 1.5, wavelength_m: 110.0, phase_deg: 90.0}

# The world, a horizontal slice at the laser's height. polygons: closed footprints
# (`closed: false` for walls and fences), points [x, y] in metres. circles: trunks and
# pillars (center, radius_m). foliage: a disc (center, radius_m) or a polygon (points)
# that returns a beam at a random depth with probability return_rate_per_m per metre
# crossed (default 0.5), so its returns change from scan to scan. The street runs
# along the centre line (0,0) - (380,0) - (700,90) - (1000,90): road +-7 m, parking
# lanes at +-5.6 m, trees at +-9.5 m, hedges at 11-12 m, facades 11-16 m; no
# buildings within 28 m of the two bends (cross streets).
geometry:
  polygons:
    # Buildings along both sides of the street (closed footprints; some with a recessed
    # entrance or a wing that comes forward).
    - {points: [[-41.89, 13.37], [-2.64, 13.37], [-2.64, 27.08], [-41.89, 27.08]]}
    - {points: [[0.98, 13.53], [23.76, 13.53], [23.76, 26.12], [0.98, 26.12]]}
    - {points: [[27.18, 12.13], [33.22, 12.13], [33.22, 13.63], [40.60, 13.63], [40.60, 34.94], [27.18, 34.94]]}
    - {points: [[50.26, 14.71], [70.98, 14.71], [70.98, 32.01], [50.26, 32.01]]}
    - {points: [[83.12, 15.54], [95.70, 15.54], [95.70, 18.04], [101.99, 18.04], [101.99, 15.54], [114.57, 15.54], [114.57, 28.47], [83.12, 28.47]]}
    - {points: [[127.85, 12.92], [145.28, 12.92], [145.28, 28.24], [127.85, 28.24]]}
    - {points: [[158.44, 11.01], [166.99, 11.01], [166.99, 12.51], [177.45, 12.51], [177.45, 31.84], [158.44, 31.84]]}
    - {points: [[182.44, 15.01], [195.59, 15.01], [195.59, 17.51], [202.17, 17.51], [202.17, 15.01], [215.32, 15.01], [215.32, 30.82], [182.44, 30.82]]}
    - {points: [[222.72, 14.39], [263.01, 14.39], [263.01, 27.03], [222.72, 27.03]]}
    - {points: [[270.10, 13.40], [282.54, 13.40], [282.54, 15.90], [288.76, 15.90], [288.76, 13.40], [301.19, 13.40], [301.19, 29.94], [270.10, 29.94]]}
    - {points: [[313.37, 13.94], [319.89, 13.94], [319.89, 15.44], [327.86, 15.44], [327.86, 29.19], [313.37, 29.19]]}
    - {points: [[337.15, 14.90], [352.00, 14.90], [352.00, 36.88], [337.15, 36.88]]}
    - {points: [[-44.07, -33.95], [-20.09, -33.95], [-20.09, -13.98], [-44.07, -13.98]]}
    - {points: [[-6.31, -30.10], [7.92, -30.10], [7.92, -12.77], [-6.31, -12.77]]}
    - {points: [[15.27, -33.34], [35.91, -33.34], [35.91, -13.50], [15.27, -13.50]]}
    - {points: [[48.52, -27.56], [68.65, -27.56], [68.65, -13.55], [48.52, -13.55]]}
    - {points: [[76.48, -27.13], [118.39, -27.13], [118.39, -14.60], [76.48, -14.60]]}
    - {points: [[131.14, -29.13], [149.77, -29.13], [149.77, -13.36], [139.53, -13.36], [139.53, -11.86], [131.14, -11.86]]}
    - {points: [[155.38, -34.51], [197.11, -34.51], [197.11, -15.60], [174.16, -15.60], [174.16, -14.10], [155.38, -14.10]]}
    - {points: [[210.23, -28.25], [232.47, -28.25], [232.47, -15.71], [210.23, -15.71]]}
    - {points: [[243.23, -29.61], [281.43, -29.61], [281.43, -13.02], [243.23, -13.02]]}
    - {points: [[288.15, -36.08], [313.75, -36.08], [313.75, -15.18], [288.15, -15.18]]}
    - {points: [[322.51, -30.02], [347.56, -30.02], [347.56, -14.62], [337.54, -14.62], [337.54, -17.12], [332.53, -17.12], [332.53, -14.62], [322.51, -14.62]]}
    - {points: [[406.30, 23.92], [432.02, 31.16], [428.71, 42.94], [402.98, 35.70]]}
    - {points: [[441.79, 30.23], [453.06, 33.40], [452.65, 34.84], [466.43, 38.72], [462.75, 51.81], [437.70, 44.76]]}
    - {points: [[473.38, 39.76], [493.68, 45.46], [488.75, 62.98], [468.46, 57.27]]}
    - {points: [[497.57, 47.46], [530.84, 56.82], [528.03, 66.82], [494.76, 57.46]]}
    - {points: [[536.88, 58.29], [559.23, 64.58], [555.71, 77.11], [533.35, 70.82]]}
    - {points: [[570.04, 66.89], [586.76, 71.59], [583.17, 84.34], [566.46, 79.64]]}
    - {points: [[589.91, 72.52], [607.19, 77.38], [602.75, 93.18], [585.46, 88.32]]}
    - {points: [[612.16, 80.19], [625.91, 84.06], [625.23, 86.47], [632.11, 88.40], [632.78, 85.99], [646.53, 89.86], [642.60, 103.84], [608.23, 94.17]]}
    - {points: [[653.91, 93.24], [668.82, 97.43], [663.48, 116.42], [648.57, 112.23]]}
    - {points: [[416.36, -17.96], [438.01, -11.87], [434.37, 1.06], [412.72, -5.02]]}
    - {points: [[448.69, -8.68], [464.89, -4.12], [461.80, 6.85], [445.60, 2.29]]}
    - {points: [[477.30, -2.15], [496.27, 3.18], [492.39, 16.95], [473.43, 11.61]]}
    - {points: [[500.00, 6.24], [520.68, 12.06], [517.82, 22.21], [509.55, 19.89], [510.23, 17.48], [506.09, 16.32], [505.41, 18.73], [497.14, 16.40]]}
    - {points: [[531.22, 9.62], [571.04, 20.82], [566.41, 37.28], [526.59, 26.08]]}
    - {points: [[580.46, 26.99], [620.24, 38.17], [616.38, 51.88], [594.51, 45.72], [594.10, 47.17], [576.20, 42.13]]}
    - {points: [[632.30, 34.86], [672.72, 46.23], [666.78, 67.35], [626.36, 55.98]]}
    - {points: [[729.07, 102.52], [738.61, 102.52], [738.61, 105.02], [743.39, 105.02], [743.39, 102.52], [752.94, 102.52], [752.94, 124.06], [729.07, 124.06]]}
    - {points: [[764.99, 105.57], [804.12, 105.57], [804.12, 116.57], [764.99, 116.57]]}
    - {points: [[818.00, 105.51], [833.69, 105.51], [833.69, 127.43], [818.00, 127.43]]}
    - {points: [[844.16, 104.96], [882.60, 104.96], [882.60, 126.29], [844.16, 126.29]]}
    - {points: [[887.46, 103.16], [892.88, 103.16], [892.88, 104.66], [899.50, 104.66], [899.50, 126.11], [887.46, 126.11]]}
    - {points: [[910.57, 102.88], [936.15, 102.88], [936.15, 121.78], [910.57, 121.78]]}
    - {points: [[944.07, 103.49], [983.24, 103.49], [983.24, 115.15], [944.07, 115.15]]}
    - {points: [[987.75, 105.27], [1004.75, 105.27], [1004.75, 126.08], [987.75, 126.08]]}
    - {points: [[1010.26, 105.38], [1026.67, 105.38], [1026.67, 125.33], [1010.26, 125.33]]}
    - {points: [[733.32, 63.39], [748.27, 63.39], [748.27, 74.12], [740.05, 74.12], [740.05, 75.62], [733.32, 75.62]]}
    - {points: [[761.38, 54.01], [798.09, 54.01], [798.09, 75.19], [761.38, 75.19]]}
    - {points: [[802.47, 62.75], [824.93, 62.75], [824.93, 77.46], [802.47, 77.46]]}
    - {points: [[831.96, 65.78], [857.52, 65.78], [857.52, 77.25], [831.96, 77.25]]}
    - {points: [[865.06, 58.82], [887.03, 58.82], [887.03, 74.18], [874.95, 74.18], [874.95, 75.68], [865.06, 75.68]]}
    - {points: [[894.84, 58.88], [935.53, 58.88], [935.53, 76.14], [913.15, 76.14], [913.15, 77.64], [894.84, 77.64]]}
    - {points: [[943.72, 56.09], [957.18, 56.09], [957.18, 75.42], [943.72, 75.42]]}
    - {points: [[960.21, 56.01], [980.57, 56.01], [980.57, 75.55], [960.21, 75.55]]}
    - {points: [[989.96, 54.90], [1005.54, 54.90], [1005.54, 74.58], [989.96, 74.58]]}
    - {points: [[1009.67, 64.09], [1034.75, 64.09], [1034.75, 76.77], [1009.67, 76.77]]}
    # Garden walls across some gaps between buildings, each with a gate (open polylines).
    - {closed: false, points: [[40.90, 14.13], [44.47, 14.13]]}
    - {closed: false, points: [[46.97, 14.13], [49.96, 14.13]]}
    - {closed: false, points: [[328.16, 15.94], [331.57, 15.94]]}
    - {closed: false, points: [[334.07, 15.94], [336.85, 15.94]]}
    - {closed: false, points: [[232.77, -16.21], [236.77, -16.21]]}
    - {closed: false, points: [[239.27, -16.21], [242.93, -16.21]]}
    - {closed: false, points: [[559.39, 65.14], [563.34, 66.25]]}
    - {closed: false, points: [[565.75, 66.93], [569.43, 67.96]]}
    - {closed: false, points: [[668.98, 98.00], [672.78, 99.07]]}
    - {closed: false, points: [[675.19, 99.74], [678.63, 100.71]]}
    - {closed: false, points: [[434.79, 0.66], [438.80, 1.79]]}
    - {closed: false, points: [[441.20, 2.47], [444.95, 3.52]]}
    - {closed: false, points: [[518.25, 21.81], [521.61, 22.76]]}
    - {closed: false, points: [[524.02, 23.44], [526.80, 24.22]]}
    - {closed: false, points: [[566.83, 36.88], [570.68, 37.96]]}
    - {closed: false, points: [[573.09, 38.64], [576.59, 39.63]]}
    - {closed: false, points: [[616.81, 51.48], [620.64, 52.56]]}
    - {closed: false, points: [[623.05, 53.23], [626.54, 54.22]]}
    - {closed: false, points: [[667.20, 66.95], [671.55, 68.17]]}
    - {closed: false, points: [[673.96, 68.85], [678.23, 70.05]]}
    - {closed: false, points: [[804.42, 106.07], [809.67, 106.07]]}
    - {closed: false, points: [[812.17, 106.07], [817.70, 106.07]]}
    - {closed: false, points: [[833.99, 106.01], [837.88, 106.01]]}
    - {closed: false, points: [[840.38, 106.01], [843.86, 106.01]]}
    - {closed: false, points: [[899.80, 105.16], [903.93, 105.16]]}
    - {closed: false, points: [[906.43, 105.16], [910.27, 105.16]]}
    - {closed: false, points: [[1026.97, 105.88], [1031.92, 105.88]]}
    - {closed: false, points: [[1034.42, 105.88], [1039.50, 105.88]]}
    - {closed: false, points: [[748.57, 73.62], [753.51, 73.62]]}
    - {closed: false, points: [[756.01, 73.62], [761.08, 73.62]]}
    - {closed: false, points: [[980.87, 75.05], [984.32, 75.05]]}
    - {closed: false, points: [[986.82, 75.05], [989.66, 75.05]]}
    - {closed: false, points: [[1035.05, 76.27], [1038.63, 76.27]]}
    - {closed: false, points: [[1041.13, 76.27], [1044.17, 76.27]]}
    # Parked cars in the parking lanes (static: they are in both drives).
    - {points: [[21.32, 4.70], [25.82, 4.70], [25.82, 6.50], [21.32, 6.50]]}
    - {points: [[100.26, 4.70], [104.76, 4.70], [104.76, 6.50], [100.26, 6.50]]}
    - {points: [[178.16, 4.70], [182.66, 4.70], [182.66, 6.50], [178.16, 6.50]]}
    - {points: [[226.63, 4.70], [231.13, 4.70], [231.13, 6.50], [226.63, 6.50]]}
    - {points: [[12.92, -6.50], [17.42, -6.50], [17.42, -4.70], [12.92, -4.70]]}
    - {points: [[51.88, -6.50], [56.38, -6.50], [56.38, -4.70], [51.88, -4.70]]}
    - {points: [[78.30, -6.50], [82.80, -6.50], [82.80, -4.70], [78.30, -4.70]]}
    - {points: [[135.71, -6.50], [140.21, -6.50], [140.21, -4.70], [135.71, -4.70]]}
    - {points: [[185.40, -6.50], [189.90, -6.50], [189.90, -4.70], [185.40, -4.70]]}
    - {points: [[252.41, -6.50], [256.91, -6.50], [256.91, -4.70], [252.41, -4.70]]}
    - {points: [[310.42, -6.50], [314.92, -6.50], [314.92, -4.70], [310.42, -4.70]]}
    - {points: [[477.58, 32.33], [481.91, 33.54], [481.42, 35.28], [477.09, 34.06]]}
    - {points: [[528.36, 46.61], [532.69, 47.83], [532.21, 49.56], [527.88, 48.34]]}
    - {points: [[579.08, 60.87], [583.41, 62.09], [582.92, 63.82], [578.59, 62.61]]}
    - {points: [[480.51, 21.52], [484.84, 22.73], [484.35, 24.47], [480.02, 23.25]]}
    - {points: [[536.55, 37.28], [540.88, 38.50], [540.39, 40.23], [536.06, 39.01]]}
    - {points: [[643.55, 67.37], [647.88, 68.59], [647.39, 70.32], [643.06, 69.10]]}
    - {points: [[784.09, 94.70], [788.59, 94.70], [788.59, 96.50], [784.09, 96.50]]}
    - {points: [[838.84, 94.70], [843.34, 94.70], [843.34, 96.50], [838.84, 96.50]]}
    - {points: [[919.89, 94.70], [924.39, 94.70], [924.39, 96.50], [919.89, 96.50]]}
    - {points: [[946.07, 94.70], [950.57, 94.70], [950.57, 96.50], [946.07, 96.50]]}
    - {points: [[782.41, 83.50], [786.91, 83.50], [786.91, 85.30], [782.41, 85.30]]}
    - {points: [[860.06, 83.50], [864.56, 83.50], [864.56, 85.30], [860.06, 85.30]]}
    - {points: [[956.26, 83.50], [960.76, 83.50], [960.76, 85.30], [956.26, 85.30]]}
  circles:
    # Tree trunks on the sidewalks, 9-10 m from the centre line.
    - {center: [-38.23, 9.54], radius_m: 0.20}
    - {center: [-21.30, 9.46], radius_m: 0.34}
    - {center: [-6.91, 9.22], radius_m: 0.23}
    - {center: [7.34, 9.35], radius_m: 0.28}
    - {center: [38.27, 9.61], radius_m: 0.22}
    - {center: [52.97, 9.20], radius_m: 0.17}
    - {center: [68.74, 9.42], radius_m: 0.33}
    - {center: [82.98, 9.34], radius_m: 0.31}
    - {center: [99.21, 9.67], radius_m: 0.29}
    - {center: [126.22, 9.45], radius_m: 0.24}
    - {center: [139.53, 9.70], radius_m: 0.22}
    - {center: [155.84, 9.37], radius_m: 0.31}
    - {center: [171.33, 9.26], radius_m: 0.32}
    - {center: [211.82, 9.57], radius_m: 0.27}
    - {center: [223.61, 9.71], radius_m: 0.20}
    - {center: [240.22, 9.42], radius_m: 0.22}
    - {center: [256.90, 9.47], radius_m: 0.29}
    - {center: [270.61, 9.80], radius_m: 0.25}
    - {center: [282.12, 9.78], radius_m: 0.29}
    - {center: [313.53, 9.70], radius_m: 0.18}
    - {center: [328.64, 9.74], radius_m: 0.19}
    - {center: [339.85, 9.66], radius_m: 0.34}
    - {center: [-39.94, -9.41], radius_m: 0.29}
    - {center: [-25.82, -9.64], radius_m: 0.33}
    - {center: [-11.79, -9.24], radius_m: 0.25}
    - {center: [4.82, -9.27], radius_m: 0.23}
    - {center: [19.57, -9.27], radius_m: 0.24}
    - {center: [58.38, -9.59], radius_m: 0.25}
    - {center: [71.82, -9.78], radius_m: 0.17}
    - {center: [82.91, -9.46], radius_m: 0.26}
    - {center: [98.12, -9.79], radius_m: 0.20}
    - {center: [110.91, -9.45], radius_m: 0.29}
    - {center: [123.49, -9.77], radius_m: 0.22}
    - {center: [140.29, -9.59], radius_m: 0.29}
    - {center: [151.69, -9.60], radius_m: 0.25}
    - {center: [167.37, -9.49], radius_m: 0.30}
    - {center: [182.49, -9.47], radius_m: 0.33}
    - {center: [193.92, -9.45], radius_m: 0.33}
    - {center: [208.11, -9.56], radius_m: 0.29}
    - {center: [221.65, -9.76], radius_m: 0.29}
    - {center: [234.38, -9.22], radius_m: 0.29}
    - {center: [248.03, -9.51], radius_m: 0.22}
    - {center: [264.15, -9.41], radius_m: 0.19}
    - {center: [278.65, -9.66], radius_m: 0.27}
    - {center: [294.02, -9.68], radius_m: 0.22}
    - {center: [306.91, -9.71], radius_m: 0.21}
    - {center: [321.02, -9.73], radius_m: 0.28}
    - {center: [350.84, -9.80], radius_m: 0.30}
    - {center: [410.85, 18.77], radius_m: 0.33}
    - {center: [427.24, 23.02], radius_m: 0.24}
    - {center: [440.00, 26.59], radius_m: 0.28}
    - {center: [456.11, 31.47], radius_m: 0.21}
    - {center: [469.62, 35.20], radius_m: 0.29}
    - {center: [483.10, 38.97], radius_m: 0.30}
    - {center: [494.63, 42.06], radius_m: 0.34}
    - {center: [519.76, 49.06], radius_m: 0.22}
    - {center: [534.87, 53.54], radius_m: 0.31}
    - {center: [545.69, 56.43], radius_m: 0.24}
    - {center: [574.37, 64.60], radius_m: 0.32}
    - {center: [586.55, 67.66], radius_m: 0.30}
    - {center: [598.01, 71.19], radius_m: 0.16}
    - {center: [613.89, 75.91], radius_m: 0.18}
    - {center: [628.07, 79.37], radius_m: 0.21}
    - {center: [644.27, 84.50], radius_m: 0.30}
    - {center: [660.66, 88.50], radius_m: 0.17}
    - {center: [413.62, -0.51], radius_m: 0.17}
    - {center: [427.63, 3.47], radius_m: 0.27}
    - {center: [443.78, 7.79], radius_m: 0.21}
    - {center: [456.20, 11.74], radius_m: 0.33}
    - {center: [471.04, 15.55], radius_m: 0.20}
    - {center: [496.51, 22.86], radius_m: 0.16}
    - {center: [508.28, 25.96], radius_m: 0.33}
    - {center: [538.17, 34.70], radius_m: 0.20}
    - {center: [552.54, 38.75], radius_m: 0.28}
    - {center: [564.75, 41.92], radius_m: 0.30}
    - {center: [580.13, 46.38], radius_m: 0.23}
    - {center: [591.64, 49.45], radius_m: 0.15}
    - {center: [604.51, 53.06], radius_m: 0.18}
    - {center: [620.04, 57.93], radius_m: 0.30}
    - {center: [632.29, 61.23], radius_m: 0.26}
    - {center: [644.35, 64.65], radius_m: 0.27}
    - {center: [670.92, 72.02], radius_m: 0.26}
    - {center: [730.77, 99.39], radius_m: 0.25}
    - {center: [745.63, 99.67], radius_m: 0.22}
    - {center: [760.64, 99.24], radius_m: 0.18}
    - {center: [790.40, 99.68], radius_m: 0.29}
    - {center: [802.43, 99.39], radius_m: 0.27}
    - {center: [813.54, 99.74], radius_m: 0.32}
    - {center: [824.65, 99.67], radius_m: 0.25}
    - {center: [840.35, 99.45], radius_m: 0.16}
    - {center: [853.34, 99.31], radius_m: 0.32}
    - {center: [864.53, 99.64], radius_m: 0.25}
    - {center: [875.89, 99.71], radius_m: 0.33}
    - {center: [903.99, 99.49], radius_m: 0.19}
    - {center: [919.84, 99.72], radius_m: 0.23}
    - {center: [946.38, 99.22], radius_m: 0.18}
    - {center: [958.75, 99.52], radius_m: 0.25}
    - {center: [972.16, 99.42], radius_m: 0.29}
    - {center: [987.95, 99.70], radius_m: 0.16}
    - {center: [1004.93, 99.63], radius_m: 0.34}
    - {center: [1017.47, 99.34], radius_m: 0.28}
    - {center: [1028.52, 99.57], radius_m: 0.33}
    - {center: [1043.74, 99.52], radius_m: 0.28}
    - {center: [735.72, 80.50], radius_m: 0.21}
    - {center: [748.62, 80.24], radius_m: 0.22}
    - {center: [764.20, 80.36], radius_m: 0.24}
    - {center: [778.69, 80.55], radius_m: 0.24}
    - {center: [790.45, 80.33], radius_m: 0.31}
    - {center: [804.61, 80.38], radius_m: 0.28}
    - {center: [830.34, 80.29], radius_m: 0.31}
    - {center: [847.14, 80.31], radius_m: 0.24}
    - {center: [861.96, 80.68], radius_m: 0.15}
    - {center: [873.20, 80.26], radius_m: 0.19}
    - {center: [890.08, 80.52], radius_m: 0.27}
    - {center: [906.45, 80.22], radius_m: 0.22}
    - {center: [922.08, 80.39], radius_m: 0.19}
    - {center: [936.15, 80.29], radius_m: 0.24}
    - {center: [951.02, 80.55], radius_m: 0.17}
    - {center: [964.27, 80.79], radius_m: 0.33}
    - {center: [979.80, 80.32], radius_m: 0.21}
    - {center: [1008.13, 80.57], radius_m: 0.30}
    - {center: [1022.64, 80.45], radius_m: 0.29}
    - {center: [1035.67, 80.43], radius_m: 0.33}
  foliage:
    # Low crowns around some trunks, bushes in gaps, hedges in front of buildings.
    - {center: [77.05, 17.71], radius_m: 2.05, return_rate_per_m: 0.45}
    - {center: [121.21, 18.54], radius_m: 2.08, return_rate_per_m: 0.69}
    - {center: [151.86, 15.92], radius_m: 2.00, return_rate_per_m: 0.49}
    - {center: [219.02, 18.01], radius_m: 2.45, return_rate_per_m: 0.42}
    - {center: [266.56, 17.39], radius_m: 2.37, return_rate_per_m: 0.50}
    - {center: [307.28, 16.40], radius_m: 1.92, return_rate_per_m: 0.63}
    - {center: [-38.23, 9.54], radius_m: 1.45, return_rate_per_m: 0.25}
    - {center: [-21.30, 9.46], radius_m: 1.83, return_rate_per_m: 0.49}
    - {center: [7.34, 9.35], radius_m: 1.41, return_rate_per_m: 0.46}
    - {center: [52.97, 9.20], radius_m: 1.54, return_rate_per_m: 0.55}
    - {center: [82.98, 9.34], radius_m: 1.44, return_rate_per_m: 0.24}
    - {center: [99.21, 9.67], radius_m: 1.74, return_rate_per_m: 0.32}
    - {center: [211.82, 9.57], radius_m: 1.81, return_rate_per_m: 0.20}
    - {center: [223.61, 9.71], radius_m: 1.97, return_rate_per_m: 0.21}
    - {center: [240.22, 9.42], radius_m: 1.24, return_rate_per_m: 0.27}
    - {center: [256.90, 9.47], radius_m: 1.81, return_rate_per_m: 0.31}
    - {points: [[11.20, 11.00], [19.82, 11.00], [19.82, 12.00], [11.20, 12.00]], return_rate_per_m: 0.81}
    - {points: [[107.65, 11.00], [121.39, 11.00], [121.39, 12.00], [107.65, 12.00]], return_rate_per_m: 1.28}
    - {points: [[230.63, 11.00], [244.02, 11.00], [244.02, 12.00], [230.63, 12.00]], return_rate_per_m: 0.65}
    - {center: [-13.20, -16.98], radius_m: 2.20, return_rate_per_m: 0.68}
    - {center: [11.59, -15.77], radius_m: 2.15, return_rate_per_m: 0.61}
    - {center: [42.21, -16.50], radius_m: 2.29, return_rate_per_m: 0.33}
    - {center: [72.56, -16.55], radius_m: 2.39, return_rate_per_m: 0.59}
    - {center: [124.77, -17.60], radius_m: 2.35, return_rate_per_m: 0.33}
    - {center: [203.67, -18.60], radius_m: 1.72, return_rate_per_m: 0.72}
    - {center: [284.79, -16.02], radius_m: 1.87, return_rate_per_m: 0.35}
    - {center: [318.13, -18.18], radius_m: 1.66, return_rate_per_m: 0.40}
    - {center: [-39.94, -9.41], radius_m: 1.29, return_rate_per_m: 0.45}
    - {center: [19.57, -9.27], radius_m: 1.45, return_rate_per_m: 0.51}
    - {center: [58.38, -9.59], radius_m: 1.85, return_rate_per_m: 0.31}
    - {center: [82.91, -9.46], radius_m: 1.68, return_rate_per_m: 0.53}
    - {center: [221.65, -9.76], radius_m: 1.91, return_rate_per_m: 0.32}
    - {center: [264.15, -9.41], radius_m: 1.31, return_rate_per_m: 0.31}
    - {points: [[-12.45, -12.00], [-3.36, -12.00], [-3.36, -11.00], [-12.45, -11.00]], return_rate_per_m: 1.39}
    - {points: [[81.88, -12.00], [106.37, -12.00], [106.37, -11.00], [81.88, -11.00]], return_rate_per_m: 0.60}
    - {points: [[226.62, -12.00], [250.85, -12.00], [250.85, -11.00], [226.62, -11.00]], return_rate_per_m: 0.71}
    - {points: [[332.48, -12.00], [349.00, -12.00], [349.00, -11.00], [332.48, -11.00]], return_rate_per_m: 1.11}
    - {center: [435.61, 35.29], radius_m: 2.28, return_rate_per_m: 0.62}
    - {center: [468.97, 42.55], radius_m: 2.08, return_rate_per_m: 0.65}
    - {center: [533.02, 60.55], radius_m: 1.70, return_rate_per_m: 0.38}
    - {center: [649.58, 93.83], radius_m: 2.29, return_rate_per_m: 0.58}
    - {center: [469.62, 35.20], radius_m: 2.18, return_rate_per_m: 0.55}
    - {center: [519.76, 49.06], radius_m: 1.98, return_rate_per_m: 0.44}
    - {center: [586.55, 67.66], radius_m: 1.94, return_rate_per_m: 0.34}
    - {center: [598.01, 71.19], radius_m: 1.39, return_rate_per_m: 0.35}
    - {center: [644.27, 84.50], radius_m: 1.48, return_rate_per_m: 0.55}
    - {points: [[415.89, 21.52], [439.15, 28.06], [438.88, 29.03], [415.62, 22.48]], return_rate_per_m: 0.75}
    - {points: [[521.92, 51.34], [532.13, 54.21], [531.86, 55.18], [521.65, 52.30]], return_rate_per_m: 1.15}
    - {center: [468.62, 5.65], radius_m: 2.41, return_rate_per_m: 0.71}
    - {center: [456.20, 11.74], radius_m: 1.42, return_rate_per_m: 0.37}
    - {center: [471.04, 15.55], radius_m: 1.87, return_rate_per_m: 0.35}
    - {center: [508.28, 25.96], radius_m: 1.35, return_rate_per_m: 0.41}
    - {center: [552.54, 38.75], radius_m: 1.87, return_rate_per_m: 0.38}
    - {center: [591.64, 49.45], radius_m: 1.66, return_rate_per_m: 0.46}
    - {center: [632.29, 61.23], radius_m: 1.48, return_rate_per_m: 0.42}
    - {center: [644.35, 64.65], radius_m: 1.59, return_rate_per_m: 0.47}
    - {points: [[467.90, 12.26], [483.34, 16.60], [483.07, 17.56], [467.63, 13.22]], return_rate_per_m: 1.21}
    - {points: [[598.52, 48.99], [618.67, 54.66], [618.40, 55.62], [598.25, 49.96]], return_rate_per_m: 0.87}
    - {center: [758.96, 105.52], radius_m: 2.08, return_rate_per_m: 0.50}
    - {center: [940.11, 105.88], radius_m: 2.19, return_rate_per_m: 0.77}
    - {center: [760.64, 99.24], radius_m: 1.64, return_rate_per_m: 0.39}
    - {center: [802.43, 99.39], radius_m: 1.56, return_rate_per_m: 0.28}
    - {center: [853.34, 99.31], radius_m: 1.65, return_rate_per_m: 0.32}
    - {center: [875.89, 99.71], radius_m: 1.30, return_rate_per_m: 0.35}
    - {center: [903.99, 99.49], radius_m: 2.01, return_rate_per_m: 0.59}
    - {center: [919.84, 99.72], radius_m: 1.27, return_rate_per_m: 0.47}
    - {center: [946.38, 99.22], radius_m: 1.98, return_rate_per_m: 0.54}
    - {center: [972.16, 99.42], radius_m: 1.29, return_rate_per_m: 0.51}
    - {center: [1004.93, 99.63], radius_m: 1.89, return_rate_per_m: 0.37}
    - {center: [1028.52, 99.57], radius_m: 1.33, return_rate_per_m: 0.34}
    - {points: [[753.59, 101.00], [774.43, 101.00], [774.43, 102.00], [753.59, 102.00]], return_rate_per_m: 0.83}
    - {points: [[884.81, 101.00], [893.11, 101.00], [893.11, 102.00], [884.81, 102.00]], return_rate_per_m: 1.03}
    - {points: [[1000.13, 101.00], [1018.97, 101.00], [1018.97, 102.00], [1000.13, 102.00]], return_rate_per_m: 1.29}
    - {center: [828.45, 74.46], radius_m: 2.37, return_rate_per_m: 0.42}
    - {center: [861.29, 74.25], radius_m: 2.18, return_rate_per_m: 0.42}
    - {center: [890.93, 71.18], radius_m: 2.23, return_rate_per_m: 0.50}
    - {center: [939.63, 73.14], radius_m: 2.21, return_rate_per_m: 0.35}
    - {center: [735.72, 80.50], radius_m: 1.40, return_rate_per_m: 0.58}
    - {center: [861.96, 80.68], radius_m: 2.12, return_rate_per_m: 0.43}
    - {center: [873.20, 80.26], radius_m: 2.17, return_rate_per_m: 0.36}
    - {center: [922.08, 80.39], radius_m: 1.64, return_rate_per_m: 0.28}
    - {center: [979.80, 80.32], radius_m: 1.22, return_rate_per_m: 0.49}
    - {center: [1008.13, 80.57], radius_m: 1.66, return_rate_per_m: 0.50}
    - {center: [1022.64, 80.45], radius_m: 1.47, return_rate_per_m: 0.34}
    - {points: [[771.45, 78.00], [791.88, 78.00], [791.88, 79.00], [771.45, 79.00]], return_rate_per_m: 0.65}
    - {points: [[864.40, 78.00], [887.16, 78.00], [887.16, 79.00], [864.40, 79.00]], return_rate_per_m: 1.44}
    - {points: [[977.92, 78.00], [995.05, 78.00], [995.05, 79.00], [977.92, 79.00]], return_rate_per_m: 1.40}
