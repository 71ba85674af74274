"""Pose watchdog: the deadline of the newest pose (thesis section 5.1.2, mocap lost -> stop).

The thesis stops the robot when no pose came for 50 ms.  Checked only at the
100 Hz control ticks against the time a pose was *received*, that stop comes
up to one period late (worst case 60 ms), and a receiver that falls behind its
own clock (a loaded host, where one thread reads a backlog of ``/clock``
before another reads the pose waiting on its socket) stops the robot while
poses arrive in time.  This watchdog instead

- times a pose from its header stamp, where the data was made, plus the
  stream's usual transport delay: the median of (arrival - stamp) over the
  last ``window`` poses.  A pose read late by a busy receiver (or early, by a
  receiver whose clock lags) is timed as when it usually arrives; a constant
  latency (100 ms late mocap) or a clock offset between hosts is absorbed;
  a stream that stops goes stale, and so, until the median has followed, does
  one whose latency jumps;
- declares the pose stale at the first tick after which the *next* tick
  would be past the deadline, so the zero command goes out no later than
  ``timeout_s`` after the pose could have arrived, whatever the phase of the
  ticks.

Time comes from the caller.
"""
import collections
import math
import statistics


class PoseWatchdog:
    """Deadline ``timeout_s`` after the newest pose, checked at ticks ``period_s`` apart."""

    def __init__(self, timeout_s, period_s, window=50):
        if not (math.isfinite(timeout_s) and timeout_s > 0):
            raise ValueError('pose timeout must be a positive number, got %r' % (timeout_s,))
        if not (math.isfinite(period_s) and 0 < period_s < timeout_s):
            raise ValueError('control period (%r s) must be positive and shorter than the pose '
                             'timeout (%r s)' % (period_s, timeout_s))
        self.timeout_s = float(timeout_s)
        self.period_s = float(period_s)
        self.window = int(window)
        self.reset()

    def reset(self):
        """Forget the stream (the clock jumped back: a restarted simulation)."""
        self.arrival = None           # when the newest pose usually arrives [s]
        self.delays = collections.deque(maxlen=self.window)    # arrival - stamp of the last poses
        self.usual_delay = None       # their median [s]
        self.delay = 0.0              # arrival - stamp of the newest pose [s]

    def note(self, stamp, received):
        """A pose stamped ``stamp`` (0: none, its arrival is used) arrived at ``received``."""
        stamp = float(stamp) if stamp and math.isfinite(stamp) else received
        self.delay = received - stamp
        self.delays.append(self.delay)
        self.usual_delay = statistics.median(self.delays)
        arrival = stamp + self.usual_delay
        if self.arrival is None or arrival >= self.arrival:
            self.arrival = arrival

    @property
    def late_by(self):
        """How much later than the stream's usual delay the newest pose arrived [s]."""
        return 0.0 if self.usual_delay is None else self.delay - self.usual_delay

    def age(self, now):
        """Time since the newest pose could have arrived [s]; inf before the first."""
        return math.inf if self.arrival is None else now - self.arrival

    def stale(self, now):
        """True once the tick after ``now`` would come later than the deadline."""
        return self.age(now) + self.period_s > self.timeout_s
