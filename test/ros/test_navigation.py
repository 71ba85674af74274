#!/usr/bin/env python3
"""rostest of the navigation layer in the simulator: goals by topic and by action, bad goals."""
import math
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseActionResult, MoveBaseGoal

from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_for_clock, wait_until
from sim_truth import SimTruth


class Navigation(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = SimTruth()
        cls.results = []
        rospy.Subscriber('move_base/result', MoveBaseActionResult, cls.results.append)
        cls.goal_pub = rospy.Publisher('/move_base_simple/goal', PoseStamped, queue_size=1)
        assert wait_for_clock(), 'no /clock'
        cls.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(30.0)), 'no move_base action server'
        assert wait_until(lambda: cls.sim.pose is not None, 20.0)

    def wait_still(self, timeout_s=10.0):
        """Wait (ROS time) until the robot has come to rest (< 1 mm/s)."""
        self.assertTrue(wait_until(lambda: self.sim.speed < 1e-3, timeout_s), 'still moving at %.3f' % self.sim.speed)

    def drift_over(self, seconds):
        drift = self.sim.drift_over(seconds)
        self.assertIsNotNone(drift, 'no ground truth over %g s' % seconds)
        return drift

    def action_goal(self, pose, frame='map'):
        goal = MoveBaseGoal(target_pose=conv.pose_stamped(pose, frame, rospy.Time.now()))
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(60.0)), 'no result')
        return self.client.get_state(), self.client.get_goal_status_text()

    def assert_at(self, pose, tol=0.12):
        self.assertLess(math.hypot(self.sim.pose.x - pose[0], self.sim.pose.y - pose[1]), tol, self.sim.pose)

    def test_1_topic_goal_around_the_obstacle(self):
        goal = (2.8, -1.2, 0.0)
        n = len(self.results)
        while self.goal_pub.get_num_connections() == 0:
            rospy.sleep(0.05)
        self.goal_pub.publish(conv.pose_stamped(goal, 'map', rospy.Time.now()))
        self.assertTrue(wait_until(lambda: len(self.results) > n, 60.0), 'no move_base result')
        self.assertEqual(self.results[-1].status.status, GoalStatus.SUCCEEDED, self.results[-1].status.text)
        self.assert_at(goal)
        self.assertFalse(self.sim.collided, 'the robot collided')

    def test_2_action_goal_back(self):
        goal = (-2.0, -1.2, math.pi / 2)
        state, text = self.action_goal(goal)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assert_at(goal)
        self.assertLess(abs(math.remainder(self.sim.pose.theta - goal[2], 2 * math.pi)), 0.12)
        self.assertFalse(self.sim.collided)

    def test_3_unreachable_and_bad_goals_abort_with_a_reason(self):
        self.wait_still()
        before = self.sim.pose
        state, text = self.action_goal((9.0, 9.0, 0.0))
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn('outside the map', text)
        state, text = self.action_goal((math.nan, 0.0, 0.0))
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn('not finite', text)
        state, text = self.action_goal((0.0, 0.0, 0.0), frame='no_such_frame')
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn('no transform', text)
        zero = conv.pose_stamped((1.0, 0.0, 0.0), 'map', rospy.Time.now())
        zero.pose.orientation.w = 0.0                      # (0, 0, 0, 0): no orientation at all
        self.client.send_goal(MoveBaseGoal(target_pose=zero))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(60.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn('zero quaternion', self.client.get_goal_status_text())
        self.assertLess(math.hypot(self.sim.pose.x - before.x, self.sim.pose.y - before.y), 0.05)
        self.assertLess(self.drift_over(0.5), 0.01)

    def test_4_cancel_stops_the_robot(self):
        self.client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped((2.8, -1.2, 0.0), 'map',
                                                                         rospy.Time.now())))
        start = self.sim.pose
        self.assertTrue(wait_until(lambda: math.hypot(self.sim.pose.x - start.x, self.sim.pose.y - start.y) > 0.3,
                                   20.0))
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(5.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        self.wait_still()                  # it brakes from up to 1.2 m/s: about 1 s
        self.assertLess(self.drift_over(1.0), 0.02)


if __name__ == '__main__':
    rospy.init_node('test_navigation')
    rostest.rosrun('omni_nav', 'navigation', Navigation)
