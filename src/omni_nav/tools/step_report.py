"""step_report: per-axis step metrics of a recorded run, pass/fail and plots.

rosrun omni_nav step_report run.bag [--pose-topic /pose] [--setpoint-topic /pid_controller/target]
        [--out-dir results] [--goal X Y THETA]
Per set-point segment and axis: rise time 10-90 %, settling time 5 %,
overshoot %, steady-state error, pass/fail against Table 5.1; a PNG of x,
y, theta against time with the set-points and the x-y trajectory (as Figs.
5.10-5.16).  Multi-waypoint runs are split at each set-point jump.
Exit code 2 when the record has no pose or no set-point.
"""
import argparse
import os
import sys

import numpy as np

from omni_nav.tools.records import RecordError, read_record
from omni_nav.tools.step_analysis import AXES, axis_metrics, plot_step, split_by_setpoint


def main(argv=None):
    parser = argparse.ArgumentParser(prog='step_report', description=__doc__.splitlines()[0])
    parser.add_argument('record', help='rosbag (.bag) or CSV (.csv)')
    parser.add_argument('--pose-topic', default='/pose')
    parser.add_argument('--setpoint-topic', default='/pid_controller/target')
    parser.add_argument('--goal', type=float, nargs=3, metavar=('X', 'Y', 'THETA'),
                        help='one fixed goal instead of recorded set-points')
    parser.add_argument('--out-dir', default='.', help='where the PNG goes')
    args = parser.parse_args(argv)
    try:
        rec = read_record(args.record, pose_topic=args.pose_topic, cmd_topic='',
                          setpoint_topic=args.setpoint_topic).require('pose')
        if args.goal is None:
            rec.require('setpoint')
    except RecordError as err:
        print('step_report: %s' % err, file=sys.stderr)
        return 2
    if args.goal is not None:
        t_sp, sp = rec.t_pose[:1], np.asarray([args.goal])
    else:
        t_sp, sp = rec.t_setpoint, rec.setpoint
    segments = split_by_setpoint(rec.t_pose, rec.pose, t_sp, sp)
    if not segments:
        print('step_report: no pose samples after the first set-point', file=sys.stderr)
        return 2
    print('| segment | target | axis | rise [s] | settling [s] | overshoot [%] | steady-state error | spec |')
    print('|---|---|---|---|---|---|---|---|')
    all_pass = True
    for i, (target, t, poses) in enumerate(segments):
        metrics = axis_metrics(t, poses, target)
        for axis in AXES:
            m = metrics[axis]
            ok = m.meets_spec() if axis != 'theta' else m.overshoot_pct <= 5.0
            all_pass &= ok
            print('| %d | (%.2f, %.2f, %.2f) | %s | %.3f | %.3f | %.2f | %.4f | %s |' % (
                i + 1, target[0], target[1], target[2], axis, m.rise_time_s, m.settling_time_s,
                m.overshoot_pct, m.steady_state_error, 'pass' if ok else 'FAIL'))
    os.makedirs(args.out_dir, exist_ok=True)
    png = os.path.join(args.out_dir, os.path.splitext(os.path.basename(args.record))[0] + '_report.png')
    plot_step(png, rec.t_pose, rec.pose, segments[-1][0], os.path.basename(args.record),
              setpoints=(t_sp, sp))
    print('\nTable 5.1: overshoot <= 5 %%, steady-state error <= 0.04 m (theta: overshoot only); %s'
          % ('all pass' if all_pass else 'some FAIL'))
    print('plot: %s' % png)
    return 0
