"""Per-axis step metrics of a recorded run, the comparison table and plots."""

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


def plot_step(path, t, poses, goal, title, setpoints=None):
    """PNG of x, y, theta against time with the set-points, and the x-y path.

    ``setpoints``: optional (times, poses) of a piecewise-constant set-point;
    without it the single ``goal`` is drawn.
    """
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    t0 = float(t[0])
    t = np.asarray(t, dtype=float) - t0
    poses = np.asarray(poses, dtype=float)
    theta = np.unwrap(poses[:, 2])
    if setpoints is None:
        sp_t, sp = np.array([0.0]), np.asarray([goal], dtype=float)
    else:
        sp_t, sp = np.asarray(setpoints[0], dtype=float) - t0, np.asarray(setpoints[1], dtype=float)
    sp_theta = np.array([np.interp(st, t, theta) + wrap_angle(v - np.interp(st, t, theta))
                         for st, v in zip(sp_t, sp[:, 2])])
    fig, axes = plt.subplots(1, 4, figsize=(16, 3.8))
    for ax, label, y, spv in zip(axes[:3], ('x [m]', 'y [m]', 'theta [rad]'),
                                 (poses[:, 0], poses[:, 1], theta), (sp[:, 0], sp[:, 1], sp_theta)):
        ax.plot(t, y, label='robot')
        ax.step(np.append(sp_t, t[-1]), np.append(spv, spv[-1]), where='post', color='k',
                linestyle='--', linewidth=0.8, label='set-point')
        ax.set_xlabel('t [s]')
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc='best')
    axes[3].plot(poses[:, 0], poses[:, 1])
    axes[3].plot(sp[:, 0], sp[:, 1], 'k*', markersize=10)
    axes[3].set_aspect('equal', adjustable='datalim')
    axes[3].set_xlabel('x [m]')
    axes[3].set_ylabel('y [m]')
    axes[3].grid(True, alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def split_by_setpoint(t_pose, poses, t_sp, setpoints, min_step=(0.1, 0.1, 0.1)):
    """Segments [(target, t, poses)] of a run: a new one at each set-point jump >= min_step."""
    t_pose = np.asarray(t_pose, dtype=float)
    starts, targets = [], []
    for ts, sp in zip(t_sp, np.asarray(setpoints, dtype=float)):
        if targets:
            d = np.abs(np.array([sp[0] - targets[-1][0], sp[1] - targets[-1][1],
                                 wrap_angle(sp[2] - targets[-1][2])]))
            if np.all(d < np.asarray(min_step)):
                targets[-1] = sp
                continue
        starts.append(ts)
        targets.append(sp)
    out = []
    for i, (ts, sp) in enumerate(zip(starts, targets)):
        end = starts[i + 1] if i + 1 < len(starts) else np.inf
        mask = (t_pose >= ts) & (t_pose < end)
        if mask.sum() >= 3:
            out.append((tuple(sp), t_pose[mask], np.asarray(poses)[mask]))
    return out
