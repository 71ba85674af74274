"""The customised VFH filter of thesis section 6.3.1, and its improvements.

Thesis algorithm, between the spatial horizon and the PID controller:
a circle of ``n_directions`` points (1 degree apart) around the robot with
radius = distance to the subgoal, the first point in the subgoal's
direction; a Bresenham line from the robot's cell to each point; the cost
of a line from the costmap cells it crosses (the largest, by default); the
directions are scanned alternately left and right starting at the subgoal,
and the first one under ``cost_threshold`` becomes the set-point.  If none
is, the radius shrinks by ``radius_step_m`` down to ``min_radius_m``; if
still none, the robot holds position and the result says ``stuck``.

Beyond the thesis, each switchable:
- ``footprint``: the lines are costed on the configuration space of the
  robot's real footprint (padded by ``footprint_padding_m``) at its current
  heading: every cell where the footprint would touch a lethal cell counts
  as lethal.  An omnidirectional robot translates without turning, so at a
  fixed heading this is exact (a disk of the circumscribed radius would shut
  gaps a rectangle passes, the inscribed one would let corners hit);
- ``hysteresis``: two thresholds (VFH+); a direction is blocked above
  ``cost_threshold``, free below ``cost_threshold_low``, and keeps its last
  state in between;
- ``previous_weight`` > 0: among the admissible directions choose the one
  minimising |angle to subgoal| + previous_weight * |angle to the previous
  choice| (VFH+ direction cost), so the choice stops flipping sides;
- ``escape``: when the robot itself stands on a cell above the threshold
  (it cut a corner), lines that never get costlier than that cell (and stay
  below the inscribed value 99) are admissible, so it can back away instead
  of being stuck.
All lines of one evaluation are costed in one numpy gather.
"""
import math
from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage

from omni_nav.core.geometry import Pose2D, wrap_angle
from omni_nav.core.raytrace import bresenham_line, bresenham_rays

CLEAR = 'clear'      # the subgoal direction itself is admissible
DETOUR = 'detour'    # another direction (or a shorter radius) was chosen
STUCK = 'stuck'      # nothing admissible: hold position


@dataclass(frozen=True)
class VfhParams:
    """Parameters of the VFH filter (costs on the OccupancyGrid 0..100 scale)."""

    enabled: bool = True
    n_directions: int = 360
    cost_threshold: float = 50.0
    cost_threshold_low: float = 30.0      # hysteresis only
    hysteresis: bool = False
    previous_weight: float = 0.0          # 0: the thesis's alternating order
    line_cost: str = 'max'                # max | sum of the cells crossed
    unknown_cost: float = 0.0             # cost given to -1 cells and cells off the costmap
    radius_step_m: float = 0.2
    min_radius_m: float = 0.3
    max_radius_m: float = 2.5             # the circle never leaves the local costmap
    footprint: tuple = ()                 # polygon in base_link [m]; empty: thesis (point robot)
    footprint_padding_m: float = 0.05     # safety margin around the footprint
    escape: bool = False                  # thesis: False

    def validate(self):
        if self.n_directions < 4:
            raise ValueError('n_directions must be >= 4')
        if not 0 <= self.cost_threshold_low <= self.cost_threshold:
            raise ValueError('need 0 <= cost_threshold_low <= cost_threshold')
        if self.line_cost not in ('max', 'sum'):
            raise ValueError('line_cost must be max or sum')
        if self.radius_step_m <= 0 or self.min_radius_m <= 0 or self.max_radius_m < self.min_radius_m:
            raise ValueError('need radius_step_m > 0 and 0 < min_radius_m <= max_radius_m')
        if self.previous_weight < 0 or self.footprint_padding_m < 0:
            raise ValueError('previous_weight and footprint_padding_m must be >= 0')
        if self.footprint and len(self.footprint) < 3:
            raise ValueError('footprint needs at least 3 points')
        return self

    def with_values(self, **changes):
        return replace(self, **changes).validate()


@dataclass
class VfhResult:
    """One evaluation: the set-point and what the filter saw."""

    setpoint: Pose2D
    status: str
    radius_m: float
    direction_rad: float       # world-frame direction chosen (nan when stuck)
    angles: np.ndarray         # world-frame direction of each circle point
    costs: np.ndarray          # line cost of each direction at the final radius


