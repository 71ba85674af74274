"""estimate_model: fit the black-box model k, tau per axis from recorded step tests.

rosrun omni_nav estimate_model run.bag [--pose-topic /pose] [--cmd-topic /cmd_vel] [--yaml out.yaml]
Prints one row per step segment and the mean per axis (as thesis Tables 4.3-4.4)
and a YAML block for cfg/robots/*.yaml.  Exit code 2 when the record cannot give a model.
"""
import argparse
import sys

from omni_nav.core.identification import AXES, IdentificationError, identify, world_commands
from omni_nav.tools.records import RecordError, read_record


def yaml_block(means, name='identified'):
    ks = [means.get(a, (float('nan'), float('nan')))[0] for a in AXES]
    taus = [means.get(a, (float('nan'), float('nan')))[1] for a in AXES]
    return ('black_box:\n  default: %s\n  sets:\n    %s: {k: [%s], tau: [%s]}\n'
            % (name, name, ', '.join('%.4f' % v for v in ks), ', '.join('%.4f' % v for v in taus)))


def main(argv=None):
    parser = argparse.ArgumentParser(prog='estimate_model', description=__doc__.splitlines()[0])
    parser.add_argument('record', help='rosbag (.bag) or CSV (.csv) of the step tests')
    parser.add_argument('--pose-topic', default='/pose', help='PoseStamped or Odometry topic')
    parser.add_argument('--cmd-topic', default='/cmd_vel', help='Twist topic (body frame)')
    parser.add_argument('--min-duration', type=float, default=0.5, help='shortest step [s]')
    parser.add_argument('--yaml', help='also write the YAML block to this file')
    args = parser.parse_args(argv)
    try:
        rec = read_record(args.record, pose_topic=args.pose_topic, cmd_topic=args.cmd_topic,
                          setpoint_topic='').require('pose', 'cmd')
        u_world = world_commands(rec.t_cmd, rec.cmd, rec.t_pose, rec.pose)
        fits, means = identify(rec.t_pose, u_world, rec.pose, args.min_duration)
    except (RecordError, IdentificationError) as err:
        print('estimate_model: %s' % err, file=sys.stderr)
        return 2
    print('| axis | command | start [s] | duration [s] | k | tau [s] | rmse |')
    print('|---|---|---|---|---|---|---|')
    for f in fits:
        print('| %s | %.3f | %.2f | %.2f | %.3f | %.3f | %.4f |'
              % (f.axis, f.command, f.t_start, f.duration_s, f.k, f.tau_s, f.rmse))
    for axis in AXES:
        if axis in means:
            print('| %s | final (mean) | | | %.3f | %.3f | |' % ((axis,) + means[axis]))
    block = yaml_block(means)
    print('\n' + block)
    if args.yaml:
        with open(args.yaml, 'w') as out:
            out.write(block)
    return 0
