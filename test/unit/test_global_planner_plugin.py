"""core.global_planner_plugin: what the OmniGlobalPlanner move_base plugin runs on move_base's
global costmap (costmap_2d costs)."""
import math

import numpy as np
import pytest

from omni_nav.core.costmap import INSCRIBED, LETHAL, NO_INFORMATION
from omni_nav.core.global_planner_plugin import GlobalPlannerPlugin, occupancy_of_obstacles

RES, ORIGIN = 0.05, (-3.0, -3.0)


def walled_costs():
    costs = np.zeros((120, 120), dtype=np.uint8)
    costs[20:100, 70:72] = LETHAL                    # a wall x 0.5 ... 0.6, y -2 ... 2
    costs[20:100, 66:70] = INSCRIBED                 # move_base's own inflation beside it
    return costs


def test_only_lethal_and_unknown_cells_count():
    costs = np.array([[0, 1, 128, 252], [INSCRIBED, LETHAL, NO_INFORMATION, 0]], dtype=np.uint8)
    assert occupancy_of_obstacles(costs).tolist() == [[0, 0, 0, 0], [0, 100, -1, 0]]


def test_plans_around_the_wall_with_the_footprint():
    plugin = GlobalPlannerPlugin({'robot': 'mecanum'})
    poses, why = plugin.make_plan(walled_costs(), RES, ORIGIN, (-1.0, 0.0, 0.0), (2.0, 0.0, 0.0))
    assert why == '' and len(poses) > 10
    assert math.dist(poses[0][:2], (-1.0, 0.0)) < 0.05 and math.dist(poses[-1][:2], (2.0, 0.0)) < 1e-6
    assert max(abs(p[1]) for p in poses) > 2.0          # round the end of the wall, not through it
    half_width = 0.5 * 0.6                               # no pose closer to the wall than the robot is wide
    near = [p for p in poses if 0.5 - half_width < p[0] < 0.6 + half_width]
    assert all(abs(p[1]) > 2.0 for p in near)


def test_goal_in_a_wall_fails_with_the_reason_and_the_map_is_inflated_once():
    plugin = GlobalPlannerPlugin({'robot': 'omni'})
    costs = walled_costs()
    poses, why = plugin.make_plan(costs, RES, ORIGIN, (-1.0, 0.0, 0.0), (0.55, 0.0, 0.0))
    assert poses == [] and 'goal' in why
    inflated = plugin.planning.planner.costs
    plugin.make_plan(costs.copy(), RES, ORIGIN, (-1.0, 0.0, 0.0), (2.0, 0.0, 0.0))
    assert plugin.planning.planner.costs is inflated     # same obstacles: no new inflation
    costs[0:5, 0:5] = LETHAL
    plugin.make_plan(costs, RES, ORIGIN, (-1.0, 0.0, 0.0), (2.0, 0.0, 0.0))
    assert plugin.planning.planner.costs is not inflated


def test_tolerance_and_parameters():
    plugin = GlobalPlannerPlugin({'robot': 'omni', 'default_tolerance': 0.5})
    poses, why = plugin.make_plan(walled_costs(), RES, ORIGIN, (-1.0, 0.0, 0.0), (0.55, 0.0, 0.0))
    assert why == '' and math.dist(poses[-1][:2], (0.55, 0.0)) <= 0.5
    with pytest.raises(ValueError, match='default_tolrance'):
        GlobalPlannerPlugin({'default_tolrance': 0.5})
    with pytest.raises(ValueError, match='default_tolerance'):
        GlobalPlannerPlugin({'default_tolerance': -1.0})
