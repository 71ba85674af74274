# GlobalPlanner of both move_base modes (its make_plan service, and move_base's own planning).
GlobalPlanner:
  use_dijkstra: true
  use_quadratic: true
  use_grid_path: false
  allow_unknown: true
  lethal_cost: 253
  neutral_cost: 50
  cost_factor: 3.0
  orientation_mode: 1
  default_tolerance: 0.0      # a goal in an obstacle fails (make_plan requests bring their own tolerance)
