"""Pose watchdog: the deadline of the newest pose (thesis section 5.1.2, mocap lost -> stop).

The thesis stops the robot when no pose came for 50 ms.  Checked only at the
100 Hz control ticks against the time a pose was *received*, that stop comes
up to one period late (worst case 60 ms), and a receiver that falls behind its
own clock (a loaded host, where one thread reads a backlog of ``/clock``
before another reads the pose waiting on its socket) stops the robot while
poses arrive in time.  This watchdog instead

- ages a pose from its header stamp, where the data was made (the receive
  time when the stamp is zero, or when it lies ahead of the receiver's
  clock: a clock offset is never taken as freshness);
- declares the pose stale at the first tick after which the *next* tick
  would be past the deadline, so the zero command goes out no later than
  ``timeout_s`` after the pose was made, whatever the phase of the ticks.

Time comes from the caller.
"""
import math


class PoseWatchdog:
    """Deadline ``timeout_s`` after the newest pose, checked at ticks ``period_s`` apart."""

    def __init__(self, timeout_s, period_s):
        if not (math.isfinite(timeout_s) and timeout_s > 0):
            raise ValueError('pose timeout must be a positive number, got %r' % (timeout_s,))
        if not (math.isfinite(period_s) and 0 < period_s < timeout_s):
            raise ValueError('control period (%r s) must be positive and shorter than the pose '
                             'timeout (%r s)' % (period_s, timeout_s))
        self.timeout_s = float(timeout_s)
        self.period_s = float(period_s)
        self.made = None              # when the newest pose was made [s]
        self.transport_delay = 0.0    # received - stamp of the newest pose [s]; < 0: stamp ahead
        self.clock_ahead = False      # the newest stamp was ahead of the receiver's clock

    def note(self, stamp, received):
        """A pose stamped ``stamp`` (0: none) arrived at ``received``; return when it was made."""
        stamp = float(stamp) if stamp and math.isfinite(stamp) else received
        self.transport_delay = received - stamp
        self.clock_ahead = -self.transport_delay > self.timeout_s
        made = min(stamp, received)
        if self.made is None or made >= self.made:
            self.made = made
        return self.made

    def age(self, now):
        """Age of the newest pose at ``now`` [s]; inf before the first."""
        return math.inf if self.made is None else now - self.made

    def stale(self, now):
        """True once the tick after ``now`` would come later than the deadline."""
        return self.age(now) + self.period_s > self.timeout_s

    def reset(self):
        """Forget the poses (the clock jumped back: a restarted simulation)."""
        self.made = None
