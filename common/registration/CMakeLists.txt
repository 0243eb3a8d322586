umbra_add_stage(registration SOURCES kdtree2d.cpp correspondences.cpp rigid_solve.cpp icp.cpp
  probe.cpp likelihood_grid.cpp correlative_matcher.cpp DEPS umbra_core)
