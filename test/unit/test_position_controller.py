"""Position controller of thesis chapter 5: Algorithm 5.1, saturation, waypoints."""
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from omni_nav.core.geometry import angle_diff, wrap_angle
from omni_nav.core.position_controller import (IDLE, MOVING, REACHED, ControllerParams,
                                               PositionController, saturate_error, saturate_linear)

finite = st.floats(-50.0, 50.0, allow_nan=False)


@given(finite, finite)
def test_algorithm_5_1_keeps_direction_and_bound(ex, ey):
    sx, sy = saturate_error(ex, ey, 0.5)
    assert max(abs(sx), abs(sy)) <= 0.5 + 1e-12
    if max(abs(ex), abs(ey)) > 0.5:
        assert max(abs(sx), abs(sy)) == pytest.approx(0.5)
        assert math.atan2(sy, sx) == pytest.approx(math.atan2(ey, ex), abs=1e-9)
    else:
        assert (sx, sy) == (ex, ey)


def test_algorithm_5_1_example():
    assert saturate_error(2.0, 1.0, 0.5) == pytest.approx((0.5, 0.25))
    assert saturate_error(-0.2, -4.0, 0.5) == pytest.approx((-0.025, -0.5))


@given(finite, finite)
def test_vector_saturation_keeps_direction(vx, vy):
    sx, sy = saturate_linear(vx, vy, 1.2, 'vector')
    assert math.hypot(sx, sy) <= 1.2 + 1e-9
    if math.hypot(vx, vy) > 1e-6:
        assert math.atan2(sy, sx) == pytest.approx(math.atan2(vy, vx), abs=1e-9)


def test_per_axis_saturation_clips_each():
    assert saturate_linear(3.0, -0.5, 1.2, 'per_axis') == (1.2, -0.5)


def test_angle_wrap_takes_the_short_way():
    assert angle_diff(math.radians(175), math.radians(-175)) == pytest.approx(math.radians(-10))
    assert wrap_angle(3 * math.pi) == pytest.approx(-math.pi)
    ctrl = PositionController(ControllerParams(error_saturation_m=0.5))
    ctrl.set_goal((0.0, 0.0, math.radians(170)))
    out = ctrl.update((0.0, 0.0, math.radians(-170)), 0.01)
    assert out.cmd_body[2] < 0.0            # turn through pi, not through 0


def test_command_is_rotated_into_body_frame():
    ctrl = PositionController(ControllerParams(kp=(1.0, 1.0, 1.0)))
    ctrl.set_goal((0.2, 0.0, math.pi / 2))
    out = ctrl.update((0.0, 0.0, math.pi / 2), 0.01)
    # World +x is body -y when the robot faces +y.
    np.testing.assert_allclose(out.cmd_body, [0.0, -0.2, 0.0], atol=1e-12)
    np.testing.assert_allclose(out.cmd_world, [0.2, 0.0, 0.0], atol=1e-12)


def test_output_saturation_limits():
    ctrl = PositionController(ControllerParams(kp=(10.0, 10.0, 10.0), error_saturation_m=0.0))
    ctrl.set_goal((5.0, 5.0, 3.0))
    out = ctrl.update((0.0, 0.0, 0.0), 0.01)
    assert math.hypot(out.cmd_world[0], out.cmd_world[1]) == pytest.approx(1.2)
    assert out.cmd_world[2] == pytest.approx(1.2)


def test_waypoint_advance_and_stop_at_last():
    ctrl = PositionController(ControllerParams())
    ctrl.set_waypoints([(1.0, 0.0, 0.0), (1.0, 1.0, 0.0)])
    out = ctrl.update((0.97, 0.02, 0.01), 0.01)     # inside 0.05 m / 0.05 rad of the first
    assert out.waypoint_index == 1 and out.status == MOVING
    assert out.cmd_world[1] > 0.0
    ctrl.pids[1].i_term = 0.3
    out = ctrl.update((1.0, 0.98, 0.0), 0.01)
    assert out.status == REACHED
    np.testing.assert_array_equal(out.cmd_body, np.zeros(3))
    assert all(p.i_term == 0.0 for p in ctrl.pids)
    # Reached stays reached with zero command.
    assert ctrl.update((1.0, 0.98, 0.0), 0.01).status == REACHED


def test_yaw_outside_tolerance_blocks_advance():
    ctrl = PositionController(ControllerParams())
    ctrl.set_waypoints([(1.0, 0.0, 0.0)])
    out = ctrl.update((1.0, 0.0, 0.2), 0.01)
    assert out.status == MOVING and out.cmd_body[2] < 0.0


def test_idle_without_waypoints():
    ctrl = PositionController()
    out = ctrl.update((0.0, 0.0, 0.0), 0.01)
    assert out.status == IDLE
    np.testing.assert_array_equal(out.cmd_body, np.zeros(3))


