base: &b
  max_iterations: 20
icp: *b
icp2:
  <<: *b
