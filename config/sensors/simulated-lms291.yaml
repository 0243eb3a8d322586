# Sensor model of the simulated SICK LMS 291 (config/worlds/*.yaml, Yang et al. 2011
# section 5.1): 4 cm range noise and 0.2 degree bearing noise. Real SICK encoders have
# negligible bearing noise, which is the default; with this laser a far wall seen at a
# grazing angle jitters by r tan(incidence) 0.2 deg and must not be taken for foliage.
# Use with: mapper --config config/sensors/simulated-lms291.yaml ...
#           localizer --config config/sensors/simulated-lms291.yaml ...
clustering:
  range_noise_m: 0.04
foliage:
  range_noise_m: 0.04
  bearing_noise_deg: 0.2
# ICP weighs each point-to-line pair by the variance this noise gives its residual
# (range along the ray, range x bearing across it, both points).
icp:
  point_range_noise_m: 0.04
  point_bearing_noise_deg: 0.2
