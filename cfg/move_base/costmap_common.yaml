# Shared by the global and local costmaps of planner:=move_base.
inflation_layer: {inflation_radius: 0.55, cost_scaling_factor: 10.0}
obstacle_layer:
  observation_sources: scan
  scan: {sensor_frame: laser, data_type: LaserScan, topic: /scan, marking: true, clearing: true,
         obstacle_range: 5.0, raytrace_range: 6.0, inf_is_valid: true}
