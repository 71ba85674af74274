#!/usr/bin/env python3
"""rostest: the ROS graph and the headless runner run one navigation stack, so they agree.

The world's goal goes to the move_base action of the full ROS simulation
(simulator, map_server, global_planner, local_costmap, spatial_horizon,
vfh, pid_controller); the same scenario runs in ``sim.runner``.  Both must
reach the goal without a collision, within 10 % of each other's time, and
the ROS trajectory must stay within a few centimetres of the headless one.
The simulator runs in lockstep, and the headless run is given the goal at
the ROS time it was sent, so both have the same sensor history and see their
sensors and ticks in the same phase.

Parameters (``~``): robot, world_file, kp; ``~path_tolerance`` [m] for the
mean distance between the trajectories (0.05), ``~max_path_tolerance`` for
the largest (0.25).
"""
import math
import unittest

import numpy as np
import rospy
import rostest
from actionlib import SimpleActionClient
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from rospy import AnyMsg
from std_msgs.msg import Bool

from omni_nav.core.navigation import nav_params
from omni_nav.core.position_controller import ControllerParams
from omni_nav.core.robot import load_robot
from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_for_clock, wait_until
from omni_nav.sim.runner import Scenario, distances_to_polyline, run_scenario
from omni_nav.sim.world import load_world


class Agreement(unittest.TestCase):
    def setUp(self):
        self.samples = []
        self.collided = False
        rospy.Subscriber('simulator/ground_truth', Odometry, self.on_truth)
        rospy.Subscriber('simulator/collision', Bool, self.on_collision)
        self.costmaps = 0
        rospy.Subscriber('local_costmap', AnyMsg, self.on_costmap)
        self.assertTrue(wait_for_clock(), 'no /clock from the simulator')
        self.client = SimpleActionClient('move_base', MoveBaseAction)
        self.assertTrue(self.client.wait_for_server(rospy.Duration(60.0)), 'no move_base action server')

    def on_truth(self, msg):
        self.samples.append((msg.header.stamp.to_sec(),) + tuple(conv.pose2d_from_msg(msg)[1]))

    def on_costmap(self, _msg):
        self.costmaps += 1

    def on_collision(self, msg):
        self.collided = self.collided or msg.data

    def test_ros_graph_and_headless_runner_agree(self):
        robot = load_robot(rospy.get_param('~robot'))
        world = load_world(rospy.get_param('~world_file'))
        kp = float(rospy.get_param('~kp'))
        self.assertTrue(wait_until(lambda: self.samples, 20.0), 'no ground truth')
        # The headless stack has scanned since t = 0: the ROS one must have seen the world too
        # (the robot stands still, so two costmaps hold all the start pose shows).
        self.assertTrue(wait_until(lambda: self.costmaps >= 2, 30.0), 'no local_costmap')
        self.assertLess(math.dist(self.samples[-1][1:3], world.start[:2]), 1e-6, 'not at the world start')
        goal = MoveBaseGoal(target_pose=conv.pose_stamped(world.goal, 'map', rospy.Time.now()))
        sent = rospy.get_time()
        del self.samples[:]
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(120.0)), 'no result in 120 s')
        ros_time = rospy.get_time() - sent
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        self.assertFalse(self.collided, 'the ROS robot collided')

        run = run_scenario(Scenario(robot, world.start, [world.goal], world=world, nav=nav_params(robot),
                                    params=ControllerParams(kp=(kp, kp, kp)), timeout_s=120.0,
                                    settle_after_s=0.0, goal_time_s=sent))
        self.assertTrue(run.reached, run.failure)
        self.assertEqual(run.collisions, 0)
        rospy.loginfo('agreement: ROS %.2f s, headless %.2f s', ros_time, run.time_to_goal_s)
        self.assertAlmostEqual(ros_time, run.time_to_goal_s, delta=0.1 * run.time_to_goal_s)

        ros = np.array([s[1:3] for s in self.samples if s[0] <= sent + ros_time])
        gaps = distances_to_polyline(ros, run.pose[:, :2])
        rospy.loginfo('agreement: trajectories %.3f m apart on average, %.3f m at most', gaps.mean(), gaps.max())
        self.assertLess(gaps.mean(), rospy.get_param('~path_tolerance', 0.05))
        self.assertLess(gaps.max(), rospy.get_param('~max_path_tolerance', 0.25))


if __name__ == '__main__':
    rospy.init_node('test_agreement')
    rostest.rosrun('omni_nav', 'agreement', Agreement)
