"""tune_pid: Ziegler-Nichols on the identified model, and predicted step metrics.

rosrun omni_nav tune_pid --robot omni [--model-set thesis] [--delay 0.01] [--experiment omni_step]
For each axis: K_max and f_o of the discrete loop, the Table 5.2 P / PI / PID
gains and the thesis's start (a fifth of the P rule); then each candidate
(applied to all axes) is run on the step experiment in the headless
simulator and judged against Table 5.1 (overshoot <= 5 %, error <= 0.04 m).
"""
import argparse
import math
import sys

from omni_nav.core.position_controller import ControllerParams
from omni_nav.core.robot import RobotConfigError, load_robot
from omni_nav.core.thesis_experiments import EXPERIMENTS
from omni_nav.core.tuning import ziegler_nichols
from omni_nav.sim.runner import Scenario, run_scenario
from omni_nav.tools.step_analysis import axis_metrics

AXES = ('x', 'y', 'theta')


def main(argv=None):
    parser = argparse.ArgumentParser(prog='tune_pid', description=__doc__.splitlines()[0])
    parser.add_argument('--robot', default='omni', help='omni, mecanum or a robot YAML')
    parser.add_argument('--model-set', default=None, help='black_box set of the robot YAML')
    parser.add_argument('--period', type=float, default=0.01, help='control period [s]')
    parser.add_argument('--delay', type=float, default=0.01, help='loop delay [s] (mocap + timer)')
    parser.add_argument('--experiment', default='omni_step', choices=sorted(EXPERIMENTS))
    args = parser.parse_args(argv)
    try:
        robot = load_robot(args.robot, args.model_set)
    except RobotConfigError as err:
        print('tune_pid: %s' % err, file=sys.stderr)
        return 2
    delay = max(0, int(round(args.delay / args.period)))
    print('## Ziegler-Nichols on the %s model (%s), T = %.3f s, delay %d samples\n'
          % (robot.name, robot.model_name, args.period, delay))
    print('| axis | k | tau [s] | K_max | f_o [Hz] | P Kp | PI Kp, Ki | PID Kp, Ki, Kd | thesis start Kp |')
    print('|---|---|---|---|---|---|---|---|---|')
    rules = {}
    for axis, model in zip(AXES, robot.model):
        zn = ziegler_nichols(model.k, model.tau_s, args.period, delay)
        r = zn.rules()
        rules[axis] = r
        print('| %s | %.3f | %.3f | %.2f | %.3f | %.2f | %.2f, %.2f | %.2f, %.2f, %.3f | %.2f |' % (
            axis, model.k, model.tau_s, zn.k_max, zn.f_o, r['P'][0], r['PI'][0], r['PI'][1],
            r['PID'][0], r['PID'][1], r['PID'][2], r['thesis start (P / 5)'][0]))
    exp = EXPERIMENTS[args.experiment]
    print('\n## Predicted step response on %s (%s), headless simulation\n' % (exp.name, exp.table))
    print('| candidate | axis | rise [s] | settling [s] | overshoot [%] | error | Table 5.1 |')
    print('|---|---|---|---|---|---|---|')
    candidates = list(rules['x'])
    for name in candidates + ['thesis final']:
        if name == 'thesis final':
            gains = [(exp.kp, 0.0, 0.0)] * 3
        else:
            gains = [rules[a][name] for a in AXES]
        params = ControllerParams(kp=tuple(g[0] for g in gains), ki=tuple(g[1] for g in gains),
                                  kd=tuple(g[2] for g in gains))
        run = run_scenario(Scenario(robot, exp.start, [exp.goal], params=params, timeout_s=30.0))
        metrics = axis_metrics(run.t, run.pose, exp.goal)
        for axis in AXES:
            m = metrics[axis]
            ok = 'pass' if m.meets_spec() and run.reached else 'FAIL'
            print('| %s | %s | %.3f | %.3f | %.2f | %.4f | %s |' % (
                name, axis, m.rise_time_s, m.settling_time_s, m.overshoot_pct, m.steady_state_error,
                ok if math.isfinite(m.rise_time_s) else 'FAIL'))
    return 0
