"""ros.realtime: the 100 Hz loop's scheduling helpers (bench/bench_ros.py measures their effect)."""
import os
import sys
import threading

import pytest

from omni_nav.ros.realtime import Writer, make_thread_realtime, tighten_switch_interval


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


class BlockingSink:
    """A subscriber's socket: ``write`` blocks while ``full`` is set, and records what it wrote."""

    def __init__(self):
        self.written = []
        self.free = threading.Event()
        self.free.set()
        self.more = threading.Condition()

    def write(self, msg):
        self.free.wait()
        with self.more:
            self.written.append(msg)
            self.more.notify_all()

    def wait_for(self, count, timeout=10.0):
        with self.more:
            return self.more.wait_for(lambda: len(self.written) >= count, timeout)


def test_the_writer_delivers_in_order_and_never_blocks_the_loop():
    sink, running = BlockingSink(), [True]
    writer = Writer(sink.write, 0, lambda: running[0], depth=3)
    try:
        for k in range(5):
            writer.publish(k)
        assert sink.wait_for(1)
        sink.free.clear()                                  # the socket is full from here on
        assert sink.wait_for(len(sink.written))            # whatever was written before stays
        before = list(sink.written)
        for k in range(5, 105):                            # the loop goes on: nothing blocks it
            writer.publish(k)
        sink.free.set()
        assert sink.wait_for(len(before) + 1)
        assert sink.written == sorted(sink.written)        # in order
        assert sink.written[-1] == 104                     # the newest is delivered
        assert len(sink.written) <= len(before) + 1 + 3    # a blocked write and 3 queued at most
    finally:
        running[0] = False
        sink.free.set()
        writer.thread.join(2.0)
    assert not writer.thread.is_alive()


def test_the_writer_thread_takes_the_priority_or_says_why_not():
    policies, running, wrote = [], [True], threading.Event()

    def write(_msg):
        policies.append(os.sched_getscheduler(0))
        wrote.set()
    writer = Writer(write, 10, lambda: running[0])
    writer.publish('first')
    assert wrote.wait(5.0)
    running[0] = False
    writer.thread.join(2.0)
    if writer.refused is None:
        assert policies == [os.SCHED_FIFO]
    else:
        assert 'rtprio' in writer.refused and policies == [os.SCHED_OTHER]
