"""Black-box model identification from step tests (thesis section 4.2.1).

Per axis, G(s) = k / (s (tau s + 1)) from commanded world velocity to
position.  Step segments are found where the command on one axis jumps
from about zero to a steady non-zero value while the other axes stay at
about zero; each segment (up to the next step) is fitted by least squares:
the model is simulated with the recorded, piecewise-constant command from
the recorded initial position at rest, and k, tau minimise the position
error.  One row per segment and the mean per axis, as Tables 4.3-4.4.
"""
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from omni_nav.core.first_order import lag_step

AXES = ('x', 'y', 'theta')


class IdentificationError(ValueError):
    """The data cannot give a model; the message says what is missing."""


@dataclass(frozen=True)
class SegmentFit:
    """One fitted step: axis, command level, k, tau and the fit's RMS error."""

    axis: str
    command: float
    t_start: float
    duration_s: float
    k: float
    tau_s: float
    rmse: float


def simulate_axis(t, u, p0, k, tau):
    """Positions at ``t`` of the axis model from rest at p0 with command ``u`` held per sample."""
    p = np.empty_like(t)
    p[0] = p0
    v = 0.0
    for i in range(1, len(t)):
        v, dx = lag_step(v, u[i - 1], k, tau, t[i] - t[i - 1])
        p[i] = p[i - 1] + dx
    return p


def find_steps(t, u_world, min_level=(0.05, 0.05, 0.2), quiet=(0.02, 0.02, 0.05), min_duration_s=0.5):
    """Segments (axis, i_start, i_end) where one axis steps from rest to a steady level."""
    t = np.asarray(t, dtype=float)
    u = np.asarray(u_world, dtype=float)
    segments = []
    for a in range(3):
        others = [b for b in range(3) if b != a]
        active = np.abs(u[:, a]) >= min_level[a]
        calm = np.all(np.abs(u[:, others]) <= np.array([quiet[b] for b in others]), axis=1)
        starts = np.nonzero(active[1:] & ~active[:-1] & (np.abs(u[:-1, a]) <= quiet[a]))[0] + 1
        if active[0]:
            starts = np.concatenate([[0], starts])
        for s in starts:
            level = u[s, a]
            steady = np.abs(u[s:, a] - level) <= 0.05 * abs(level) + 1e-9
            run = int(np.argmin(steady)) if not steady.all() else steady.size
            if run == 0 or t[min(s + run, len(t) - 1)] - t[s] < min_duration_s:
                continue
            # Keep the response until the next step on any axis begins (or the end).
            nxt = [x for x in np.nonzero(np.any(np.abs(u) >= np.array(min_level), axis=1)
                                         & (np.arange(len(t)) > s + run))[0]][:1]
            end = int(nxt[0]) if nxt else len(t) - 1
            if calm[s:s + run].all():
                segments.append((AXES[a], int(s), end))
    return sorted(segments, key=lambda seg: seg[1])


def fit_segment(t, u, p, axis):
    """Least-squares k, tau of one segment (t from its start)."""
    t = np.asarray(t, dtype=float) - t[0]
    p = np.asarray(p, dtype=float)

    def residual(params):
        k, tau = params
        return simulate_axis(t, u, p[0], k, tau) - p

    fit = least_squares(residual, x0=(0.8, 0.2), bounds=([0.01, 0.005], [5.0, 5.0]))
    rmse = float(np.sqrt(np.mean(fit.fun ** 2)))
    steady = u[np.abs(u) > 0]
    return SegmentFit(axis, float(np.median(steady)) if steady.size else 0.0, 0.0, float(t[-1]),
                      float(fit.x[0]), float(fit.x[1]), rmse)


def identify(t, u_world, pose, min_duration_s=0.5):
    """Fit every step segment of a record: (list of SegmentFit, {axis: (k mean, tau mean)})."""
    t = np.asarray(t, dtype=float)
    u_world = np.asarray(u_world, dtype=float)
    pose = np.asarray(pose, dtype=float).copy()
    if t.size < 10:
        raise IdentificationError('only %d samples: record at least a few seconds of steps' % t.size)
    pose[:, 2] = np.unwrap(pose[:, 2])
    segments = find_steps(t, u_world, min_duration_s=min_duration_s)
    if not segments:
        raise IdentificationError('no step found: command one axis at a time from rest to a steady '
                                  'velocity for at least %.1f s' % min_duration_s)
    fits = []
    for axis, i0, i1 in segments:
        a = AXES.index(axis)
        fit = fit_segment(t[i0:i1 + 1], u_world[i0:i1 + 1, a], pose[i0:i1 + 1, a], axis)
        fits.append(SegmentFit(axis, fit.command, float(t[i0]), fit.duration_s, fit.k, fit.tau_s, fit.rmse))
    means = {}
    for axis in AXES:
        rows = [f for f in fits if f.axis == axis]
        if rows:
            means[axis] = (float(np.mean([f.k for f in rows])), float(np.mean([f.tau_s for f in rows])))
    return fits, means


def world_commands(t_cmd, cmd_body, t_pose, pose):
    """Resample body-frame commands at the pose times and rotate them into the map frame."""
    t_cmd = np.asarray(t_cmd, dtype=float)
    cmd_body = np.asarray(cmd_body, dtype=float)
    t_pose = np.asarray(t_pose, dtype=float)
    idx = np.searchsorted(t_cmd, t_pose, side='right') - 1
    held = np.where(idx[:, None] >= 0, cmd_body[np.clip(idx, 0, None)], 0.0)
    th = np.asarray(pose, dtype=float)[:, 2]
    c, s = np.cos(th), np.sin(th)
    return np.stack([c * held[:, 0] - s * held[:, 1], s * held[:, 0] + c * held[:, 1], held[:, 2]], axis=1)
