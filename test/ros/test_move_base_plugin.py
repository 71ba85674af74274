#!/usr/bin/env python3
"""rostest of omni_nav with a real move_base in the simulator, in both move_base modes: goals
through the world, a goal in a wall, cancel, the gains by dynamic_reconfigure.

planner:=plugin: move_base at /move_base drives with omni_nav/OmniLocalPlanner.  planner:=move_base:
move_base's make_plan feeds the spatial_horizon node (which serves /move_base), the vfh node reads
move_base's local costmap.

| parameter | default | meaning |
|---|---|---|
| ~goal | (required) | [x, y, yaw] across the world |
| ~full | true | also the start, wall, cancel and reconfigure cases |
| ~status_topic | move_base/OmniLocalPlanner/status | the VFH's status (move_base mode: vfh/status) |
| ~reconfigure | move_base/OmniLocalPlanner | the gains' dynamic_reconfigure server (pid_controller) |
| ~horizon_ns | move_base/OmniLocalPlanner | where xy_tolerance_m, yaw_tolerance_rad are (spatial_horizon) |
| ~plan_topic | move_base/OmniGlobalPlanner/plan | the global plan shown in RViz (spatial_horizon/global_plan) |
| ~wall_outcome | aborted | a goal in a wall: aborted (the robot stays), or succeeded at the free pose the text names |
| ~wall_text | valid plan | what the result text of a goal in a wall must say |
"""
import math
import unittest

import actionlib
import dynamic_reconfigure.client
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import String

from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_for_clock, wait_until
from sim_truth import SimTruth

IN_THE_WALL = (4.45, -1.0, 0.0)        # inside the arena's east wall (x 4.4 ... 4.5)
PLUGIN = 'move_base/OmniLocalPlanner'


class MoveBasePlugin(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = SimTruth()
        cls.statuses = []
        cls.plans = []
        rospy.Subscriber(rospy.get_param('~plan_topic', 'move_base/OmniGlobalPlanner/plan'), Path, cls.plans.append)
        rospy.Subscriber(rospy.get_param('~status_topic', PLUGIN + '/status'), String,
                         lambda m: cls.statuses.append(m.data))
        assert wait_for_clock(), 'no /clock'
        cls.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), 'no move_base action server'
        assert wait_until(lambda: cls.sim.pose is not None, 20.0)
        cls.start = cls.sim.pose

    def send(self, pose, timeout_s=90.0):
        self.client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped(pose, 'map', rospy.Time.now())))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(timeout_s)), 'no result in %g s' % timeout_s)
        return self.client.get_state(), self.client.get_goal_status_text()

    def assert_at(self, pose, xy_tol, yaw_tol):
        """Within the plugin's goal tolerances (xy_tolerance_m, yaw_tolerance_rad) plus what the robot
        rolls on after move_base stops commanding (< 2 cm at the controller's final speed)."""
        self.assertLess(math.hypot(self.sim.pose.x - pose[0], self.sim.pose.y - pose[1]), xy_tol + 0.02, self.sim.pose)
        self.assertLess(abs(math.remainder(self.sim.pose.theta - pose[2], 2 * math.pi)), yaw_tol + 0.02)

    def drift_over(self, seconds):
        drift = self.sim.drift_over(seconds)
        self.assertIsNotNone(drift, 'no ground truth over %g s' % seconds)
        return drift

    def tolerances(self):
        horizon = rospy.get_param('~horizon_ns', PLUGIN) + '/'
        return rospy.get_param(horizon + 'xy_tolerance_m', 0.1), rospy.get_param(horizon + 'yaw_tolerance_rad', 0.1)

    def test_1_goal_across_the_world(self):
        goal = tuple(rospy.get_param('~goal'))
        state, text = self.send(goal)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assert_at(goal, *self.tolerances())
        self.assertFalse(self.sim.collided, 'the robot collided')
        self.assertIn('clear', self.statuses)            # the VFH ran on move_base's local costmap
        self.assertTrue(self.plans and self.plans[-1].poses, 'no global plan published')
        self.assertEqual(self.plans[-1].header.frame_id, 'map')     # RViz can show it

    def test_2_back_to_the_start_turned(self):
        if not rospy.get_param('~full', True):
            self.skipTest('~full is false')
        goal = (self.start.x, self.start.y, math.pi / 2)
        state, text = self.send(goal)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assert_at(goal, *self.tolerances())
        self.assertFalse(self.sim.collided)

    def test_3_goal_in_a_wall_is_never_driven_into(self):
        if not rospy.get_param('~full', True):
            self.skipTest('~full is false')
        self.assertTrue(wait_until(lambda: self.sim.speed < 1e-3, 10.0))
        before = self.sim.pose
        state, text = self.send(IN_THE_WALL)
        self.assertIn(rospy.get_param('~wall_text', 'valid plan'), text)
        self.assertFalse(self.sim.collided)
        if rospy.get_param('~wall_outcome', 'aborted') == 'aborted':      # plugin: after move_base's recoveries
            self.assertEqual(state, GoalStatus.ABORTED, text)
            self.assertLess(math.hypot(self.sim.pose.x - before.x, self.sim.pose.y - before.y), 0.05)
        else:                                       # make_plan's tolerance moved the goal to a free pose
            self.assertEqual(state, GoalStatus.SUCCEEDED, text)
            x, y = (float(v) for v in text.split('(')[1].split(')')[0].split(','))
            self.assertLess(math.hypot(self.sim.pose.x - x, self.sim.pose.y - y), self.tolerances()[0] + 0.02)
            self.assertLess(x, 4.4 - 0.2)           # short of the wall by at least the footprint

    def test_4_cancel_stops_the_robot(self):
        if not rospy.get_param('~full', True):
            self.skipTest('~full is false')
        goal = tuple(rospy.get_param('~goal'))
        self.client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped(goal, 'map', rospy.Time.now())))
        start = self.sim.pose
        self.assertTrue(wait_until(lambda: math.hypot(self.sim.pose.x - start.x, self.sim.pose.y - start.y) > 0.3,
                                   30.0))
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(5.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        self.assertTrue(wait_until(lambda: self.sim.speed < 1e-3, 10.0), 'still moving at %.3f' % self.sim.speed)
        self.assertLess(self.drift_over(1.0), 0.02)
        self.assertFalse(self.sim.collided)

    def test_5_gains_by_dynamic_reconfigure(self):
        if not rospy.get_param('~full', True):
            self.skipTest('~full is false')
        client = dynamic_reconfigure.client.Client(rospy.get_param('~reconfigure', PLUGIN), timeout=10.0)
        applied = client.update_configuration({'kp_x': 1.5, 'max_linear_m_s': 0.6})
        self.assertEqual((applied['kp_x'], applied['max_linear_m_s']), (1.5, 0.6))
        # The plugin drives with them: a goal 1.5 m west of the start (free in every world used),
        # never faster than 0.6 m/s.
        peak = []
        sub = rospy.Subscriber('simulator/ground_truth', Odometry,
                               lambda m: peak.append(math.hypot(m.twist.twist.linear.x, m.twist.twist.linear.y)))
        goal = (self.start.x - 1.5, self.start.y, 0.0)
        state, text = self.send(goal)
        sub.unregister()
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assertLess(max(peak), 0.6 + 0.01)
        self.assertGreater(max(peak), 0.5)


if __name__ == '__main__':
    rospy.init_node('test_move_base_plugin')
    rostest.rosrun('omni_nav', 'move_base_plugin', MoveBasePlugin)
