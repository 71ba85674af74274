#!/usr/bin/env python3
"""The ROS stack in the simulator: controller period jitter and CPU time per node.

Starts ``sim.launch`` (wall time, no sim clock, mecanum robot, single
obstacle) on its own master port, sends one navigation goal through the
move_base action, and measures: the intervals between cmd_vel messages as
received by this process (target 10 ms: the 100 Hz controller timer plus
transport), and each node's CPU time (/proc, user + system) over the run.
"""
import os
import statistics
import subprocess
import sys
import time
import xmlrpc.client

import numpy as np

from bench_common import header

PORT = 11399


def cpu_seconds(pid):
    with open('/proc/%d/stat' % pid) as stat:
        fields = stat.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def node_pids():
    import rosgraph
    import rosnode
    master = rosgraph.Master('/omni_nav_bench')
    out = {}
    for name in rosnode.get_node_names():
        if name.startswith('/omni_nav_bench') or name == '/rosout':
            continue
        try:
            uri = master.lookupNode(name)
            code, _, pid = xmlrpc.client.ServerProxy(uri).getPid('/omni_nav_bench')
            if code == 1:
                out[name] = pid
        except (OSError, xmlrpc.client.Error, rosgraph.MasterError):
            pass
    return out


def main():
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % PORT)
    os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
    launch = subprocess.Popen(['roslaunch', '-p', str(PORT), 'omni_nav', 'sim.launch', 'use_sim_time:=false',
                               'robot:=mecanum', 'kp:=2.0', 'world:=single_obstacle'],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        import actionlib
        import rospy
        from geometry_msgs.msg import Twist
        from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

        from omni_nav.ros import conversions as conv
        time.sleep(3.0)
        rospy.init_node('omni_nav_bench', disable_signals=True)
        arrivals = []
        rospy.Subscriber('/cmd_vel', Twist, lambda _m: arrivals.append(time.monotonic()), queue_size=100)
        client = actionlib.SimpleActionClient('/move_base', MoveBaseAction)
        if not client.wait_for_server(rospy.Duration(30.0)):
            raise SystemExit('bench_ros: no move_base action server')
        time.sleep(2.0)
        pids = node_pids()
        cpu0 = {n: cpu_seconds(p) for n, p in pids.items()}
        wall0 = time.monotonic()
        arrivals.clear()
        client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped((2.8, -1.2, 0.0), 'map', rospy.Time.now())))
        client.wait_for_result(rospy.Duration(60.0))
        wall = time.monotonic() - wall0
        state = client.get_goal_status_text()
        cpu = {n: cpu_seconds(p) - cpu0[n] for n, p in pids.items()}
    finally:
        launch.terminate()
        launch.wait(20)
    dt = np.diff(arrivals) * 1e3
    print(header('ROS stack in the simulator (wall time)'))
    print('Navigation run across the single-obstacle world: %.1f s, result "%s".\n' % (wall, state))
    print('| cmd_vel interval (received) | value |')
    print('|---|---|')
    print('| messages | %d |' % len(arrivals))
    print('| median | %.2f ms (target 10 ms) |' % statistics.median(dt))
    print('| 99th percentile | %.2f ms |' % np.percentile(dt, 99))
    print('| median / 99th percentile of abs(interval - 10 ms) | %.2f / %.2f ms |'
          % (np.median(np.abs(dt - 10.0)), np.percentile(np.abs(dt - 10.0), 99)))
    print('\n| node | CPU time [s] | share of one core [%] |')
    print('|---|---|---|')
    for name in sorted(cpu, key=cpu.get, reverse=True):
        print('| %s | %.2f | %.1f |' % (name, cpu[name], 100.0 * cpu[name] / wall))
    sys.stdout.flush()


if __name__ == '__main__':
    main()