def test_differential_mode_faces_the_setpoint_and_drives_forward():
    params = ControllerParams(navigation_mode='differential', switch_distance_m=0.3)
    ctrl = PositionController(params)
    ctrl.set_goal((0.0, 2.0, 0.0))
    out = ctrl.update((0.0, 0.0, 0.0), 0.01)
    assert out.cmd_body[1] == 0.0           # no lateral motion
    assert out.cmd_body[2] > 0.0            # turns towards +y
    out = ctrl.update((0.0, 0.0, math.pi / 2), 0.01)
    assert out.cmd_body[0] > 0.5 and out.cmd_body[1] == 0.0
    # Within the switch distance: omnidirectional, towards the waypoint heading.
    out = ctrl.update((0.0, 1.8, math.pi / 2), 0.01)
    assert out.cmd_body[2] < 0.0


def test_differential_never_reverses():
    ctrl = PositionController(ControllerParams(navigation_mode='differential'))
    ctrl.set_goal((-2.0, 0.0, 0.0))
    out = ctrl.update((0.0, 0.0, 0.0), 0.01)
    assert out.cmd_body[0] == 0.0


@pytest.mark.parametrize('changes', [dict(kp=(1.0, 1.0)), dict(max_linear_m_s=0.0),
                                     dict(saturation_mode='box'), dict(navigation_mode='tank'),
                                     dict(error_saturation_m=-1.0), dict(ki=(0.1, 0.0, 0.0), kp=(0.0, 1, 1)),
                                     dict(navigation_mode='differential', switch_distance_m=0.01)])
def test_bad_parameters_are_refused(changes):
    with pytest.raises(ValueError):
        ControllerParams().with_values(**changes)


def test_set_params_keeps_old_on_refusal():
    ctrl = PositionController(ControllerParams(kp=(2.0, 2.0, 2.0)))
    with pytest.raises(ValueError):
        ctrl.set_params(ControllerParams(kp=(-1.0, 2.0, 2.0)))
    assert ctrl.params.kp == (2.0, 2.0, 2.0)
    ctrl.set_params(ControllerParams(kp=(3.0, 2.0, 2.0)))
    assert ctrl.pids[0].gains.kp == 3.0


@pytest.mark.parametrize('bad', [(math.nan, 0.0, 0.0), (0.0, math.inf, 0.0)])
def test_non_finite_input_is_refused(bad):
    ctrl = PositionController()
    with pytest.raises(ValueError):
        ctrl.update(bad, 0.01)
    with pytest.raises(ValueError):
        ctrl.set_goal(bad)


def test_angular_and_linear_limits_apply_to_their_own_axes():
    c = PositionController(ControllerParams(kp=(5.0, 5.0, 5.0), max_linear_m_s=1.2, max_angular_rad_s=0.4))
    c.set_goal((3.0, 0.0, 2.0))
    out = c.update((0.0, 0.0, 0.0), 0.01)
    assert math.hypot(*out.cmd_world[:2]) == pytest.approx(1.2)
    assert out.cmd_world[2] == pytest.approx(0.4)


def test_a_reached_goal_sent_again_stays_reached_and_a_new_one_restarts_fresh():
    c = PositionController(ControllerParams(kp=(1.0,) * 3, ki=(1.0,) * 3))
    c.set_goal((0.0, 0.0, 0.0))
    assert c.update((0.0, 0.0, 0.0), 0.01).status == REACHED
    c.set_goal((0.0, 0.0, 0.0))
    assert c.status == REACHED and c.update((0.0, 0.0, 0.0), 0.01).status == REACHED
    c.set_goal((1.0, 0.0, 0.0))
    assert c.status == MOVING
    for _ in range(50):
        c.update((0.0, 0.0, 0.0), 0.01)
    integral = c.pids[0].i_term
    assert integral > 0
    c.set_goal((1.0, 0.1, 0.0))                          # a moving set-point keeps the integrators
    assert c.pids[0].i_term == integral
    c.stop()
    c.set_goal((1.0, 0.1, 0.0))                          # from idle: they start from zero
    assert c.pids[0].i_term == 0.0


@pytest.mark.parametrize('kp', [8.0, 20.0])
def test_fast_gains_come_to_rest_inside_the_tolerance(kp):
    """Kp >= 8 reaches the 0.05 m band at speed; zeroing the command there (the thesis rule,
    stop_time_s = 0) lets the plant coast 0.1 m past the goal and stay there, 'reached'."""
    from omni_nav.core.robot import load_robot
    from omni_nav.core.thesis_experiments import EXPERIMENTS
    from omni_nav.sim.runner import Scenario, run_scenario
    robot, exp = load_robot('omni'), EXPERIMENTS['omni_step']
    goal = np.array(exp.goal[:2])
    errors = {}
    for stop_time in (0.0, ControllerParams().stop_time_s):
        params = ControllerParams(kp=(kp,) * 3, stop_time_s=stop_time)
        run = run_scenario(Scenario(robot, exp.start, [exp.goal], params=params, timeout_s=30.0))
        assert run.reached
        errors[stop_time] = float(np.hypot(*(run.pose[-1, :2] - goal)))
    assert errors[0.0] > 0.06                                    # the thesis rule coasts out of the band
    assert errors[ControllerParams().stop_time_s] <= ControllerParams().xy_tolerance_m
