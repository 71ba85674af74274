#!/usr/bin/env python3
"""rostest end to end: a simulated identification run, recorded to a real bag, gives back the model.

The simulator runs in lockstep with identification_run's 60 Hz commands, and the bag takes each
command at the time it was sent, so a loaded machine gives the same data as an idle one."""
import os
import re
import tempfile
import threading
import unittest

import rosbag
import rospy
import rostest
from geometry_msgs.msg import PoseStamped, TwistStamped
from std_msgs.msg import Bool

from omni_nav.core.robot import load_robot
from omni_nav.ros.waiting import wait_for_clock, wait_until
from omni_nav.tools import estimate_model


class Identification(unittest.TestCase):
    def test_recovers_the_simulator_model(self):
        folder = tempfile.mkdtemp(prefix='omni_nav_ident_')
        path = os.path.join(folder, 'identification.bag')
        bag = rosbag.Bag(path, 'w')
        lock = threading.Lock()
        done = []

        def record(topic):
            def write(msg):
                with lock:
                    if not done:
                        bag.write(topic, msg, msg.header.stamp if hasattr(msg, 'header') else rospy.Time.now())
            return write
        rospy.Subscriber('/pose', PoseStamped, record('/pose'))

        def record_command(msg):
            # Stamped where it was made: a receive time would add this process's delay to the lag.
            with lock:
                if not done:
                    bag.write('/cmd_vel', msg.twist, msg.header.stamp)
        rospy.Subscriber('identification_run/command', TwistStamped, record_command)
        rospy.Subscriber('identification_run/done', Bool, lambda m: done.append(m.data))
        self.assertTrue(wait_for_clock())
        self.assertTrue(wait_until(lambda: done, 200.0), 'identification run did not finish')
        with lock:
            bag.close()
        out_yaml = os.path.join(folder, 'model.yaml')
        self.assertEqual(estimate_model.main([path, '--yaml', out_yaml]), 0)
        text = open(out_yaml).read()
        k = [float(v) for v in re.search(r'k: \[([^\]]*)\]', text).group(1).split(',')]
        tau = [float(v) for v in re.search(r'tau: \[([^\]]*)\]', text).group(1).split(',')]
        truth = load_robot('omni').model
        for axis, (ki, ti, m) in enumerate(zip(k, tau, truth)):
            self.assertAlmostEqual(ki, m.k, delta=0.05 * m.k, msg='k of axis %d: %s' % (axis, text))
            self.assertAlmostEqual(ti, m.tau_s, delta=0.05 * m.tau_s, msg='tau of axis %d: %s' % (axis, text))


if __name__ == '__main__':
    rospy.init_node('test_identification')
    rostest.rosrun('omni_nav', 'identification', Identification)
