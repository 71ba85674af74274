# Fig. 6.14b: the robot starts inside a U that opens away from the goal.
map: arena.yaml
start: [-0.5, -1.2, 0.0]
goal: [2.8, -1.2, 0.0]
obstacles:
  - {type: rectangle, center: [0.45, -1.2], size: [0.1, 2.0]}
  - {type: rectangle, center: [-0.35, -2.15], size: [1.7, 0.1]}
  - {type: rectangle, center: [-0.35, -0.25], size: [1.7, 0.1]}
