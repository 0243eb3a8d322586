normals:
  # neighbours on each side used for a point's line fit [points] ([1.0, 50.0])
  half_window: 3
  # neighbours farther than this from the point are not used [m] ([0.01, 100.0])
  max_neighbour_distance_m: 1.0
  # fewer neighbours: the point gets no normal and is dropped [points] ([1.0, 100.0])
  min_neighbours: 2
  # points whose line fit error exceeds this are dropped (high curvature, noise) [m] ([0.0, 10.0])
  max_fit_error_m: 0.075
