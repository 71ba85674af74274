#!/usr/bin/env python3
"""rostest of the vfh node: stale or foreign costmaps make it hold, good data recovers;
its clearance speed limit reaches the pid_controller."""
import math
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from map_msgs.msg import OccupancyGridUpdate
from nav_msgs.msg import OccupancyGrid
from std_msgs.msg import Float64, String

from omni_nav.core.grid_map import GridMap
from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_until

POSE = (0.0, 0.0, 0.0)
SUBGOAL = (1.0, 0.5, 0.3)


class VfhInput(unittest.TestCase):
    def setUp(self):
        self.status = None
        self.setpoints = []
        self.costmap_frame = 'map'
        self.send_costmap = True
        rospy.Subscriber('vfh/status', String, lambda m: setattr(self, 'status', m.data))
        rospy.Subscriber('setpoint', PoseStamped, lambda m: self.setpoints.append(conv.pose2d_from_msg(m)[1]))
        self.limit = None
        self.speeds = []
        rospy.Subscriber('vfh/speed_limit', Float64, lambda m: setattr(self, 'limit', m.data))
        rospy.Subscriber('cmd_vel', Twist, lambda m: self.speeds.append(math.hypot(m.linear.x, m.linear.y)))
        self.pose_pub = rospy.Publisher('pose', PoseStamped, queue_size=1)
        self.subgoal_pub = rospy.Publisher('subgoal', PoseStamped, queue_size=1)
        self.costmap_pub = rospy.Publisher('local_costmap', OccupancyGrid, queue_size=1)
        self.update_pub = rospy.Publisher('local_costmap_updates', OccupancyGridUpdate, queue_size=1)
        self.send_updates = False
        self.grid = GridMap(np.zeros((120, 120), dtype=np.int8), 0.05, (-3.0, -3.0, 0.0))
        self.timers = [rospy.Timer(rospy.Duration(0.02), self.tick_pose),
                       rospy.Timer(rospy.Duration(0.2), self.tick_costmap)]

    def tearDown(self):
        for timer in self.timers:
            timer.shutdown()

    def tick_pose(self, _event):
        now = rospy.Time.now()
        self.pose_pub.publish(conv.pose_stamped(POSE, 'map', now))
        self.subgoal_pub.publish(conv.pose_stamped(SUBGOAL, 'map', now))

    def tick_costmap(self, _event):
        if self.send_costmap:
            self.costmap_pub.publish(conv.occupancy_grid_msg(self.grid, self.costmap_frame, rospy.Time.now()))
        elif self.send_updates:         # costmap_2d on a robot standing still: only the patch it changed
            patch = OccupancyGridUpdate(x=70, y=45, width=15, height=30)
            patch.header.stamp, patch.header.frame_id = rospy.Time.now(), 'map'
            patch.data = self.grid.data[45:75, 70:85].flatten().tolist()
            self.update_pub.publish(patch)

    def last_is(self, target):
        return bool(self.setpoints) and math.dist(self.setpoints[-1][:2], target[:2]) < 1e-6

    def test_hold_and_recover(self):
        self.assertTrue(wait_until(lambda: self.status == 'clear' and self.last_is(SUBGOAL), 10.0), self.status)
        self.send_costmap = False                      # the costmap goes stale
        self.assertTrue(wait_until(lambda: self.status == 'hold' and self.last_is(POSE), 3.0), self.status)
        self.send_costmap = True
        self.assertTrue(wait_until(lambda: self.status == 'clear' and self.last_is(SUBGOAL), 3.0), self.status)
        self.costmap_frame = 'odom'                    # a costmap in another frame is not used
        self.assertTrue(wait_until(lambda: self.status == 'hold' and self.last_is(POSE), 3.0), self.status)
        self.costmap_frame = 'map'
        self.assertTrue(wait_until(lambda: self.status == 'clear', 3.0), self.status)
        # An obstacle across the way: a detour, not the subgoal.
        # status and setpoint come on two topics, in either order: wait for both.
        self.grid.data[50:75, 75:78] = 100
        self.assertTrue(wait_until(lambda: self.status == 'detour' and self.setpoints
                                   and not self.last_is(SUBGOAL) and not self.last_is(POSE), 3.0),
                        (self.status, self.setpoints[-1:]))

    def test_updates_keep_the_costmap_fresh(self):
        self.assertTrue(wait_until(lambda: self.status == 'clear' and self.last_is(SUBGOAL), 10.0), self.status)
        self.send_costmap, self.send_updates = False, True
        self.grid.data[50:75, 75:78] = 100           # seen in the patch only
        self.assertTrue(wait_until(lambda: self.status == 'detour' and self.setpoints
                                   and not self.last_is(SUBGOAL) and not self.last_is(POSE), 3.0), self.status)
        self.grid.data[:] = 0
        self.assertTrue(wait_until(lambda: self.status == 'clear' and self.last_is(SUBGOAL), 3.0), self.status)
        self.send_updates = False                    # nothing at all: stale, hold
        self.assertTrue(wait_until(lambda: self.status == 'hold' and self.last_is(POSE), 3.0), self.status)

    def test_speed_limit_reaches_the_controller(self):
        self.assertTrue(wait_until(lambda: self.status == 'clear' and self.limit == 0.0, 10.0), self.limit)
        self.assertTrue(wait_until(lambda: self.speeds and self.speeds[-1] > 1.1, 3.0))   # 1.2 m/s saturation
        # A wall 0.15 m behind the rear edge (x -0.25): limit (0.15 - 0.02) / 0.15 s.
        self.grid.data[:, 50:52] = 100
        self.assertTrue(wait_until(lambda: self.limit is not None and 0.5 < self.limit < 1.0, 3.0), self.limit)
        limit = self.limit
        # The controller gets the limit on its own connection: commands already under way may
        # still be faster.  Then 20 commands in a row (0.2 s at 100 Hz) at the limit.
        del self.speeds[:]
        self.assertTrue(wait_until(lambda: len(self.speeds) > 20 and max(self.speeds[-20:]) <= limit + 1e-6,
                                   3.0), (limit, self.speeds[-20:]))
        self.assertGreater(min(self.speeds[-20:]), 0.5 * limit)
        self.grid.data[:] = 0                           # gone again: no limit
        self.assertTrue(wait_until(lambda: self.limit == 0.0, 3.0), self.limit)
        self.assertTrue(wait_until(lambda: self.speeds[-1] > 1.1, 3.0))


if __name__ == '__main__':
    rospy.init_node('test_vfh_input')
    rostest.rosrun('omni_nav', 'vfh_input', VfhInput)
