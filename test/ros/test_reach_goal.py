#!/usr/bin/env python3
"""rostest: the simulated robot reaches a set-point within tolerance."""
import math
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Odometry
from std_msgs.msg import String

from omni_nav.core.robot import load_robot
from omni_nav.core.thesis_experiments import EXPERIMENTS
from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_for_clock, wait_until
from omni_nav.sim.runner import Scenario, run_scenario
from omni_nav.tools.step_analysis import axis_metrics


class ReachGoal(unittest.TestCase):
    """Also checks that the ROS simulation and the headless runner agree."""

    def setUp(self):
        self.truth = None
        self.speed = math.inf
        self.status = None
        rospy.Subscriber('simulator/ground_truth', Odometry, self.on_truth)
        rospy.Subscriber('pid_controller/status', String, lambda m: setattr(self, 'status', m.data))
        self.goal_pub = rospy.Publisher('setpoint', PoseStamped, queue_size=1, latch=True)
        self.assertTrue(wait_for_clock(), 'no /clock from the simulator')

    def on_truth(self, msg):
        self.truth = conv.pose2d_from_msg(msg)[1]
        t = msg.twist.twist
        self.speed = math.hypot(t.linear.x, t.linear.y) + abs(t.angular.z)

    def test_reaches_goal(self):
        self.assertTrue(wait_until(lambda: self.truth is not None and self.status is not None, 20.0))
        goal = (1.5, -1.0, 1.0)
        self.goal_pub.publish(conv.pose_stamped(goal, 'map', rospy.Time.now()))
        self.assertTrue(wait_until(lambda: self.status == 'reached', 30.0),
                        'status %r, pose %r' % (self.status, self.truth))
        self.assertTrue(wait_until(lambda: self.speed < 1e-3, 10.0), 'still moving')
        self.assertLess(math.hypot(self.truth.x - goal[0], self.truth.y - goal[1]), 0.06)
        self.assertLess(abs(self.truth.theta - goal[2]), 0.06)

    def test_ros_and_headless_agree_on_the_thesis_step(self):
        exp = EXPERIMENTS['omni_step']
        self.assertTrue(wait_until(lambda: self.truth is not None and self.status is not None, 20.0))
        start_pub = rospy.Publisher('initialpose', PoseWithCovarianceStamped, queue_size=1, latch=True)
        msg = PoseWithCovarianceStamped()
        msg.header.frame_id = 'map'
        msg.pose.pose = conv.pose_stamped(exp.start, 'map', rospy.Time.now()).pose
        start_pub.publish(msg)
        self.assertTrue(wait_until(lambda: math.hypot(self.truth.x - exp.start[0],
                                                      self.truth.y - exp.start[1]) < 1e-3, 10.0))
        samples = []
        rospy.Subscriber('simulator/ground_truth', Odometry,
                         lambda m: samples.append((m.header.stamp.to_sec(), conv.pose2d_from_msg(m)[1])))
        self.goal_pub.publish(conv.pose_stamped(exp.goal, 'map', rospy.Time.now()))
        self.assertTrue(wait_until(lambda: self.status == 'moving', 5.0))
        self.assertTrue(wait_until(lambda: self.status == 'reached', 30.0))
        reached_at = rospy.get_time()
        # Record one more second of the settled robot, as the headless run does (settle_after_s).
        self.assertTrue(wait_until(lambda: samples[-1][0] >= reached_at + 1.0, 10.0))
        ros = axis_metrics([s[0] for s in samples], [s[1] for s in samples], exp.goal)
        run = run_scenario(Scenario(load_robot('omni'), exp.start, [exp.goal]))
        headless = axis_metrics(run.t, run.pose, exp.goal)
        final = samples[-1][1]
        self.assertLess(math.hypot(final.x - run.pose[-1, 0], final.y - run.pose[-1, 1]), 0.02)
        for axis in ('x', 'y', 'theta'):
            self.assertAlmostEqual(ros[axis].rise_time_s, headless[axis].rise_time_s,
                                   delta=0.05 * headless[axis].rise_time_s, msg=axis)


if __name__ == '__main__':
    rospy.init_node('test_reach_goal')
    rostest.rosrun('omni_nav', 'reach_goal', ReachGoal)
