umbra_add_stage(optimization
  SOURCES robust_kernel.cpp constraints.cpp pose_graph.cpp gauge.cpp block_matrix.cpp
          normal_equations.cpp marginals.cpp marginals_sandwich.cpp
          sparse_solver.cpp lu_milios.cpp
          scan_adjustment.cpp scan_cells.cpp scan_cost.cpp scan_line_fit.cpp scan_line_terms.cpp
          scan_returns.cpp scan_world.cpp
  DEPS umbra_core
  PRIVATE_DEPS CHOLMOD::CHOLMOD)
