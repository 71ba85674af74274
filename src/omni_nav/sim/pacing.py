"""Pacing of a simulator's steps against the wall clock.

A simulator that owns ``/clock`` steps at ``rate_factor`` times real time.  When a
step comes late (a loaded host, a lockstep wait) the obvious schedule -- sleep
until ``wall0 + sim_s / rate_factor`` -- makes the lag up by running the next
steps back to back: sim time then races ahead of the wall clock in a burst, and
every node's wall-time transport delay grows by the burst's factor in sim time.
A pose that arrives 10 ms (wall) after the clock, during a burst at 8x, is 80 ms
late in sim time, and pid_controller's 50 ms pose watchdog would stop the robot
for a fault that only the simulator made (one suspect of a false stop in the
fault matrix's "poses in time, no fault"; not reproduced on demand).

:class:`Pacer` lets the schedule slip instead: at most ``max_lag_s`` of sim time
is made up at once; beyond that the clock runs slower than asked, never faster.
Stamps keep their spacing in sim time (nothing is dropped).  With the wall clock
as the stamp source (no ``/use_sim_time``) there is nothing to slip: the steps
must keep up with the wall clock, and ``max_lag_s`` is infinite.  Time comes from
the caller; nothing here sleeps.
"""
import math


class Pacer:
    """Wall-clock deadlines of simulation steps at ``rate_factor`` x real time."""

    def __init__(self, wall0, rate_factor=1.0, max_lag_s=math.inf):
        if not (math.isfinite(rate_factor) and rate_factor > 0):
            raise ValueError('rate factor must be a positive number, got %r' % (rate_factor,))
        if not max_lag_s >= 0:
            raise ValueError('max lag must be >= 0 s, got %r' % (max_lag_s,))
        self.wall0 = float(wall0)
        self.rate_factor = float(rate_factor)
        self.max_lag_wall = max_lag_s / self.rate_factor
        self.slipped_s = 0.0           # sim time the clock fell behind the asked rate, in total [s]

    def wait(self, sim_s, wall_now):
        """Wall seconds to sleep before the step that ends at ``sim_s`` (0: it is late)."""
        wait = self.wall0 + sim_s / self.rate_factor - wall_now
        if wait < -self.max_lag_wall:
            slip = -wait - self.max_lag_wall
            self.wall0 += slip
            self.slipped_s += slip * self.rate_factor
            wait = -self.max_lag_wall
        return max(0.0, wait)
