# Footprint of the mecanum robot for move_base costmaps (Table 3.1: 0.50 x 0.45 m).
global_costmap: {footprint: [[0.25, 0.225], [-0.25, 0.225], [-0.25, -0.225], [0.25, -0.225]]}
local_costmap: {footprint: [[0.25, 0.225], [-0.25, 0.225], [-0.25, -0.225], [0.25, -0.225]]}
