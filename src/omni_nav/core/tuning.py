"""Ziegler-Nichols tuning on the black-box model in simulation (thesis section 5.2.2).

G(s) = k / (s (tau s + 1)) under a continuous P controller never oscillates,
so, as in the thesis's Simulink set-up, the loop is the discrete one the
robot runs: the plant discretised with a zero-order hold at the control
period T, plus ``delay_samples`` of transport delay (the mocap and the
timer).  K_max is the gain where a closed-loop pole reaches the unit circle
and f_o the frequency of that pole.  Table 5.2 rules then give P, PI and
PID gains; the thesis started its trials from a fifth of the P rule.
"""
import math
from dataclasses import dataclass

import numpy as np

from omni_nav.core.first_order import lag_zoh_matrices


@dataclass(frozen=True)
class ZieglerNichols:
    """Ultimate gain and frequency, and the Table 5.2 gain sets."""

    k_max: float
    f_o: float           # [Hz]

    def rules(self):
        """{name: (kp, ki, kd)} for P, PI, PID and the thesis's start (P / 5)."""
        kp_p = 0.5 * self.k_max
        kp_pi = 0.45 * self.k_max
        kp_pid = 0.6 * self.k_max
        return {
            'P': (kp_p, 0.0, 0.0),
            'PI': (kp_pi, 1.2 * kp_pi * self.f_o, 0.0),
            'PID': (kp_pid, kp_pid * self.f_o, 0.125 * kp_pid / self.f_o),
            'thesis start (P / 5)': (kp_p / 5.0, 0.0, 0.0),
        }


def closed_loop_matrix(k, tau, period, delay_samples, kp):
    """State matrix of the P loop: ZOH plant (position, velocity) plus a delay line."""
    A, B = lag_zoh_matrices(k, tau, period)
    n = 2 + delay_samples
    M = np.zeros((n, n))
    M[:2, :2] = A
    if delay_samples == 0:
        M[:2, 0] -= B * kp
    else:
        M[:2, n - 1] = B                 # the oldest delayed command drives the plant
        for i in range(delay_samples - 1, 0, -1):
            M[2 + i, 2 + i - 1] = 1.0    # shift the delay line
        M[2, 0] = -kp                    # newest command from the position error
    return M


def ziegler_nichols(k, tau, period=0.01, delay_samples=1):
    """K_max and f_o of the discrete P loop (bisection on the spectral radius)."""
    def radius(kp):
        return max(abs(np.linalg.eigvals(closed_loop_matrix(k, tau, period, delay_samples, kp))))
    lo, hi = 1e-3, 1.0
    while radius(hi) < 1.0:
        hi *= 2.0
        if hi > 1e6:
            raise ValueError('the loop stays stable for every gain')
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if radius(mid) < 1.0 else (lo, mid)
    eig = np.linalg.eigvals(closed_loop_matrix(k, tau, period, delay_samples, hi))
    critical = eig[np.argmax(np.abs(eig))]
    f_o = abs(np.angle(critical)) / (2.0 * math.pi * period)
    return ZieglerNichols(hi, f_o)
