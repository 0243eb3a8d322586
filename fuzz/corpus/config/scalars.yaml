odometry:
  max_gap_s: 2.5e+0
output:
  picture_width_px: +800
network:
  loops:
    enabled: off
  dense:
    enabled: yes
