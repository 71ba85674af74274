# The S-shape walls in the map: a path-following course with bends (Figs. 6.5, 6.16).
map: course.yaml
start: [-2.2, -2.0, 0.0]
goal: [3.2, -0.5, 0.0]
obstacles: []
