#!/usr/bin/env python3
"""rostest: two namespaced stacks in one simulator swap places through each robot's move_base
action, without touching each other or the arena (multi_sim.launch, robots layer on)."""
import math
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool

from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_for_clock, wait_until

STARTS = {'omni': (-2.2, 0.2, 0.0), 'mecanum': (2.2, -0.1, math.pi)}      # multi_robot.test
GOAL_TOLERANCE_M = 0.1             # the improved preset's xy goal tolerance is 0.05 m; settling adds noise


class MultiRobot(unittest.TestCase):

    def setUp(self):
        self.truth = {}
        self.collided = {name: False for name in STARTS}
        self.least_separation = math.inf
        for name in STARTS:
            rospy.Subscriber('simulator/%s/ground_truth' % name, Odometry, self.on_truth, callback_args=name)
            rospy.Subscriber('simulator/%s/collision' % name, Bool, self.on_collision, callback_args=name)
        self.assertTrue(wait_for_clock(), 'no /clock from the simulator')

    def on_truth(self, msg, name):
        self.truth[name] = conv.pose2d_from_msg(msg)[1]
        if len(self.truth) == 2:
            a, b = self.truth.values()
            self.least_separation = min(self.least_separation, math.hypot(a.x - b.x, a.y - b.y))

    def on_collision(self, msg, name):
        self.collided[name] = self.collided[name] or msg.data

    def test_swap_places(self):
        clients = {name: actionlib.SimpleActionClient('%s/move_base' % name, MoveBaseAction) for name in STARTS}
        for name, client in clients.items():
            self.assertTrue(client.wait_for_server(rospy.Duration(60.0)), 'no %s/move_base action server' % name)
        self.assertTrue(wait_until(lambda: len(self.truth) == 2, 20.0), 'no ground truth of both robots')
        goals = {'omni': STARTS['mecanum'][:2] + (0.0,), 'mecanum': STARTS['omni'][:2] + (math.pi,)}
        for name, client in clients.items():
            client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped(goals[name], 'map', rospy.Time.now())))
        for name, client in clients.items():
            self.assertTrue(client.wait_for_result(rospy.Duration(90.0)), '%s: no result' % name)
            self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED,
                             '%s: %s' % (name, client.get_goal_status_text()))
        for name, goal in goals.items():
            pose = self.truth[name]
            self.assertLess(math.hypot(pose.x - goal[0], pose.y - goal[1]), GOAL_TOLERANCE_M, name)
        self.assertEqual(self.collided, {name: False for name in STARTS})
        rospy.loginfo('test_multi_robot: least centre distance %.2f m', self.least_separation)


if __name__ == '__main__':
    rospy.init_node('test_multi_robot')
    rostest.rosrun('omni_nav', 'multi_robot', MultiRobot)
