"""Step-response metrics as in thesis section 5.1.1 (Fig. 5.2, Table 5.1).

- rise time: 10 % -> 90 % of the change from the initial to the final value;
- settling time: from the step start until the response stays within 5 % of
  the change around the final value;
- overshoot: peak beyond the final value, in % of the change;
- steady-state error: |set-point - final value|.
The final value is the mean of the last ``final_window_s`` of the record.
"""
import math
from dataclasses import dataclass

import numpy as np

# Thesis Table 5.1.
SPEC_OVERSHOOT_PCT = 5.0
SPEC_STEADY_STATE_ERROR_M = 0.04


@dataclass(frozen=True)
class StepMetrics:
    """Metrics of one axis [s, s, %, unit of the axis]."""

    rise_time_s: float
    settling_time_s: float
    overshoot_pct: float
    steady_state_error: float

    def meets_spec(self):
        """True if overshoot and steady-state error meet Table 5.1."""
        return (self.overshoot_pct <= SPEC_OVERSHOOT_PCT
                and self.steady_state_error <= SPEC_STEADY_STATE_ERROR_M)


def _first_crossing(t, y, level, rising):
    hits = np.nonzero(y >= level if rising else y <= level)[0]
    if hits.size == 0:
        return math.nan
    i = hits[0]
    if i == 0:
        return float(t[0])
    # Linear interpolation between the samples around the crossing.
    y0, y1 = y[i - 1], y[i]
    frac = 0.0 if y1 == y0 else (level - y0) / (y1 - y0)
    return float(t[i - 1] + frac * (t[i] - t[i - 1]))


def step_metrics(t, y, setpoint, settle_band=0.05, final_window_s=0.5):
    """Compute :class:`StepMetrics` of samples ``y`` at times ``t``.

    ``t`` starts at the step; angles must be unwrapped by the caller.
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if t.size < 3 or t.size != y.size:
        raise ValueError('need at least 3 matching samples of t and y')
    window = t >= t[-1] - final_window_s
    y_final = float(np.mean(y[window]))
    y0 = float(y[0])
    change = y_final - y0
    if abs(change) < 1e-9:
        return StepMetrics(math.nan, 0.0, 0.0, abs(setpoint - y_final))
    rising = change > 0
    t10 = _first_crossing(t, y, y0 + 0.1 * change, rising)
    t90 = _first_crossing(t, y, y0 + 0.9 * change, rising)
    outside = np.nonzero(np.abs(y - y_final) > settle_band * abs(change))[0]
    settling = 0.0 if outside.size == 0 else float(t[min(outside[-1] + 1, t.size - 1)] - t[0])
    peak = float(np.max(y) if rising else np.min(y))
    overshoot = max(0.0, (peak - y_final) / change * 100.0)
    return StepMetrics(t90 - t10, settling, overshoot, abs(setpoint - y_final))
