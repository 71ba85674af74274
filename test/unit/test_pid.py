"""Discrete PID of thesis section 5.2: Tustin, filtered D, back-calculation."""
import math

import numpy as np
import pytest

from omni_nav.core.pid import PID, PIDGains


def test_proportional_only():
    pid = PID(PIDGains(kp=2.0))
    assert pid.update(0.3, 0.01) == pytest.approx(0.6)
    assert pid.i_term == 0.0 and pid.d_term == 0.0


def test_tustin_integral_of_a_ramp_is_exact():
    # The trapezoid rule integrates a linear error exactly: int_0^1 t dt = 0.5.
    pid = PID(PIDGains(kp=1.0, ki=1.0))
    dt = 0.1
    for k in range(11):
        pid.compute(k * dt, dt)
    assert pid.i_term == pytest.approx(0.5, abs=1e-12)


def test_filtered_derivative_matches_continuous_response():
    # Kd s / (1 + Tf s) on a unit step of e: impulse (Kd/Tf) exp(-t/Tf).
    kp, kd, n = 1.0, 0.5, 10.0
    tf = kd / (kp * n)
    pid = PID(PIDGains(kp=kp, kd=kd, n_filter=n))
    dt = 1e-4
    pid.compute(0.0, dt)
    out = [pid.compute(1.0, dt) - kp for _ in range(2000)]
    t = dt * np.arange(1, 2001)
    # Tustin's bilinear map gives the continuous response at the sample midpoints.
    expected = kd / tf * np.exp(-(t - dt / 2) / tf)
    np.testing.assert_allclose(out[20:], expected[20:], rtol=2e-3)


def test_tracking_time_rule():
    assert PIDGains(kp=2.0, ki=0.5, kd=0.4).tracking_time_s == pytest.approx(math.sqrt(4.0 * 0.2))
    assert PIDGains(kp=2.0, ki=0.5).tracking_time_s == pytest.approx(4.0)
    assert PIDGains(kp=2.0).tracking_time_s == math.inf


def _pi_on_integrator(anti_windup):
    """PI on y' = u with |u| <= 1, step of 5: returns the peak of y."""
    gains = PIDGains(kp=1.0, ki=1.0, output_limit=1.0)
    pid = PID(gains)
    y, dt, peak = 0.0, 0.01, 0.0
    for _ in range(3000):
        raw = pid.compute(5.0 - y, dt)
        u = max(-1.0, min(1.0, raw))
        if anti_windup:
            pid.track(u)
        y += u * dt
        peak = max(peak, y)
    return peak, y


def test_anti_windup_lowers_overshoot_after_saturation():
    peak_plain, _ = _pi_on_integrator(False)
    peak_aw, final_aw = _pi_on_integrator(True)
    assert peak_plain > 5.0 * 1.3
    assert peak_aw < peak_plain - 1.0
    assert final_aw == pytest.approx(5.0, abs=0.05)


def test_update_saturates_output():
    pid = PID(PIDGains(kp=10.0, output_limit=1.2))
    assert pid.update(1.0, 0.01) == pytest.approx(1.2)
    assert pid.update(-1.0, 0.01) == pytest.approx(-1.2)


def test_reset_clears_state():
    pid = PID(PIDGains(kp=1.0, ki=1.0, kd=0.1))
    for _ in range(10):
        pid.update(1.0, 0.01)
    pid.reset()
    assert (pid.i_term, pid.d_term, pid.p_term) == (0.0, 0.0, 0.0)


@pytest.mark.parametrize('gains', [dict(kp=-1.0), dict(kp=0.0, kd=1.0), dict(kp=0.0, ki=1.0),
                                   dict(kp=1.0, n_filter=0.0), dict(kp=math.nan)])
def test_invalid_gains_are_refused(gains):
    with pytest.raises(ValueError):
        PIDGains(**gains).validate()


@pytest.mark.parametrize('dt', [0.0, -0.01, math.nan])
def test_bad_dt_is_refused(dt):
    with pytest.raises(ValueError):
        PID(PIDGains(kp=1.0)).compute(1.0, dt)


def test_integral_zone_stops_integration_far_from_the_setpoint():
    pid = PID(PIDGains(kp=1.0, ki=1.0, integral_zone=0.1))
    for _ in range(10):
        pid.compute(1.0, 0.01)
    assert pid.i_term == 0.0
    for _ in range(10):
        pid.compute(0.05, 0.01)
    assert pid.i_term > 0.0


def test_leaving_the_integral_zone_empties_the_integrator():
    """A held integral outside the zone would balance the P term at the zone's edge for ever
    (kp e = -i: the error stays, the integrator never runs again)."""
    pid = PID(PIDGains(kp=1.0, ki=5.0, integral_zone=0.1))
    for _ in range(100):
        pid.compute(-0.08, 0.01)
    assert pid.i_term < -0.03
    assert pid.compute(0.2, 0.01) == pytest.approx(0.2)
    assert pid.i_term == 0.0


def test_back_calculation_settles_where_integration_and_tracking_balance():
    """PI (kp 1, ki 1: Tt = Ti = kp / ki = 1 s) held in saturation at 0.5 by a constant error 1:
    the integrator stops where ki e = (raw - 0.5) / Tt, i.e. raw = 1.5 and the integral 0.5
    (without back-calculation it would grow without bound)."""
    pid = PID(PIDGains(kp=1.0, ki=1.0, kd=0.0, output_limit=0.5))
    for _ in range(3000):
        assert pid.update(1.0, 0.01) == 0.5
    # Each sample integrates ki e dt = 0.01 and tracking takes exactly that back.
    assert pid.i_term == pytest.approx(0.49, abs=1e-6)
    assert pid.compute(1.0, 0.01) == pytest.approx(1.5, abs=1e-6)


def test_zero_gains_and_a_small_derivative_filter_are_valid():
    PIDGains(kp=0.0, ki=0.0, kd=0.0).validate()          # an axis left uncontrolled
    PIDGains(kp=0.5, ki=0.0, kd=0.0).validate()
    PIDGains(kp=1.0, ki=0.0, kd=0.1, n_filter=0.5).validate()


def test_reset_integral_empties_only_the_integrator():
    pid = PID(PIDGains(kp=1.0, ki=1.0, kd=0.1))
    for _ in range(10):
        pid.compute(0.5, 0.01)
    d_term = pid.d_term
    pid.reset_integral()
    assert pid.i_term == 0.0 and pid.d_term == d_term
    assert pid.compute(0.5, 0.01, integrate=False) == pytest.approx(0.5 + pid.d_term)
