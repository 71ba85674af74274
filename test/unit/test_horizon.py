"""Spatial horizon (thesis section 6.2): subgoal selection, modes, replan triggers."""
import math

import numpy as np
import pytest

from omni_nav.core.spatial_horizon import HorizonParams, SpatialHorizon, chord_error, circle_exit


def straight(n=101, length=10.0):
    return [(length * i / (n - 1), 0.0, 0.0) for i in range(n)]


def horizon(poses, goal=None, **params):
    h = SpatialHorizon(HorizonParams(**params))
    h.set_path(poses, goal or poses[-1], now=0.0)
    return h


def test_subgoal_at_lookahead_on_straight_path():
    h = horizon(straight(), (10.0, 0.0, 0.5), lookahead_m=1.5)
    sub = h.update((2.0, 0.3, 0.0), now=0.1)
    assert math.hypot(sub.x - 2.0, sub.y - 0.3) == pytest.approx(1.5)
    assert sub.y == 0.0 and sub.x > 2.0
    assert sub.theta == 0.5          # goal orientation by default


def test_goal_inside_lookahead_is_the_goal():
    h = horizon(straight(), (10.0, 0.0, 0.5), lookahead_m=1.5)
    sub = h.update((9.0, 0.0, 0.0), now=0.1)
    assert tuple(sub) == (10.0, 0.0, 0.5)


def test_curved_path_and_tangent_orientation():
    arc = [(3 * math.cos(a), 3 * math.sin(a), 0.0) for a in np.linspace(0, math.pi, 200)]
    h = horizon(arc, lookahead_m=1.0, subgoal_orientation='tangent')
    sub = h.update((3.0, 0.0, 0.0), now=0.0)
    assert math.hypot(sub.x - 3.0, sub.y) == pytest.approx(1.0, abs=1e-9)
    assert sub.y > 0
    assert sub.theta == pytest.approx(math.atan2(sub.y, sub.x) + math.pi / 2, abs=0.05)


def test_self_approaching_path_never_picks_a_point_behind():
    # A hairpin: out along y = 0, back along y = 0.6; the robot at the start is
    # within L of the return leg, which must not be taken.
    out = [(x, 0.0, 0.0) for x in np.linspace(0, 3, 61)]
    back = [(x, 0.6, 0.0) for x in np.linspace(3, 0, 61)]
    h = horizon(out + back, lookahead_m=1.0)
    sub = h.update((0.2, 0.0, 0.0), now=0.0)
    assert sub.y == 0.0 and sub.x == pytest.approx(1.2)
    x, y, _ = circle_exit(np.array([p[:2] for p in out + back]), (0.2, 0.0), 1.0, 0)
    assert (x, y) == pytest.approx((1.2, 0.0))


def test_stepwise_mode_holds_subgoal_until_reached():
    h = horizon(straight(), lookahead_m=1.0, mode='stepwise', subgoal_reached_m=0.2)
    first = h.update((0.0, 0.0, 0.0), now=0.0)
    assert h.update((0.5, 0.0, 0.0), now=0.1) == first
    nxt = h.update((0.9, 0.0, 0.0), now=0.2)
    assert nxt.x == pytest.approx(1.9)


def test_continuous_mode_moves_every_cycle():
    h = horizon(straight(), lookahead_m=1.0)
    a = h.update((0.0, 0.0, 0.0), now=0.0)
    b = h.update((0.1, 0.0, 0.0), now=0.1)
    assert b.x == pytest.approx(a.x + 0.1)


def test_replan_triggers():
    h = horizon(straight(), lookahead_m=1.0, max_path_deviation_m=0.5, progress_timeout_s=2.0,
                replan_period_s=5.0, blocked_replan_period_s=1.0)
    h.update((1.0, 0.0, 0.0), now=0.0)
    assert h.replan_reason((1.0, 0.1, 0.0), now=0.5) is None
    assert h.replan_reason((1.0, 0.1, 0.0), now=0.5, blocked=True) is None   # too soon
    assert h.replan_reason((1.0, 0.1, 0.0), now=1.5, blocked=True) == 'blocked'
    assert h.replan_reason((1.0, 0.8, 0.0), now=0.5) == 'off_path'
    for k in range(30):              # no progress for 3 s
        h.update((1.0, 0.0, 0.0), now=k * 0.1)
    assert h.replan_reason((1.0, 0.0, 0.0), now=3.0) == 'no_progress'
    h.update((5.0, 0.0, 0.0), now=5.0)
    assert h.replan_reason((5.0, 0.0, 0.0), now=5.0) == 'periodic'


def test_periodic_replan_does_not_flip_flop():
    h = horizon(straight(), lookahead_m=1.0, switch_ratio=0.9)
    h.update((0.0, 0.0, 0.0), now=0.0)
    assert not h.accept_replan('periodic', 9.5, (0.0, 0.0))    # barely shorter: keep
    assert h.accept_replan('periodic', 8.0, (0.0, 0.0))
    assert h.accept_replan('off_path', 12.0, (0.0, 0.0))


def test_goal_reached_uses_both_tolerances():
    h = horizon(straight(), (10.0, 0.0, 1.0))
    assert h.goal_reached((9.97, 0.02, 1.03))
    assert not h.goal_reached((9.97, 0.02, 1.2))


@pytest.mark.parametrize('bad', [dict(lookahead_m=0.0), dict(mode='jumpy'),
                                 dict(mode='stepwise', lookahead_m=0.5, subgoal_reached_m=0.6),
                                 dict(switch_ratio=1.5)])
def test_bad_params(bad):
    with pytest.raises(ValueError):
        HorizonParams(**bad).validate()


