"""Step metrics on analytic responses, and robot description errors."""
import math

import numpy as np
import pytest

from omni_nav.core.robot import RobotConfigError, load_robot, robot_from_dict
from omni_nav.core.step_metrics import step_metrics


def test_first_order_rise_time_is_tau_ln9():
    t = np.linspace(0.0, 10.0, 20001)
    y = 2.0 * (1.0 - np.exp(-t / 0.5))
    m = step_metrics(t, y, 2.0)
    assert m.rise_time_s == pytest.approx(0.5 * math.log(9.0), rel=1e-3)
    assert m.settling_time_s == pytest.approx(0.5 * math.log(20.0), rel=1e-2)
    assert m.overshoot_pct == pytest.approx(0.0, abs=1e-5)
    assert m.steady_state_error == pytest.approx(0.0, abs=1e-6)


def test_second_order_overshoot():
    zeta, wn = 0.4, 3.0
    t = np.linspace(0.0, 20.0, 40001)
    wd = wn * math.sqrt(1 - zeta ** 2)
    y = 1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta ** 2) * np.sin(wd * t))
    m = step_metrics(t, -y, -1.0)    # falling steps too
    expected = 100 * math.exp(-zeta * math.pi / math.sqrt(1 - zeta ** 2))
    assert m.overshoot_pct == pytest.approx(expected, rel=1e-3)
    assert not m.meets_spec()


def test_steady_state_error_against_setpoint():
    t = np.linspace(0, 5, 501)
    m = step_metrics(t, 0.97 * (1 - np.exp(-t / 0.2)), 1.0)
    assert m.steady_state_error == pytest.approx(0.03, abs=1e-4)


def test_bad_robot_descriptions():
    with pytest.raises(RobotConfigError, match='cannot read robot file'):
        load_robot('/nonexistent/robot.yaml')
    good = {'name': 'r', 'wheel_radius_m': 0.1, 'footprint': [[1, 1], [-1, 1], [-1, -1]],
            'wheels': [{'x': 1, 'y': 0, 'beta_deg': 0, 'gamma_deg': 45}] * 4,
            'black_box': {'default': 'a', 'sets': {'a': {'k': [1, 1, 1], 'tau': [0.1, 0.1, 0.1]}}},
            'motor': {'poles': 14, 'gear_ratio': 5, 'min_erpm': 900, 'wheel_sign': [1, 1, 1, 1]},
            'max_wheel_rad_s': 10, 'controller': {'kp': [1, 1, 1], 'ki': [0, 0, 0], 'kd': [0, 0, 0]}}
    assert robot_from_dict(good).name == 'r'
    with pytest.raises(RobotConfigError, match='lacks key'):
        robot_from_dict({k: v for k, v in good.items() if k != 'motor'})
    with pytest.raises(RobotConfigError, match='black_box set'):
        robot_from_dict(good, model_set='nope')
    with pytest.raises(RobotConfigError, match='gamma'):
        robot_from_dict(dict(good, wheels=[{'x': 1, 'y': 0, 'beta_deg': 0, 'gamma_deg': 0}] * 4))


def test_mecanum_model_sets():
    assert load_robot('mecanum').model_name == 'corrected'
    thesis = load_robot('mecanum', 'thesis')
    assert thesis.model[2].tau_s == pytest.approx(0.309)
    assert load_robot('mecanum').model[0].k == pytest.approx((0.891 + 0.930 + 0.966 + 1.09) / 4)
