# The simulator (Yang et al. 2011, section 5.1): worlds, ray casting, laser, path,
# odometry and GPS models, whole drives. Pure algorithms: no files, no printing.
umbra_add_stage(sim
  SOURCES noise.cpp world.cpp grid.cpp raycast.cpp foliage.cpp movers.cpp laser_model.cpp path.cpp
          odometry_model.cpp gps_model.cpp drive.cpp pose_bound.cpp
  DEPS umbra_core umbra_geo)
