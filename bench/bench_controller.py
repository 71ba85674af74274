#!/usr/bin/env python3
"""Time of one position-controller update and the headless runner's speed.

Target (issue 2): one update under 50 us on this machine.  Medians of
several repetitions; the machine, date and commit are printed with them.
"""
import timeit

from bench_common import header, median_time

from omni_nav.core.position_controller import ControllerParams, PositionController
from omni_nav.core.robot import load_robot
from omni_nav.core.thesis_experiments import EXPERIMENTS
from omni_nav.sim.runner import Scenario, run_scenario


def controller_update_us(params):
    ctrl = PositionController(params)
    ctrl.set_goal((3.1, 0.1, 0.9389))
    pose = (0.8512, -2.5971, -1.5089)
    n = 20000
    return median_time(lambda: ctrl.update(pose, 0.01), n) * 1e6


def runner_speed():
    exp = EXPERIMENTS['omni_step']
    scenario = Scenario(load_robot('omni'), exp.start, [exp.goal])
    times = [timeit.timeit(lambda: run_scenario(scenario), number=1) for _ in range(5)]
    run = run_scenario(scenario)
    return run.t[-1], sorted(times)[len(times) // 2]


def main():
    print(header('controller'))
    p_only = controller_update_us(ControllerParams())
    pid = controller_update_us(ControllerParams(ki=(0.5, 0.5, 0.5), kd=(0.1, 0.1, 0.1)))
    print('| measurement | median | target |')
    print('|---|---|---|')
    print('| one controller update, P only | %.1f us | < 50 us |' % p_only)
    print('| one controller update, full PID | %.1f us | < 50 us |' % pid)
    sim_s, wall_s = runner_speed()
    print('| headless thesis step (%.1f s simulated) | %.3f s wall = %.0fx real time | >= 50x |'
          % (sim_s, wall_s, sim_s / wall_s))


if __name__ == '__main__':
    main()
