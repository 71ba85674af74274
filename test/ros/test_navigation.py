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
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool

from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_for_clock, wait_until


class Navigation(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.truth = None
        cls.speed = math.inf
        cls.track = []
        cls.results = []
        cls.collided = False
        rospy.Subscriber('simulator/ground_truth', Odometry, cls.on_truth)
        rospy.Subscriber('move_base/result', MoveBaseActionResult, cls.results.append)
        rospy.Subscriber('simulator/collision', Bool, cls.on_collision)
        cls.goal_pub = rospy.Publisher('/move_base_simple/goal', PoseStamped, queue_size=1)
        assert wait_for_clock(), 'no /clock'
        cls.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(30.0)), 'no move_base action server'
        assert wait_until(lambda: cls.truth is not None, 20.0)

    @classmethod
    def on_truth(cls, msg):
        cls.truth = conv.pose2d_from_msg(msg)[1]
        t = msg.twist.twist
        cls.speed = math.hypot(t.linear.x, t.linear.y) + abs(t.angular.z)
        cls.track.append((msg.header.stamp.to_sec(), cls.truth))

    def wait_still(self, timeout_s=10.0):
        """Wait (ROS time) until the robot has come to rest (< 1 mm/s)."""
        self.assertTrue(wait_until(lambda: self.speed < 1e-3, timeout_s), 'still moving at %.3f' % self.speed)

    def drift_over(self, seconds):
        """Largest distance [m] the robot moves from where it is over the next ``seconds`` (ROS time)."""
        start = rospy.get_time()
        self.assertTrue(wait_until(lambda: self.track[-1][0] >= start + seconds, seconds + 10.0))
        held = [p for t, p in self.track if t >= start]
        return max(math.hypot(p.x - held[0].x, p.y - held[0].y) for p in held)

    @classmethod
    def on_collision(cls, msg):
        cls.collided = cls.collided or msg.data

    def action_goal(self, pose, frame='map'):
        goal = MoveBaseGoal(target_pose=conv.pose_stamped(pose, frame, rospy.Time.now()))
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(60.0)), 'no result')
        return self.client.get_state(), self.client.get_goal_status_text()

    def assert_at(self, pose, tol=0.12):
        self.assertLess(math.hypot(self.truth.x - pose[0], self.truth.y - pose[1]), tol, self.truth)

    def test_1_topic_goal_around_the_obstacle(self):
        goal = (2.8, -1.2, 0.0)
        n = len(self.results)
        while self.goal_pub.get_num_connections() == 0:
            rospy.sleep(0.05)
        self.goal_pub.publish(conv.pose_stamped(goal, 'map', rospy.Time.now()))
        self.assertTrue(wait_until(lambda: len(self.results) > n, 60.0), 'no move_base result')
        self.assertEqual(self.results[-1].status.status, GoalStatus.SUCCEEDED, self.results[-1].status.text)
        self.assert_at(goal)
        self.assertFalse(self.collided, 'the robot collided')

    def test_2_action_goal_back(self):
        goal = (-2.0, -1.2, math.pi / 2)
        state, text = self.action_goal(goal)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assert_at(goal)
        self.assertLess(abs(math.remainder(self.truth.theta - goal[2], 2 * math.pi)), 0.12)
        self.assertFalse(self.collided)

    def test_3_unreachable_and_bad_goals_abort_with_a_reason(self):
        self.wait_still()
        before = self.truth
        state, text = self.action_goal((9.0, 9.0, 0.0))
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn('outside the map', text)
        state, text = self.action_goal((math.nan, 0.0, 0.0))
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn('not finite', text)
        state, text = self.action_goal((0.0, 0.0, 0.0), frame='no_such_frame')
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn('no transform', text)
        self.assertLess(math.hypot(self.truth.x - before.x, self.truth.y - before.y), 0.05)
        self.assertLess(self.drift_over(0.5), 0.01)

    def test_4_cancel_stops_the_robot(self):
        self.client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped((2.8, -1.2, 0.0), 'map',
                                                                         rospy.Time.now())))
        start = self.truth
        self.assertTrue(wait_until(lambda: math.hypot(self.truth.x - start.x, self.truth.y - start.y) > 0.3,
                                   20.0))
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(5.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        self.wait_still()                  # it brakes from up to 1.2 m/s: about 1 s
        self.assertLess(self.drift_over(1.0), 0.02)


if __name__ == '__main__':
    rospy.init_node('test_navigation')
    rostest.rosrun('omni_nav', 'navigation', Navigation)
