"""core.pose_watchdog: the zero command is out by the deadline, and only then."""
import math

import pytest

from omni_nav.core.pose_watchdog import PoseWatchdog

TIMEOUT, PERIOD = 0.05, 0.01


def first_stale_tick(watchdog, phase):
    """Ticks at phase + k * PERIOD after a last pose at t = 0: the first stale one."""
    k = 0
    while not watchdog.stale(phase + k * PERIOD):
        k += 1
    return phase + k * PERIOD


@pytest.mark.parametrize('phase', [0.0, 0.0001, 0.0033, 0.0083, 0.00999])
def test_the_stop_tick_is_never_past_the_deadline_whatever_the_phase(phase):
    watchdog = PoseWatchdog(TIMEOUT, PERIOD)
    watchdog.note(0.0, 0.0)
    stop = first_stale_tick(watchdog, phase)
    assert TIMEOUT - PERIOD < stop <= TIMEOUT + 1e-12


def test_poses_at_the_mocap_rate_never_go_stale():
    watchdog = PoseWatchdog(TIMEOUT, PERIOD)
    for k in range(1200):                      # 120 Hz poses, a control tick after each
        t = k / 120.0
        watchdog.note(t, t + 0.002)
        assert not watchdog.stale(t + 0.008)


def test_age_is_counted_from_the_stamp_not_from_the_arrival():
    watchdog = PoseWatchdog(TIMEOUT, PERIOD)
    watchdog.note(1.0, 1.03)                   # 30 ms in transport
    assert watchdog.age(1.03) == pytest.approx(0.03)
    assert not watchdog.stale(1.031)           # its next tick (1.041) is before 1.05
    assert watchdog.stale(1.041)               # its next tick (1.051) would be past


def test_a_pose_born_stale_stops_and_reports_its_transport_delay():
    watchdog = PoseWatchdog(TIMEOUT, PERIOD)
    watchdog.note(1.0, 1.2)
    assert watchdog.stale(1.2)
    assert watchdog.transport_delay == pytest.approx(0.2)


def test_a_stamp_ahead_of_the_clock_is_aged_from_its_arrival():
    watchdog = PoseWatchdog(TIMEOUT, PERIOD)
    watchdog.note(5.0, 1.0)                    # a host clock 4 s ahead
    assert watchdog.clock_ahead
    assert watchdog.age(1.02) == pytest.approx(0.02)
    assert watchdog.stale(1.045)


def test_a_zero_stamp_uses_the_arrival_and_an_older_pose_never_rewinds_the_deadline():
    watchdog = PoseWatchdog(TIMEOUT, PERIOD)
    watchdog.note(0.0, 2.0)
    assert watchdog.age(2.0) == 0.0
    watchdog.note(1.99, 2.01)                  # out of order: the newer pose counts
    assert watchdog.age(2.02) == pytest.approx(0.02)


def test_no_pose_is_stale_and_reset_forgets():
    watchdog = PoseWatchdog(TIMEOUT, PERIOD)
    assert watchdog.stale(0.0) and math.isinf(watchdog.age(0.0))
    watchdog.note(1.0, 1.0)
    watchdog.reset()
    assert watchdog.stale(1.0)


@pytest.mark.parametrize('timeout, period', [(0.0, 0.01), (math.nan, 0.01), (0.05, 0.05), (0.05, 0.0)])
def test_bad_timeouts_are_refused(timeout, period):
    with pytest.raises(ValueError):
        PoseWatchdog(timeout, period)
