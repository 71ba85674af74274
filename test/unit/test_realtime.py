"""ros.realtime: the 100 Hz loop's scheduling helpers (bench/bench_ros.py measures their effect)."""
import os
import sys
import threading

import pytest

from omni_nav.ros.realtime import make_thread_realtime, tighten_switch_interval


def in_thread(func):
    """Run ``func`` in a fresh thread (scheduling changes stay there); its return value."""
    out = []
    thread = threading.Thread(target=lambda: out.append(func()))
    thread.start()
    thread.join()
    return out[0]


def test_priority_zero_keeps_the_normal_scheduler():
    assert in_thread(lambda: (make_thread_realtime(0), os.sched_getscheduler(0))) == (None, os.SCHED_OTHER)


def test_an_impossible_priority_is_refused_with_the_reason_and_the_thread_keeps_running():
    refused, policy = in_thread(lambda: (make_thread_realtime(200), os.sched_getscheduler(0)))
    assert 'rtprio' in refused
    assert policy == os.SCHED_OTHER


def test_a_permitted_priority_applies_to_the_calling_thread_only():
    def attempt():
        return make_thread_realtime(10), os.sched_getscheduler(0)
    refused, policy = in_thread(attempt)
    if refused:
        pytest.skip('SCHED_FIFO not permitted here: %s' % refused)
    assert policy == os.SCHED_FIFO
    assert os.sched_getscheduler(0) == os.SCHED_OTHER       # this thread untouched


def test_switch_interval():
    before = sys.getswitchinterval()
    try:
        tighten_switch_interval(0.0005)
        assert sys.getswitchinterval() == pytest.approx(0.0005)
    finally:
        sys.setswitchinterval(before)
