icp: {max_iterations: 30, metric: point_to_line}
network: {sequential: {long_gaps: [2, 5, 10]}}
gps: {weakest_quality: rtk_float, antenna_in_robot_m: [0.5, -0.2]}
