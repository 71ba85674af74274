"""What the rostests watch of the simulated robot: its ground truth, speed, track and collisions."""
import math

import rospy
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool

from omni_nav.ros import conversions as conv
from omni_nav.ros.waiting import wait_until


class SimTruth:
    """Subscribes ``simulator/ground_truth`` and ``simulator/collision``."""

    def __init__(self):
        self.pose = None
        self.speed = math.inf           # |v_xy| + |omega| of the newest sample
        self.track = []                 # (stamp [s], Pose2D)
        self.collided = False
        rospy.Subscriber('simulator/ground_truth', Odometry, self.on_truth)
        rospy.Subscriber('simulator/collision', Bool, self.on_collision)

    def on_truth(self, msg):
        self.pose = conv.pose2d_from_msg(msg)[1]
        t = msg.twist.twist
        self.speed = math.hypot(t.linear.x, t.linear.y) + abs(t.angular.z)
        self.track.append((msg.header.stamp.to_sec(), self.pose))

    def on_collision(self, msg):
        self.collided = self.collided or msg.data

    def distance_to(self, xy):
        return math.hypot(self.pose.x - xy[0], self.pose.y - xy[1])

    def drift_over(self, seconds):
        """Largest distance [m] the robot moves from where it is over the next ``seconds`` (ROS
        time), or None when the ground truth did not cover them."""
        start = rospy.get_time()
        if not wait_until(lambda: self.track[-1][0] >= start + seconds, seconds + 10.0):
            return None
        held = [p for t, p in self.track if t >= start]
        return max(math.hypot(p.x - held[0].x, p.y - held[0].y) for p in held)
