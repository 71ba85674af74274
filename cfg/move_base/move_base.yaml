# A standard, minimal move_base for planner:=move_base (untested here: Debian has no move_base).
# omni_nav uses only its make_plan service and its local costmap; its own controller is unused.
base_global_planner: global_planner/GlobalPlanner
base_local_planner: base_local_planner/TrajectoryPlannerROS
controller_frequency: 5.0
planner_frequency: 0.0
recovery_behavior_enabled: false
clearing_rotation_allowed: false
GlobalPlanner:
  use_dijkstra: true
  use_quadratic: true
  use_grid_path: false
  allow_unknown: true
  lethal_cost: 253
  neutral_cost: 50
  cost_factor: 3.0
  orientation_mode: 1
  default_tolerance: 0.5