def scan_order(n):
    """Thesis order of the circle indices: 0, +1, -1, +2, -2, ... (left first)."""
    order = [0]
    for k in range(1, n // 2 + 1):
        order.append(k)
        if k != n - k:
            order.append(n - k)
    return np.array(order[:n])


def line_costs(values, origin, resolution, start_xy, ends_x, ends_y, unknown_cost, how='max'):
    """Cost of each Bresenham line from ``start_xy`` to the end points, vectorised."""
    h, w = values.shape
    c0 = int(math.floor((start_xy[0] - origin[0]) / resolution))
    r0 = int(math.floor((start_xy[1] - origin[1]) / resolution))
    c1 = np.floor((ends_x - origin[0]) / resolution).astype(np.int64)
    r1 = np.floor((ends_y - origin[1]) / resolution).astype(np.int64)
    cols, rows, valid = bresenham_rays(c0, r0, c1, r1)
    inside = (cols >= 0) & (cols < w) & (rows >= 0) & (rows < h)
    cells = np.full(cols.shape, unknown_cost, dtype=np.float64)
    looked = values[np.where(inside, rows, 0), np.where(inside, cols, 0)].astype(np.float64)
    cells = np.where(inside, np.where(looked < 0, unknown_cost, looked), cells)
    cells = np.where(valid, cells, 0.0)
    return cells.max(axis=1) if how == 'max' else cells.sum(axis=1)


def line_costs_loop(values, origin, resolution, start_xy, ends_x, ends_y, unknown_cost, how='max'):
    """Plain per-ray Python reference of :func:`line_costs` (for tests and the benchmark)."""
    h, w = values.shape
    c0 = int(math.floor((start_xy[0] - origin[0]) / resolution))
    r0 = int(math.floor((start_xy[1] - origin[1]) / resolution))
    out = []
    for x, y in zip(ends_x, ends_y):
        c1 = int(math.floor((x - origin[0]) / resolution))
        r1 = int(math.floor((y - origin[1]) / resolution))
        costs = []
        for c, r in bresenham_line(c0, r0, c1, r1):
            v = values[r, c] if 0 <= c < w and 0 <= r < h else -1
            costs.append(unknown_cost if v < 0 else float(v))
        out.append(max(costs) if how == 'max' else sum(costs))
    return np.array(out)


def footprint_kernel(footprint, theta, resolution, padding):
    """Cells covered by the padded footprint rotated by ``theta``: a centred boolean kernel."""
    pts = np.asarray(footprint, dtype=float)
    c, s = math.cos(theta), math.sin(theta)
    rot = pts @ np.array([[c, s], [-s, c]])
    reach = float(np.max(np.hypot(rot[:, 0], rot[:, 1]))) + padding
    n = int(math.ceil(reach / resolution))
    ys, xs = np.mgrid[-n:n + 1, -n:n + 1] * resolution
    inside = np.ones(xs.shape, dtype=bool)
    # Convex footprint: inside every edge's half plane, moved out by the padding.
    area = 0.5 * np.sum(rot[:, 0] * np.roll(rot[:, 1], -1) - np.roll(rot[:, 0], -1) * rot[:, 1])
    for (x1, y1), (x2, y2) in zip(rot, np.roll(rot, -1, axis=0)):
        ex, ey = x2 - x1, y2 - y1
        length = math.hypot(ex, ey)
        outward = (ey / length, -ex / length) if area > 0 else (-ey / length, ex / length)
        inside &= (xs - x1) * outward[0] + (ys - y1) * outward[1] <= padding + 1e-9
    return inside


def footprint_values(values, resolution, footprint, theta, padding, lethal=100):
    """Costmap values with every cell where the footprint would hit a lethal cell set to 100.

    The footprint is assumed point-symmetric about base_link (the robots' rectangles are),
    so the configuration-space obstacle is the lethal set dilated by the footprint itself.
    """
    if not footprint:
        return values
    kernel = footprint_kernel(footprint, theta, resolution, padding)
    blocked = ndimage.binary_dilation(values >= lethal, structure=kernel)
    out = values.copy()
    out[blocked] = 100
    return out


def preset(name, robot=None):
    """``thesis``: section 6.3.1 as written; ``improved``: every improvement on.

    Improved: the footprint configuration space decides, so only lines on
    which the padded footprint would touch an obstacle (100) or cells inside
    the inscribed radius (99) are blocked; the hysteresis band is 85..99.
    """
    if name == 'thesis':
        return VfhParams()
    if name == 'improved':
        footprint = tuple(robot.footprint) if robot is not None else ()
        return VfhParams(footprint=footprint, cost_threshold=99.0, cost_threshold_low=85.0, hysteresis=True,
                         previous_weight=0.5, escape=True)
    raise ValueError('VFH preset must be thesis or improved, got %r' % name)


class LineOfSight:
    """Is the straight line between two points free on a costmap? (VFH's line cost.)

    Used by the improved spatial horizon to pull a subgoal that hides behind
    an obstacle back along the path to the farthest visible point.
    """

    def __init__(self, costmap, params, theta=0.0):
        self.costmap = costmap
        self.params = params
        self.values = footprint_values(costmap.data, costmap.resolution, params.footprint, theta,
                                       params.footprint_padding_m)

    def clear(self, start, end):
        """True when every cell of the Bresenham line costs less than the threshold."""
        cost = line_costs(self.values, self.costmap.origin, self.costmap.resolution, start[:2],
                          np.array([end[0]]), np.array([end[1]]), self.params.unknown_cost, 'max')[0]
        return bool(cost < self.params.cost_threshold)


class VfhFilter:
    """Stateful filter (previous choice and hysteresis memory)."""

    def __init__(self, params=None):
        self.params = (params or VfhParams()).validate()
        self.reset()

    def set_params(self, params):
        self.params = params.validate()
        self.reset()

    def reset(self):
        self.previous_direction = None
        self.blocked_memory = np.zeros(self.params.n_directions, dtype=bool)
        self._cspace = (None, None)

    def _values(self, costmap, theta, padding):
        """Costmap values in the footprint's configuration space (cached per costmap, heading, padding)."""
        p = self.params
        if not p.footprint:
            return costmap.data
        key = (id(costmap.data), round(theta, 2), padding)
        if self._cspace[0] != key:
            self._cspace = (key, footprint_values(costmap.data, costmap.resolution, p.footprint, theta,
                                                  padding))
        return self._cspace[1]

    def _start_values(self, costmap, pose):
        """The values to cost lines on; with ``escape`` a robot already inside its
        padding (it cut a corner) is judged without the padding, so it can leave."""
        p = self.params
        values = self._values(costmap, pose.theta, p.footprint_padding_m)
        if p.escape and p.footprint and self._cost_here(values, costmap, pose) >= p.cost_threshold:
            values = self._values(costmap, pose.theta, 0.0)
        return values

    @staticmethod
    def _cost_here(values, costmap, pose):
        col, row = costmap.world_to_cell(pose.x, pose.y)
        return float(values[row, col]) if costmap.in_bounds(col, row) else 0.0

    def filter(self, costmap, pose, subgoal):
        """Set-point for the robot at ``pose`` heading for ``subgoal``."""
        p = self.params
        pose, subgoal = Pose2D(*pose), Pose2D(*subgoal)
        if not p.enabled:
            return VfhResult(subgoal, CLEAR, pose.distance_to(subgoal),
                             math.atan2(subgoal.y - pose.y, subgoal.x - pose.x), np.zeros(0), np.zeros(0))
        n = p.n_directions
        base = math.atan2(subgoal.y - pose.y, subgoal.x - pose.x)
        angles = wrap_angle(base + 2.0 * math.pi * np.arange(n) / n)
        radius = min(pose.distance_to(subgoal), p.max_radius_m)
        values = self._start_values(costmap, pose)
        threshold = self._threshold(values, costmap, pose)
        order = scan_order(n)
        first = True
        while True:
            costs = line_costs(values, costmap.origin, costmap.resolution, (pose.x, pose.y),
                               pose.x + radius * np.cos(angles), pose.y + radius * np.sin(angles),
                               p.unknown_cost, p.line_cost)
            admissible = self._admissible(costs, angles, threshold)
            if admissible.any():
                k = self._choose(admissible, angles, order)
                status = CLEAR if (k == 0 and first and radius >= pose.distance_to(subgoal) - 1e-9) \
                    else DETOUR
                if status == CLEAR:
                    setpoint = subgoal
                else:
                    setpoint = Pose2D(pose.x + radius * math.cos(angles[k]),
                                      pose.y + radius * math.sin(angles[k]), subgoal.theta)
                self.previous_direction = float(angles[k])
                return VfhResult(setpoint, status, radius, float(angles[k]), angles, costs)
            first = False
            if radius <= p.min_radius_m + 1e-9:
                self.previous_direction = None
                return VfhResult(Pose2D(*pose), STUCK, radius, math.nan, angles, costs)
            radius = max(p.min_radius_m, radius - p.radius_step_m)

    def _threshold(self, values, costmap, pose):
        """The blocking threshold of this evaluation (raised by ``escape``)."""
        p = self.params
        if not p.escape:
            return p.cost_threshold
        here = self._cost_here(values, costmap, pose)
        return max(p.cost_threshold, min(here + 1.0, 99.0))

    def _admissible(self, costs, angles, threshold):
        p = self.params
        if not p.hysteresis or threshold > p.cost_threshold:
            return costs < threshold
        # Memory in world-angle bins, so it survives the circle turning with the subgoal.
        bins = np.floor((angles + math.pi) / (2 * math.pi) * p.n_directions).astype(int) % p.n_directions
        was_blocked = self.blocked_memory[bins]
        blocked = np.where(costs >= p.cost_threshold, True,
                           np.where(costs < p.cost_threshold_low, False, was_blocked))
        self.blocked_memory[bins] = blocked
        return ~blocked

    def _choose(self, admissible, angles, order):
        p = self.params
        if p.previous_weight <= 0 or self.previous_direction is None:
            return int(order[np.argmax(admissible[order])])
        to_goal = np.abs(wrap_angle(angles - angles[0]))
        to_prev = np.abs(wrap_angle(angles - self.previous_direction))
        score = np.where(admissible, to_goal + p.previous_weight * to_prev, np.inf)
        return int(np.argmin(score))
