#!/usr/bin/env python3
"""BARN-like worlds the stack has never seen: sim.barn_generator, seeded, across the difficulty range.

The BARN protocol (start 2.175 m before the field, goal 10 m on, success within 1 m, no
collision, under 100 s), the mecanum robot, the improved stack, Kp 2; 100 worlds (quick) or 500
(``--full``), in parallel on the machine's cores, with a progress line per world on stderr.
Scores use the generator's reference (the padded footprint's shortest way), not BARN's cell
paths: they are not comparable with the shared 50's.
"""
import sys
import time

import numpy as np

from bench_common import header, sweep_options

from omni_nav.core.navigation import nav_params
from omni_nav.core.position_controller import ControllerParams
from omni_nav.core.robot import load_robot
from omni_nav.sim.barn import SUCCESS_RADIUS_M, TIME_LIMIT_S
from omni_nav.sim.barn_generator import generate, sweep
from omni_nav.sim.runner import Scenario, run_scenario
from omni_nav.sim.sweep import Progress, run_jobs


def run_world(spec):
    seed, fill, smoothing = spec
    robot = load_robot('mecanum')
    case, _ = generate(seed, fill, smoothing, robot.footprint)
    started = time.monotonic()
    run = run_scenario(Scenario(robot, case.start, [case.goal], world=case.world, nav=nav_params(robot, 'improved'),
                                timeout_s=TIME_LIMIT_S, success_radius_m=SUCCESS_RADIUS_M, settle_after_s=0.0,
                                params=ControllerParams(kp=(2.0, 2.0, 2.0)), stop_on_collision=True))
    ok = bool(run.reached and run.collisions == 0)
    return dict(seed=seed, fraction=case.obstacle_fraction, ok=ok, collided=run.collisions > 0,
                time=run.time_to_goal_s if ok else float('nan'), score=case.score(ok, run.time_to_goal_s),
                replans=run.replans, failure=run.failure, wall=time.monotonic() - started)


def main():
    count = 500 if '--full' in sys.argv else 100
    print(header('Generated BARN-like worlds (headless)'))
    print('\n### %d generated worlds (sim.barn_generator: cave-rule cellular automaton, connectivity for the '
          'padded footprint), mecanum, improved stack, Kp 2\n' % count)
    started = time.monotonic()
    workers, scheduler = sweep_options(sys.argv)
    results = run_jobs(run_world, sweep(count), workers, scheduler, Progress(count, label='worlds'),
                       describe=lambda r: 'seed %d: %s' % (r['seed'], 'ok' if r['ok'] else 'collision' if r['collided']
                                                           else 'FAILED'))
    fractions = np.array([r['fraction'] for r in results])
    edges = np.quantile(fractions, [0.0, 1 / 3, 2 / 3, 1.0])
    print('| obstacle fraction | worlds | success | collisions | failures | mean time [s] | mean score |')
    print('|---|---|---|---|---|---|---|')
    for lo, hi, last in zip(edges[:-1], edges[1:], (False, False, True)):
        part = [r for r in results if lo <= r['fraction'] < hi or (last and r['fraction'] == hi)]
        times = [r['time'] for r in part if r['ok']]
        print('| %.3f - %.3f | %d | %.0f %% | %d | %d | %.1f | %.3f |' % (
            lo, hi, len(part), 100.0 * sum(r['ok'] for r in part) / len(part), sum(r['collided'] for r in part),
            sum(not r['ok'] and not r['collided'] for r in part), np.mean(times) if times else float('nan'),
            np.mean([r['score'] for r in part])))
    ok = [r for r in results if r['ok']]
    print('| all | %d | %.1f %% | %d | %d | %.1f | %.3f |' % (
        len(results), 100.0 * len(ok) / len(results), sum(r['collided'] for r in results),
        sum(not r['ok'] and not r['collided'] for r in results), np.mean([r['time'] for r in ok]),
        np.mean([r['score'] for r in results])))
    failed = sorted((r for r in results if not r['ok']), key=lambda r: r['seed'])
    if failed:
        print('\nNot reached: ' + '; '.join('seed %d (fraction %.3f, %d replans%s)' % (
            r['seed'], r['fraction'], r['replans'], ', ' + r['failure'] if r['failure'] else ', time-out')
            for r in failed) + '.')
    where = 'the dask cluster at ' + scheduler if scheduler else '%d processes' % workers
    print('\nWall time %.0f s on %s.' % (time.monotonic() - started, where))


if __name__ == '__main__':
    main()
