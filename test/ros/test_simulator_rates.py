#!/usr/bin/env python3
"""rostest: the simulator publishes scan, pose, tf and /clock at the set rates in sim time."""
import statistics
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan

from omni_nav.ros.waiting import wait_for_clock, wait_until


class SimulatorRates(unittest.TestCase):
    def test_rates_in_sim_time(self):
        stamps = {'pose': [], 'scan': [], 'clock': []}
        scans = []
        rospy.Subscriber('pose', PoseStamped, lambda m: stamps['pose'].append(m.header.stamp.to_sec()))
        rospy.Subscriber('scan', LaserScan, lambda m: (stamps['scan'].append(m.header.stamp.to_sec()),
                                                       scans.append(m)))
        rospy.Subscriber('/clock', Clock, lambda m: stamps['clock'].append(m.clock.to_sec()))
        self.assertTrue(wait_for_clock())
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        # Collect 4 s of sim time: 28 scans, 480 poses, 2400 clock ticks.
        self.assertTrue(wait_until(lambda: len(stamps['scan']) > 1 and stamps['scan'][-1] - stamps['scan'][0] >= 4.0,
                                   60.0), 'fewer than 4 s of scans')
        for name, rate in (('pose', 120.0), ('scan', 7.0), ('clock', 600.0)):
            t = stamps[name]
            self.assertGreater(len(t), 3, name)
            # The median spacing of the stamps: robust to a message dropped under CPU load.
            measured = 1.0 / statistics.median(b - a for a, b in zip(t[:-1], t[1:]))
            self.assertAlmostEqual(measured, rate, delta=rate * 0.05, msg='%s at %.1f Hz' % (name, measured))
            self.assertGreater(len(t), 0.8 * rate * (t[-1] - t[0]), '%s: too many messages lost' % name)
        scan = scans[-1]
        self.assertEqual(scan.header.frame_id, 'laser')
        self.assertEqual(len(scan.ranges), 1286)
        self.assertAlmostEqual(scan.range_min, 0.28)
        self.assertAlmostEqual(scan.range_max, 16.0)
        tf = buffer.lookup_transform('map', 'laser', rospy.Time(0), rospy.Duration(2.0))
        self.assertAlmostEqual(tf.transform.translation.x, 0.8512, delta=0.01)


if __name__ == '__main__':
    rospy.init_node('test_simulator_rates')
    rostest.rosrun('omni_nav', 'simulator_rates', SimulatorRates)
