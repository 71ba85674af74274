"""Latency settings for a node's periodic thread (the 100 Hz loop of thesis section 5.1.2).

Measured with the whole stack in the simulator (bench/bench_ros.py, README "Compute"), the
cmd_vel period at a receiver scattered for two reasons: the loop thread woke on time but waited
for the interpreter lock that another thread of the node held (CPython hands it over only every
``sys.getswitchinterval()``, 5 ms by default), and each message then waited for the publisher's
queue thread to write it.  :func:`tighten_switch_interval` shortens the first wait.  Writing from
the loop thread itself (``queue_size=None``) was measured with the rest and then taken back: in one
clean-clone CI run the controller stopped answering the lockstep clock (navigation.test), and a
synchronous write blocks the loop whenever a subscriber's socket is full.
:func:`make_thread_realtime` optionally gives the loop thread a SCHED_FIFO priority,
which only a loaded host needs and only a permitted user (root, or ``rtprio`` in
/etc/security/limits.conf) gets.
"""
import os
import sys


def tighten_switch_interval(seconds):
    """Hand the interpreter lock to a waiting thread after ``seconds`` instead of 5 ms."""
    sys.setswitchinterval(seconds)


def make_thread_realtime(priority):
    """SCHED_FIFO at ``priority`` (1-99) for the calling thread; 0 leaves it alone.

    Returns None on success or when ``priority`` is 0, else why it was refused (the thread
    keeps the normal scheduler: the node runs, with the jitter of a normal thread)."""
    if priority <= 0:
        return None
    if not hasattr(os, 'sched_setscheduler'):
        return 'this platform has no sched_setscheduler'
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(int(priority)))  # 0: this thread
    except (OSError, ValueError) as err:
        return '%s (needs root or an rtprio limit of at least %d)' % (err, priority)
    return None
