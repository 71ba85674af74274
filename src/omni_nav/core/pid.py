"""Discrete PID for one axis (thesis sections 5.1.2 and 5.2).

- Integral: Tustin (trapezoidal) integration of Ki * e, eq. 5.4.
- Derivative: Kd s / (1 + Kd/(Kp N) s) of eq. 5.9, discretised with Tustin.
- Anti-windup: back-calculation (Astrom and Rundqwist), the integrator is
  driven by (u_sat - u) / Tt with Tt = sqrt(Ti * Td), or Ti when Td = 0,
  where Ti = Kp / Ki and Td = Kd / Kp.  Optionally (beyond the thesis) the
  integrator only runs while |error| <= ``integral_zone`` and is emptied
  outside it: a set-point that moves ahead of the robot (continuous
  subgoals) does not wind it up, and an integral held outside the zone
  cannot balance the P term there (it held the robot 0.2 m short of the
  goal, at the zone's edge, once a feedforward made it overshoot).
The caller supplies dt on every call; nothing here reads a clock.
"""
import math
from dataclasses import dataclass


@dataclass(frozen=True)
class PIDGains:
    """Gains and limits of one PID.  ``output_limit`` <= 0 means unlimited."""

    kp: float
    ki: float = 0.0
    kd: float = 0.0
    n_filter: float = 10.0
    output_limit: float = 0.0
    integral_zone: float = 0.0       # integrate only while |error| <= this; 0 = always

    def validate(self):
        """Raise ValueError on a gain set the discrete PID cannot use."""
        for name in ('kp', 'ki', 'kd', 'n_filter', 'output_limit', 'integral_zone'):
            value = getattr(self, name)
            if not math.isfinite(value):
                raise ValueError('%s must be finite, got %r' % (name, value))
        if self.kp < 0 or self.ki < 0 or self.kd < 0:
            raise ValueError('gains must be >= 0 (kp=%g ki=%g kd=%g)' % (self.kp, self.ki, self.kd))
        if self.kd > 0 and self.kp <= 0:
            raise ValueError('the derivative filter of eq. 5.9 needs kp > 0 when kd > 0')
        if self.ki > 0 and self.kp <= 0:
            raise ValueError('back-calculation Tt = sqrt(Ti Td) needs kp > 0 when ki > 0')
        if self.n_filter <= 0:
            raise ValueError('n_filter must be > 0')
        return self

    @property
    def tracking_time_s(self):
        """Tt of the back-calculation anti-windup (inf without integral action)."""
        if self.ki <= 0:
            return math.inf
        ti = self.kp / self.ki
        if self.kd <= 0:
            return ti
        return math.sqrt(ti * self.kd / self.kp)


class PID:
    """One-axis discrete PID with filtered derivative and anti-windup.

    Use :meth:`update` when the PID saturates its own output, or
    :meth:`compute` then :meth:`track` when the caller saturates (for example
    the norm of the linear velocity vector) and feeds back what it applied.
    """

    def __init__(self, gains):
        self.gains = gains.validate()
        self.reset()

    def reset(self):
        """Zero the integrator, the derivative filter and the error memory."""
        self.p_term = 0.0
        self.i_term = 0.0
        self.d_term = 0.0
        self._prev_error = None
        self._last_dt = 0.0
        self._last_raw = 0.0

    def reset_integral(self):
        """Zero the integrator only."""
        self.i_term = 0.0

    def set_gains(self, gains):
        """Swap gains, keeping the integrator (bumpless for small changes)."""
        self.gains = gains.validate()

    def compute(self, error, dt, integrate=True):
        """Raw (unsaturated) output for ``error`` after ``dt`` seconds; ``integrate`` False holds the integrator."""
        if dt <= 0 or not math.isfinite(dt):
            raise ValueError('dt must be a positive finite number, got %r' % dt)
        g = self.gains
        prev = error if self._prev_error is None else self._prev_error
        self.p_term = g.kp * error
        if g.integral_zone > 0 and abs(error) > g.integral_zone:
            self.i_term = 0.0
        elif integrate and g.ki > 0:
            self.i_term += g.ki * dt * 0.5 * (error + prev)
        if g.kd > 0:
            tf = g.kd / (g.kp * g.n_filter)
            self.d_term = ((2.0 * tf - dt) * self.d_term + 2.0 * g.kd * (error - prev)) / (2.0 * tf + dt)
        self._prev_error = error
        self._last_dt = dt
        self._last_raw = self.p_term + self.i_term + self.d_term
        return self._last_raw

    def track(self, applied):
        """Back-calculation: pull the integrator towards the applied output."""
        tt = self.gains.tracking_time_s
        if self.gains.ki > 0 and math.isfinite(tt):
            self.i_term += self._last_dt / tt * (applied - self._last_raw)

    def update(self, error, dt):
        """Compute, saturate to ``output_limit`` and apply anti-windup."""
        raw = self.compute(error, dt)
        limit = self.gains.output_limit
        applied = max(-limit, min(limit, raw)) if limit > 0 else raw
        self.track(applied)
        return applied
