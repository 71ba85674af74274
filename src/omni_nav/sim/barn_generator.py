"""BARN-like worlds, generated the way BARN made its 300 (Perille et al. 2020), seeded.

A 30 x 30 grid of 0.15 m cells: random fill, then cellular-automaton
smoothing (a cell becomes an obstacle with at least 5 obstacle neighbours of
its 8 and stays one with at least 4, the cave rule), the two side rows made
walls, then a connectivity check: the grid is kept only when the robot's
footprint, padded as the planner pads it and at the start heading (an
omnidirectional robot translates without turning), gets from the start to
the goal (its configuration space on the free space rastered at 0.05 m,
flood-filled).  The reference path (for the score) is the shortest such way,
found by ``core.grid_search``: shorter than BARN's cell paths, so a score
here is not comparable with BARN's.
Difficulty rises with the fill and falls with the smoothing: :func:`sweep`
spreads the seeds over both.
"""
import math

import numpy as np
from scipy.ndimage import convolve, label

from omni_nav.core.costmap import OCCUPANCY_LETHAL
from omni_nav.core.footprint import footprint_values
from omni_nav.core.grid_search import search
from omni_nav.sim.barn import CELL_M, barn_case

ROWS = COLS = 30
RASTER_M = 0.05           # the connectivity check's raster, the worlds' map resolution
NEIGHBOURS = np.array([[1, 1, 1], [1, 0, 1], [1, 1, 1]])


def smooth(grid, iterations):
    """The cave rule of cellular automata, ``iterations`` times."""
    for _ in range(iterations):
        n = convolve(grid.astype(np.int64), NEIGHBOURS, mode='constant', cval=0)     # open course outside
        grid = np.where(grid, n >= 4, n >= 5)
    return grid


def raster_free(grid, before_m, after_m):
    """Free space at RASTER_M of the field with open course (between the side walls) ``before_m``
    before it and ``after_m`` after it: (free mask, x of the first raster column [m])."""
    per_cell = int(round(CELL_M / RASTER_M))
    field = np.kron(grid, np.ones((per_cell, per_cell), dtype=bool))
    rows = field.shape[0]

    def course(length_m):
        walls = np.ones((rows, int(round(length_m / RASTER_M))), dtype=bool)
        walls[per_cell:rows - per_cell, :] = False
        return walls
    return ~np.hstack([course(before_m), field, course(after_m)]), -before_m


def reference_length(grid, footprint, padding_m, start, goal):
    """Length [m] of the shortest way the padded ``footprint`` (heading 0) takes from start to
    goal (x, y in the BARN frame), or inf."""
    field_m = grid.shape[1] * CELL_M
    free, x0 = raster_free(grid, -start[0] + 0.5, goal[0] - field_m + 0.5)
    values = np.where(free, 0, OCCUPANCY_LETHAL).astype(np.int8)
    room = footprint_values(values, RASTER_M, footprint, 0.0, padding_m) < OCCUPANCY_LETHAL

    def cell(p):
        return int(p[1] / RASTER_M), int(round((p[0] - x0) / RASTER_M))
    s, g = cell(start), cell(goal)
    if not (room[s] and room[g]):
        return math.inf
    labels, _ = label(room, structure=np.ones((3, 3)))
    if labels[s] != labels[g]:
        return math.inf
    cost, _, _ = search(np.where(room, 1.0, -1.0), s, g)
    return cost * RASTER_M


def generate(seed, fill, smoothing, footprint, padding_m=0.1, attempts=500):
    """A BARN-like case from ``seed`` that ``footprint`` can solve: (BarnCase, attempts used);
    ValueError when none is found.  ``padding_m``: the stack's 0.05 m plus one 0.05 m cell, by
    which a costmap built from lidar hits can narrow a gap."""
    rng = np.random.default_rng(seed)
    for attempt in range(1, attempts + 1):
        grid = smooth(rng.random((ROWS, COLS)) < fill, smoothing)
        grid[0, :] = grid[-1, :] = True
        case = barn_case(grid.astype(np.int64), 'generated_%d' % seed, index=seed)
        length = reference_length(grid, footprint, padding_m, case.start, case.goal)
        if math.isfinite(length):
            case.reference_length_m = length
            return case, attempt
    raise ValueError('no solvable world in %d attempts (seed %d, fill %.2f, smoothing %d)'
                     % (attempts, seed, fill, smoothing))


def sweep(count, first_seed=0, fills=(0.32, 0.46), smoothings=(3, 4)):
    """``count`` (seed, fill, smoothing) spread evenly over the difficulty range."""
    out = []
    for k in range(count):
        fill = fills[0] + (fills[1] - fills[0]) * ((k * 0.6180339887) % 1.0)
        out.append((first_seed + k, round(fill, 3), smoothings[k % len(smoothings)]))
    return out
