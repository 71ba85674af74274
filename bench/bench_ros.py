#!/usr/bin/env python3
"""The ROS stack in the simulator: controller period jitter and CPU time per node.

Starts ``sim.launch`` (wall time, no sim clock, mecanum robot, single
obstacle) on its own master port, sends two navigation goals through the
move_base action (across and back), and measures: the intervals between
cmd_vel messages as received by this process (target 10 ms: the 100 Hz
controller timer plus transport), and each node's CPU time (/proc, user +
system) over the run.  Twice, each in its own process: idle, and beside one
stress-ng CPU worker per core.
"""
import json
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


GOALS = ((2.8, -1.2, 0.0), (-2.0, -1.2, 0.0))       # across the single-obstacle world and back
PRIORITIES = (0, 50)      # pid_controller's realtime_priority: normal scheduling, SCHED_FIFO 50
RECEIVER_PRIORITY = 60    # the threads of this process, when permitted
MISSED_MS = 15.0                                     # an interval this long lost a whole cycle


def drive(client, rospy, conv):
    """Send the goals one after the other; the last result text."""
    from move_base_msgs.msg import MoveBaseGoal
    for goal in GOALS:
        client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped(goal, 'map', rospy.Time.now())))
        client.wait_for_result(rospy.Duration(60.0))
    return client.get_goal_status_text()


def measure(loaded, priority):
    """One run of the stack (optionally beside one stress-ng worker per core): the cmd_vel
    arrival times at this process, the wall time, the result and each node's CPU seconds."""
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % PORT)
    os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
    launch = subprocess.Popen(['roslaunch', '-p', str(PORT), 'omni_nav', 'sim.launch', 'use_sim_time:=false',
                               'robot:=mecanum', 'kp:=2.0', 'world:=single_obstacle',
                               'realtime_priority:=%d' % priority],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    load = None
    try:
        import actionlib
        import rospy
        from geometry_msgs.msg import Twist
        from move_base_msgs.msg import MoveBaseAction

        from omni_nav.ros import conversions as conv
        from omni_nav.ros.realtime import make_thread_realtime, tighten_switch_interval
        # The receiver is Python too: set up as pid_controller, so that it measures the sender.
        tighten_switch_interval(0.0005)
        refused = make_thread_realtime(RECEIVER_PRIORITY)
        receiver_rt = 'normal scheduling (%s)' % refused if refused else 'SCHED_FIFO %d' % RECEIVER_PRIORITY
        time.sleep(3.0)
        rospy.init_node('omni_nav_bench', disable_signals=True)
        arrivals = []
        rospy.Subscriber('/cmd_vel', Twist, lambda _m: arrivals.append(time.monotonic()), queue_size=100,
                         tcp_nodelay=True)
        client = actionlib.SimpleActionClient('/move_base', MoveBaseAction)
        if not client.wait_for_server(rospy.Duration(30.0)):
            raise SystemExit('bench_ros: no move_base action server')
        if loaded:
            # Normal scheduling for the load (a child would inherit this thread's SCHED_FIFO).
            load = subprocess.Popen(['stress-ng', '--cpu', str(os.cpu_count()), '--quiet'],
                                    preexec_fn=lambda: os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0)))
        time.sleep(2.0)
        pids = node_pids()
        cpu0 = {n: cpu_seconds(p) for n, p in pids.items()}
        wall0 = time.monotonic()
        arrivals.clear()
        state = drive(client, rospy, conv)
        wall = time.monotonic() - wall0
        cpu = {n: cpu_seconds(p) - cpu0[n] for n, p in pids.items()}
    finally:
        if load is not None:
            load.terminate()
            load.wait(10)
        launch.terminate()
        launch.wait(20)
    return dict(arrivals=arrivals, wall=wall, state=state, cpu=cpu, receiver=receiver_rt)


def interval_row(name, arrivals):
    dt = np.diff(arrivals) * 1e3
    dev = np.abs(dt - 10.0)
    return '| %s | %d | %.2f | %.2f | %.2f / %.2f | %.1f | %d |' % (
        name, len(arrivals), statistics.median(dt), np.percentile(dt, 99), np.median(dev),
        np.percentile(dev, 99), dt.max(), int(np.sum(dt > MISSED_MS)))


def main():
    if sys.argv[1:2] == ['--one']:           # one run per process: rospy starts once per process
        print(json.dumps(measure(sys.argv[2] == 'loaded', int(sys.argv[3]))))
        return
    runs = {}
    for priority in PRIORITIES:
        for loaded in (False, True):
            out = subprocess.run([sys.executable, os.path.abspath(__file__), '--one',
                                  'loaded' if loaded else 'idle', str(priority)],
                                 capture_output=True, text=True, check=True).stdout
            run = json.loads(out.strip().splitlines()[-1])
            runs[priority, loaded] = (np.array(run['arrivals']), run['wall'], run['state'], run['cpu'],
                                      run['receiver'])
    print(header('ROS stack in the simulator (wall time)'))
    print('Navigation across the single-obstacle world and back (mecanum), the whole stack running; '
          'cmd_vel intervals as received by this process (target 10 ms: the 100 Hz controller timer plus '
          'transport; the receiver runs at %s); "loaded": one stress-ng CPU worker per core beside it; '
          'realtime_priority: pid_controller\'s launch argument (0 = normal scheduling).\n'
          % next(iter(runs.values()))[4])
    for (priority, loaded), (_arrivals, wall, state, _cpu, _rx) in runs.items():
        condition = 'loaded' if loaded else 'idle'
        print('- realtime_priority %d, %s: %.1f s, result "%s"' % (priority, condition, wall, state))
    print('\n| cmd_vel interval | messages | median [ms] | p99 [ms] | abs(interval - 10 ms) median / p99 [ms] '
          '| max [ms] | missed cycles (> %g ms) |' % MISSED_MS)
    print('|---|---|---|---|---|---|---|')
    for (priority, loaded), (arrivals, *_rest) in runs.items():
        print(interval_row('realtime_priority %d, %s' % (priority, 'loaded' if loaded else 'idle'), arrivals))
    _arrivals, wall, _state, cpu, _rx = runs[0, False]
    print('\n| node (idle run) | CPU time [s] | share of one core [%] |')
    print('|---|---|---|')
    for name in sorted(cpu, key=cpu.get, reverse=True):
        print('| %s | %.2f | %.1f |' % (name, cpu[name], 100.0 * cpu[name] / wall))
    sys.stdout.flush()


if __name__ == '__main__':
    main()
