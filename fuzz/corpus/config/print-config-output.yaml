output:
  # width of the map picture (0: none) [px] ([0.0, 20000.0])
  picture_width_px: 1600
