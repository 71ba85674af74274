# Fig. 6.14c: two staggered walls the robot weaves through.
map: arena.yaml
start: [-2.2, -2.0, 0.0]
goal: [3.2, -0.5, 0.0]
obstacles:
  - {type: rectangle, center: [-0.6, -1.9], size: [0.1, 3.0]}
  - {type: rectangle, center: [1.4, -0.1], size: [0.1, 3.0]}
