#!/usr/bin/env python3
"""rostest: the robot drives a short path through the real vesc_driver and emulated VESCs."""
import math
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_for_clock, wait_until


class HardwareInTheLoop(unittest.TestCase):
    def test_short_path_through_emulated_vescs(self):
        truth, joints, diags, odom = [], [], [], []
        rospy.Subscriber('simulator/ground_truth', Odometry,
                         lambda m: truth.append(conv.pose2d_from_msg(m)[1]))
        rospy.Subscriber('joint_states', JointState, joints.append)
        rospy.Subscriber('/diagnostics', DiagnosticArray, diags.append)
        rospy.Subscriber('odom', Odometry, odom.append)
        self.assertTrue(wait_for_clock())
        client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30.0)))
        self.assertTrue(wait_until(lambda: truth and diags, 20.0), 'no pose or diagnostics')
        start = truth[-1]
        goal = (start.x + 1.5, start.y + 0.5, 0.5)
        client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped(goal, 'map', rospy.Time.now())))
        self.assertTrue(client.wait_for_result(rospy.Duration(60.0)))
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_goal_status_text())
        end = truth[-1]
        self.assertLess(math.hypot(end.x - goal[0], end.y - goal[1]), 0.1)
        # The wheels really turned: tachometer positions and ERPM velocities arrived.
        moved = [max(abs(p) for p in j.position) for j in joints[-5:]]
        self.assertGreater(min(moved), 1.0)
        statuses = diags[-1].status
        self.assertEqual(len(statuses), 4)
        self.assertTrue(all(s.level == DiagnosticStatus.OK for s in statuses), statuses)
        # Wheel odometry integrated the same motion (no slip in the emulation); the
        # odom frame starts at the robot's start pose.
        o = conv.pose2d_from_msg(odom[-1])[1]
        c, s = math.cos(start.theta), math.sin(start.theta)
        dx, dy = end.x - start.x, end.y - start.y
        self.assertLess(math.hypot(o.x - (c * dx + s * dy), o.y - (-s * dx + c * dy)), 0.1)
        self.assertLess(abs(math.remainder(o.theta - (end.theta - start.theta), 2 * math.pi)), 0.1)


if __name__ == '__main__':
    rospy.init_node('test_hardware_in_the_loop')
    rostest.rosrun('omni_nav', 'hardware_in_the_loop', HardwareInTheLoop)
