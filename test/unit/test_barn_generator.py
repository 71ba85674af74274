"""sim.barn_generator: seeded BARN-like worlds, solvable by the footprint they were made for."""
import math

import numpy as np
import pytest

from omni_nav.core.robot import load_robot
from omni_nav.sim.barn_generator import COLS, ROWS, generate, reference_length, smooth, sweep


def test_the_cave_rule_removes_specks_and_fills_holes():
    grid = np.zeros((9, 9), dtype=bool)
    grid[4, 4] = True                                   # a speck: fewer than 4 neighbours
    grid[1:4, 1:4] = True
    grid[2, 2] = False                                  # a hole: 8 obstacle neighbours
    out = smooth(grid, 1)
    assert not out[4, 4] and out[2, 2]


def test_a_seed_gives_the_same_world_and_the_footprint_fits_through_it():
    robot = load_robot('mecanum')
    a, tries = generate(7, 0.4, 3, robot.footprint)
    b, _ = generate(7, 0.4, 3, robot.footprint)
    assert np.array_equal(a.world.occupied, b.world.occupied)
    assert tries >= 1 and math.isfinite(a.reference_length_m)
    assert a.reference_length_m >= a.goal[0] - a.start[0] - 1e-9        # never shorter than the straight line


def test_the_connectivity_check_refuses_a_wall_across_the_field():
    robot = load_robot('mecanum')
    grid = np.zeros((ROWS, COLS), dtype=bool)
    grid[0, :] = grid[-1, :] = True
    start, goal = (-2.175, 2.25, 0.0), (7.825, 2.25, 0.0)
    assert math.isfinite(reference_length(grid, robot.footprint, 0.1, start, goal))
    grid[:, 15] = True
    grid[14:17, 15] = False                             # a 0.45 m gap: narrower than the padded footprint
    assert reference_length(grid, robot.footprint, 0.1, start, goal) == math.inf
    grid[11:19, 15] = False                             # 1.2 m
    assert math.isfinite(reference_length(grid, robot.footprint, 0.1, start, goal))


def test_the_sweep_spreads_the_difficulty():
    specs = sweep(60)
    fills = [f for _, f, _ in specs]
    assert len({s for s, _, _ in specs}) == 60
    assert min(fills) < 0.34 and max(fills) > 0.44
    with pytest.raises(ValueError, match='no solvable world'):
        generate(0, 0.9, 1, load_robot('mecanum').footprint, attempts=3)
