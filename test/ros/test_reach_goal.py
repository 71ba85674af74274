#!/usr/bin/env python3
"""rostest: the simulated robot reaches a set-point within tolerance."""
import math
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from std_msgs.msg import String

from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_for_clock, wait_until


class ReachGoal(unittest.TestCase):
    def setUp(self):
        self.truth = None
        self.status = None
        rospy.Subscriber('simulator/ground_truth', Odometry, self.on_truth)
        rospy.Subscriber('pid_controller/status', String, lambda m: setattr(self, 'status', m.data))
        self.goal_pub = rospy.Publisher('setpoint', PoseStamped, queue_size=1, latch=True)
        self.assertTrue(wait_for_clock(), 'no /clock from the simulator')

    def on_truth(self, msg):
        self.truth = conv.pose2d_from_msg(msg)[1]

    def test_reaches_goal(self):
        self.assertTrue(wait_until(lambda: self.truth is not None and self.status is not None, 20.0))
        goal = (1.5, -1.0, 1.0)
        self.goal_pub.publish(conv.pose_stamped(goal, 'map', rospy.Time.now()))
        self.assertTrue(wait_until(lambda: self.status == 'reached', 30.0),
                        'status %r, pose %r' % (self.status, self.truth))
        rospy.sleep(0.5)
        self.assertLess(math.hypot(self.truth.x - goal[0], self.truth.y - goal[1]), 0.06)
        self.assertLess(abs(self.truth.theta - goal[2]), 0.06)


if __name__ == '__main__':
    rospy.init_node('test_reach_goal')
    rostest.rosrun('omni_nav', 'reach_goal', ReachGoal)
