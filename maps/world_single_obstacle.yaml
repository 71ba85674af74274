# Fig. 6.14a: one obstacle across the straight line from start to goal.
map: arena.yaml
start: [-2.0, -1.2, 0.0]
goal: [2.8, -1.2, 0.0]
obstacles:
  - {type: rectangle, center: [0.4, -1.2], size: [0.5, 0.8]}
