---
icp:
  max_iterations:
...
