umbra_add_stage(viz
  SOURCES image.cpp raster.cpp font.cpp ticks.cpp axes.cpp legend.cpp canvas2d.cpp time_series.cpp figure.cpp
  DEPS umbra_core)