def test_circle_exit_is_the_exact_intersection_off_the_path():
    points = np.array([(0.1 * i, 1.0) for i in range(31)])
    x, y, j = circle_exit(points, (0.05, 1.3), 1.0, 0)
    assert (x, y) == pytest.approx((0.05 + math.sqrt(1.0 - 0.09), 1.0), abs=1e-12)
    assert points[j - 1, 0] < x <= points[j, 0]
    assert circle_exit(points, (0.05, 1.3), 5.0, 0) is None          # the whole path inside
    # On a bend: the segment that leaves the circle, solved exactly (|a + t (b - a)| = 1.2).
    bent = np.array([(0.0, 0.0), (0.5, 0.0), (1.0, 0.0), (1.5, 0.5), (2.0, 1.0)])
    t = -1.0 + math.sqrt(1.0 + 0.88)
    assert circle_exit(bent, (0.0, 0.0), 1.2, 0) == pytest.approx((1.0 + 0.5 * t, 0.5 * t, 3), abs=1e-12)
    # Already outside at the start point: that point itself.
    assert circle_exit(bent + (0.5, 0.2), (-2.0, 0.0), 1.0, 0) == (0.5, 0.2, 0)


def test_nearest_index_measures_both_coordinates():
    from omni_nav.core.spatial_horizon import nearest_index
    points = np.array([(0.0, 0.1 * i) for i in range(11)])              # along y
    assert nearest_index(points, (0.3, 0.72)) == 7
    assert nearest_index(points, (0.3, 0.72), start=8) == 8
    assert nearest_index(points, (0.3, 0.0), start=2, window=3) == 2


class FakeSight:
    """Line of sight on a strip x in [x0, x1] that blocks everything (a wall across a path on y = 0)."""

    def __init__(self, x0, x1):
        self.x0, self.x1 = x0, x1

    def clear(self, a, b):
        lo, hi = sorted((a[0], b[0]))
        return hi < self.x0 or lo > self.x1

    def first_blocked(self, points):
        hits = [i for i, (x, _) in enumerate(points) if self.x0 <= x <= self.x1]
        return hits[0] if hits else None


@pytest.mark.parametrize('wall_x,blocked', [(0.2, False), (1.0, True), (1.9, True), (2.3, False)])
def test_path_blocked_looks_from_0_3_m_to_2_l_ahead(wall_x, blocked):
    h = SpatialHorizon(HorizonParams(lookahead_m=1.0))
    h.set_path([(0.05 * i, 0.0, 0.0) for i in range(101)], (5.0, 0.0, 0.0), 0.0)
    h.update((0.0, 0.0, 0.0), 0.0, FakeSight(wall_x - 0.02, wall_x + 0.02))
    assert h.path_blocked is blocked


def test_a_hidden_subgoal_is_pulled_back_to_the_farthest_visible_path_point():
    h = SpatialHorizon(HorizonParams(lookahead_m=1.5))
    path = [(0.05 * i, 0.02 * i, 0.0) for i in range(61)]
    h.set_path(path, (3.0, 1.2, 0.0), 0.0)
    sub = h.update((0.0, 0.0, 0.0), 0.0, FakeSight(0.93, 5.0))
    assert sub[:2] == pytest.approx(path[18][:2])                       # x = 0.90, the last one seen
    assert h.update((0.0, 0.0, 0.0), 0.1)[0] > 1.3                     # no wall: at L again


def bend_path():
    """3 m east, then north: a right-angle bend at (3, 0)."""
    east = [(0.05 * i, 0.0, 0.0) for i in range(61)]
    north = [(3.0, 0.05 * i, 0.0) for i in range(1, 61)]
    return east + north


@pytest.mark.parametrize('x', [2.2, 2.5, 2.8])
def test_the_look_ahead_shrinks_on_a_bend_until_the_chord_keeps_close(x):
    params = HorizonParams(max_chord_error_m=0.05, min_lookahead_m=0.25)
    fixed, adaptive = SpatialHorizon(HorizonParams()), SpatialHorizon(params)
    for h in (fixed, adaptive):
        h.set_path(bend_path(), (3.0, 3.0, 0.0), 0.0)
    pose = (x, 0.0, 0.0)
    cut = fixed.update(pose, 0.1)
    sub = adaptive.update(pose, 0.1)
    pts = adaptive.points
    assert chord_error(pts, pose[:2], (cut.x, cut.y, int(np.argmin(np.hypot(*(pts - (cut.x, cut.y)).T))) + 1),
                       0) > 0.05                                  # L = 1 m cuts the bend
    radius = math.dist(pose[:2], (sub.x, sub.y))
    j = int(np.argmin(np.hypot(*(pts - (sub.x, sub.y)).T))) + 1
    assert radius < 1.0 - 1e-9
    assert chord_error(pts, pose[:2], (sub.x, sub.y, j), adaptive.progress_index) <= 0.05 or radius <= 0.25 + 1e-9


def test_the_full_look_ahead_on_a_straight_and_the_thesis_rule_when_off():
    adaptive = SpatialHorizon(HorizonParams(max_chord_error_m=0.05))
    adaptive.set_path(bend_path(), (3.0, 3.0, 0.0), 0.0)
    sub = adaptive.update((0.5, 0.0, 0.0), 0.1)
    assert sub.x == pytest.approx(1.5) and sub.y == pytest.approx(0.0)
    with pytest.raises(ValueError):
        HorizonParams(min_lookahead_m=1.5).validate()           # longer than L
    with pytest.raises(ValueError):
        HorizonParams(max_chord_error_m=-0.1).validate()
