# Footprint of the omni robot for move_base costmaps (Table 3.1: 0.64 x 0.64 m).
global_costmap: {footprint: [[0.32, 0.32], [-0.32, 0.32], [-0.32, -0.32], [0.32, -0.32]]}
local_costmap: {footprint: [[0.32, 0.32], [-0.32, 0.32], [-0.32, -0.32], [0.32, -0.32]]}
