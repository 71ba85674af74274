# The empty arena.
map: arena.yaml
start: [0.8512, -2.5971, -1.5089]
goal: [3.1, 0.1, 0.9389]
obstacles: []
