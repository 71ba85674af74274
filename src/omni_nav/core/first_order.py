"""The first-order lag of the black-box model (thesis section 4.2), integrated exactly.

tau v' = k u - v with the input u held over a step of dt (zero-order hold),
and the position p' = v.  One implementation for everything that moves by
it: the simulated plant, the identification fit, the Ziegler-Nichols loop
and the emulated VESC motors.
"""
import math

import numpy as np


def lag_step(v0, u, k, tau, dt):
    """Exact zero-order-hold step of tau v' = k u - v.

    Returns (velocity after dt, displacement during dt).
    """
    target = k * u
    decay = math.exp(-dt / tau)
    v1 = target + (v0 - target) * decay
    dx = target * dt + (v0 - target) * tau * (1.0 - decay)
    return v1, dx


def lag_zoh_matrices(k, tau, period):
    """(A, B) of x[n+1] = A x[n] + B u[n] for the state x = (p, v): :func:`lag_step` on a basis."""
    v_free, p_free = lag_step(1.0, 0.0, k, tau, period)     # response to v0 = 1, u = 0
    v_forced, p_forced = lag_step(0.0, 1.0, k, tau, period)  # response to v0 = 0, u = 1
    return np.array([[1.0, p_free], [0.0, v_free]]), np.array([p_forced, v_forced])
