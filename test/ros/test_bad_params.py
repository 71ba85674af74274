#!/usr/bin/env python3
"""rostest: a bad gain on the parameter server stops pid_controller at start-up with a message that
names it (exit code 2), instead of a traceback or a silently clamped, dead axis; another robot's gains
left on a running master are replaced by this robot's."""
import signal
import subprocess
import unittest

import rospy
import rostest
from std_msgs.msg import String

from omni_nav.core.robot import load_robot

BAD = [('abc', 'must be a number'), ('.nan', 'must be finite'), ('-1.0', 'must be >= 0'), ('25.0', 'must be <= 20')]


class BadParams(unittest.TestCase):
    def test_bad_gains_stop_the_controller_with_their_name(self):
        for k, (value, message) in enumerate(BAD):
            with self.subTest(value=value):
                out = subprocess.run(['rosrun', 'omni_nav', 'pid_controller', '__name:=pid_bad_%d' % k,
                                      '_kp_y:=%s' % value], capture_output=True, text=True, timeout=60)
                self.assertEqual(out.returncode, 2, out.stderr[-600:])
                self.assertIn('~kp_y %s' % message, out.stderr + out.stdout)
                self.assertNotIn('Traceback', out.stderr)

    def test_another_robots_gains_on_the_master_are_replaced(self):
        rospy.set_param('/pid_switch/gains_robot', 'omni')        # the omni robot ran before, tuned
        rospy.set_param('/pid_switch/kp_x', 7.5)
        node = subprocess.Popen(['rosrun', 'omni_nav', 'pid_controller', '__name:=pid_switch', '_robot:=mecanum'],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            # Up to its end: the status is latched last (a SIGINT earlier can hit rosrun before its exec).
            rospy.wait_for_message('/pid_switch/status', String, 30.0)
            self.assertEqual(rospy.get_param('/pid_switch/gains_robot'), 'mecanum')
            self.assertEqual(rospy.get_param('/pid_switch/kp_x'), load_robot('mecanum').kp[0])
        finally:
            node.send_signal(signal.SIGINT)
            node.wait(30)


if __name__ == '__main__':
    rospy.init_node('test_bad_params')
    rostest.rosrun('omni_nav', 'bad_params', BadParams)
