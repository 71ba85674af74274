#!/usr/bin/env python3
"""rostest: a mocap outage (no pose, no tf) during a planner:=plugin goal stops the robot; when the
pose returns it drives on and the goal succeeds.

``~robot`` names the robot (its model's lag bounds the braking); ``~outage`` [start_s,
duration_s] must be the simulator's ``~pose_outages`` entry; the goal ``~goal`` is sent ``~lead``
seconds of sim time before the outage, so the robot is under way.
"""
import math
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool

from omni_nav.core.robot import load_robot
from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_for_clock, wait_until


STOP_S = 0.5        # the costmap's transform_tolerance 0.3 s + move_base's cycle and the command's way


class MoveBaseOutage(unittest.TestCase):
    def setUp(self):
        self.speeds = []            # (stamp, speed) of the ground truth
        self.collided = False
        rospy.Subscriber('simulator/ground_truth', Odometry, self.on_truth)
        rospy.Subscriber('simulator/collision', Bool, lambda m: setattr(self, 'collided', self.collided or m.data))
        self.assertTrue(wait_for_clock(), 'no /clock')
        self.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        self.assertTrue(self.client.wait_for_server(rospy.Duration(60.0)), 'no move_base action server')

    def on_truth(self, msg):
        t = msg.twist.twist
        self.speeds.append((msg.header.stamp.to_sec(), math.hypot(t.linear.x, t.linear.y)))

    def speed_between(self, t0, t1):
        return [v for t, v in self.speeds if t0 <= t <= t1]

    def test_outage_stops_the_robot_and_it_recovers(self):
        start, duration = rospy.get_param('~outage')
        lead = rospy.get_param('~lead', 2.0)
        self.assertGreater(start - lead, rospy.get_time(), 'the outage is set too early for this machine')
        self.assertTrue(wait_until(lambda: rospy.get_time() >= start - lead, start + 60.0))
        goal = tuple(rospy.get_param('~goal'))
        self.client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped(goal, 'map', rospy.Time.now())))
        self.assertTrue(wait_until(lambda: self.speeds and self.speeds[-1][0] > start + duration, start + 60.0))
        self.assertGreater(max(self.speed_between(start - 0.5, start)), 0.3, 'not under way when the pose went')
        # After the costmap's transform_tolerance (0.3 s) move_base stops the plugin and commands
        # zero, within STOP_S; the plant's speed then decays with its lag tau (Table 4.3).
        v0 = max(self.speed_between(start - 0.5, start + STOP_S))
        tau = max(axis.tau_s for axis in load_robot(rospy.get_param('~robot')).model[:2])
        for t, v in self.speeds:
            if start + 1.0 <= t <= start + duration:
                self.assertLessEqual(v, v0 * math.exp(-(t - start - STOP_S) / tau), 'at %.2f s' % (t - start))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(60.0)), 'no result after the outage')
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        self.assertFalse(self.collided)


if __name__ == '__main__':
    rospy.init_node('test_move_base_outage')
    rostest.rosrun('omni_nav', 'move_base_outage', MoveBaseOutage)
