# planner:=move_base: a stock move_base serving make_plan and its local costmap to omni_nav's nodes.
# omni_nav uses only its make_plan service and its local costmap; its own controller is unused.
base_global_planner: global_planner/GlobalPlanner
base_local_planner: base_local_planner/TrajectoryPlannerROS
controller_frequency: 5.0
planner_frequency: 0.0
recovery_behavior_enabled: false
clearing_rotation_allowed: false
# make_plan service: never append an unreachable goal, never clear the costmaps on a call.
make_plan_add_unreachable_goal: false
make_plan_clear_costmap: false
