"""The headless runner's trajectories do not change when it is made faster.

A generated BARN-like world (seed 42 of bench_generated's sweep) driven by the
improved stack with late, noisy sensors and lost scans (every random stream
of the simulation is used) is compared with the trajectory recorded in
``data/runner_golden.csv`` before the runner's speed-ups (issue 16).  A
change meant to alter the navigation's behaviour regenerates the file
(``/usr/bin/python3 test/unit/test_runner_golden.py``) and says so in its
commit; a speed-up must pass unchanged.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', 'src')))

from omni_nav.core.navigation import nav_params  # noqa: E402
from omni_nav.core.position_controller import ControllerParams  # noqa: E402
from omni_nav.core.robot import load_robot  # noqa: E402
from omni_nav.sim.barn import SUCCESS_RADIUS_M  # noqa: E402
from omni_nav.sim.barn_generator import generate, sweep  # noqa: E402
from omni_nav.sim.faults import Faults  # noqa: E402
from omni_nav.sim.runner import Scenario, run_scenario  # noqa: E402

GOLDEN = os.path.join(os.path.dirname(__file__), 'data', 'runner_golden.csv')
EVERY = 12          # mocap samples between rows (0.1 s)


def golden_run():
    """(rows of t, x, y, theta, vx, vy, wz every 0.1 s; outcome) of the reference run."""
    robot = load_robot('mecanum')
    case, _ = generate(*sweep(43)[42], robot.footprint)
    run = run_scenario(Scenario(robot, case.start, [case.goal], world=case.world, nav=nav_params(robot, 'improved'),
                                timeout_s=30.0, success_radius_m=SUCCESS_RADIUS_M, settle_after_s=0.0,
                                params=ControllerParams(kp=(2.0, 2.0, 2.0)), stop_on_collision=True, seed=3,
                                faults=Faults(pose_noise_std=(0.005, 0.005, 0.005), scan_drop_prob=0.05,
                                              latency_s=0.1)))
    rows = np.column_stack([run.t, run.pose, run.cmd_body])[::EVERY]
    outcome = np.array([run.reached, run.time_to_goal_s, run.collisions, run.min_clearance_m, run.replans])
    return rows, outcome


def write_golden():
    rows, outcome = golden_run()
    os.makedirs(os.path.dirname(GOLDEN), exist_ok=True)
    with open(GOLDEN, 'w') as out:
        out.write('# reached, time to goal, collisions, min clearance, replans\n')
        out.write(','.join(repr(float(v)) for v in outcome) + '\n')
        out.write('# t, x, y, theta, cmd vx, vy, wz\n')
        for row in rows:
            out.write(','.join(repr(float(v)) for v in row) + '\n')


def read_golden():
    lines = [line for line in open(GOLDEN) if not line.startswith('#')]
    outcome = np.array([float(v) for v in lines[0].split(',')])
    rows = np.array([[float(v) for v in line.split(',')] for line in lines[1:]])
    return rows, outcome


def test_the_runner_reproduces_the_recorded_trajectory():
    rows, outcome = golden_run()
    want_rows, want_outcome = read_golden()
    assert want_outcome[0] == 1.0, 'the reference run reaches its goal'
    np.testing.assert_array_equal(outcome[[0, 2, 4]], want_outcome[[0, 2, 4]])
    np.testing.assert_allclose(outcome[[1, 3]], want_outcome[[1, 3]], rtol=0, atol=1e-9)
    assert rows.shape == want_rows.shape
    np.testing.assert_allclose(rows, want_rows, rtol=0, atol=1e-9)


if __name__ == '__main__':
    write_golden()
    print('wrote', GOLDEN)
