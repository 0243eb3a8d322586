foliage:
  # remove clusters that look like foliage (true | false)
  enabled: true
  # laser range noise sigma: the jitter a smooth surface shows head-on [m] ([0.0, 1.0])
  range_noise_m: 0.03
  # laser bearing noise sigma: adds r tan(incidence) sigma to the expected jitter [deg] ([0.0, 5.0])
  bearing_noise_deg: 0.0
  # incidence angle at which tan(incidence) is capped [deg] ([0.0, 89.9])
  max_incidence_deg: 80.0
  # a cluster jittering or rough beyond this many times the expected jitter is foliage ... ([1.0, 100.0])
  max_noise_ratio: 3.0
  # ... and beyond this [m] ([0.0, 10.0])
  min_foliage_jitter_m: 0.08
  # a blob: spread across its principal axis above this ... [m] ([0.0, 100.0])
  min_blob_minor_spread_m: 0.15
  # ... and minor / major spread above this ... ([0.0, 1.0])
  min_blob_ratio: 0.6
  # ... and roughness at least this is foliage [m] ([0.0, 10.0])
  min_blob_roughness_m: 0.03
