# Fig. 6.14b: the robot starts inside a U that opens away from the goal.
map: arena.yaml
start: [-0.5, -1.2, 0.0]
goal: [2.8, -1.2, 0.0]
obstacles:
  - {type: rectangle, center: [0.45, -1.2], size: [0.1, 1.6]}
  - {type: rectangle, center: [-0.3, -1.95], size: [1.6, 0.1]}
  - {type: rectangle, center: [-0.3, -0.45], size: [1.6, 0.1]}
