icp:
  max_iteration: 30
