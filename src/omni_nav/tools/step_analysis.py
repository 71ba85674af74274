"""Per-axis step metrics of a recorded run, the comparison table and plots."""
import math

import numpy as np

from omni_nav.core.geometry import wrap_angle
from omni_nav.core.step_metrics import step_metrics

AXES = ('x', 'y', 'theta')


def axis_metrics(t, poses, goal):
    """StepMetrics per axis of poses (n, 3) sampled at t (starting at the step)."""
    t = np.asarray(t, dtype=float) - float(t[0])
    poses = np.asarray(poses, dtype=float)
    theta = np.unwrap(poses[:, 2])
    # Express the goal heading on the same branch as the final unwrapped heading.
    goal_theta = theta[-1] + wrap_angle(goal[2] - theta[-1])
    series = (poses[:, 0], poses[:, 1], theta)
    targets = (goal[0], goal[1], goal_theta)
    return {a: step_metrics(t, y, sp) for a, y, sp in zip(AXES, series, targets)}


def comparison_table(metrics, experiment=None):
    """Markdown table of our metrics beside the thesis's (if an experiment is given)."""
    head = '| axis | rise 10-90 % [s] | settling 5 % [s] | overshoot [%] | steady-state error | spec |'
    if experiment is not None:
        head = ('| axis | rise [s] ours / thesis | settling [s] ours / thesis '
                '| overshoot [%] ours / thesis | steady-state error ours / thesis | spec |')
    rows = [head, '|' + '---|' * 6]
    for axis in AXES:
        m = metrics[axis]
        spec = 'pass' if m.meets_spec() else 'FAIL'
        if experiment is None:
            rows.append('| %s | %.3f | %.3f | %.2f | %.4f | %s |' % (
                axis, m.rise_time_s, m.settling_time_s, m.overshoot_pct, m.steady_state_error, spec))
        else:
            sse, ov, st, rt = experiment.measured[axis]
            rows.append('| %s | %.3f / %.3f | %.3f / %.3f | %.2f / %.2f | %.4f / %.4f | %s |' % (
                axis, m.rise_time_s, rt, m.settling_time_s, st, m.overshoot_pct, ov,
                m.steady_state_error, sse, spec))
    return '\n'.join(rows)


def plot_step(path, t, poses, goal, title):
    """PNG of x, y, theta against time with the set-points, and the x-y path."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    t = np.asarray(t, dtype=float) - float(t[0])
    poses = np.asarray(poses, dtype=float)
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.8))
    theta = np.unwrap(poses[:, 2])
    goal_theta = theta[-1] + wrap_angle(goal[2] - theta[-1])
    for ax, label, y, sp in zip(axes[:3], ('x [m]', 'y [m]', 'theta [rad]'),
                                (poses[:, 0], poses[:, 1], theta), (goal[0], goal[1], goal_theta)):
        ax.plot(t, y, label='robot')
        ax.axhline(sp, color='k', linestyle='--', linewidth=0.8, label='set-point')
        ax.set_xlabel('t [s]')
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc='best')
    axes[3].plot(poses[:, 0], poses[:, 1])
    axes[3].plot([goal[0]], [goal[1]], 'k*', markersize=10)
    axes[3].set_aspect('equal', adjustable='datalim')
    axes[3].set_xlabel('x [m]')
    axes[3].set_ylabel('y [m]')
    axes[3].grid(True, alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def is_finite_metrics(metrics):
    """True when every metric of every axis is a finite number."""
    return all(math.isfinite(v) for m in metrics.values()
               for v in (m.rise_time_s, m.settling_time_s, m.overshoot_pct, m.steady_state_error))
