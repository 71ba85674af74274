# Headless scenarios: rosrun omni_nav run_scenarios cfg/scenarios/thesis_obstacles.yaml
# Each entry: robot, world (maps/world_NAME.yaml or a path), optional start/goal
# (default: the world's), stack (none | thesis | improved), kp, ki, timeout.
defaults: {kp: 2.0, timeout: 60.0}
scenarios:
  - {name: omni single obstacle, robot: omni, world: single_obstacle, stack: improved}
  - {name: omni U-shape, robot: omni, world: u_shape, stack: improved}
  - {name: omni S-shape, robot: omni, world: s_shape, stack: improved}
  - {name: mecanum single obstacle, robot: mecanum, world: single_obstacle, stack: improved}
  - {name: mecanum U-shape, robot: mecanum, world: u_shape, stack: improved}
  - {name: mecanum S-shape, robot: mecanum, world: s_shape, stack: improved}
  - {name: 'mecanum S-shape, thesis VFH', robot: mecanum, world: s_shape, stack: thesis, timeout: 30.0}
  - {name: omni step (Table 5.4), robot: omni, world: arena, stack: none,
     start: [0.8512, -2.5971, -1.5089], goal: [3.1, 0.1, 0.9389]}
