"""simulator node: the black-box plant of the chosen robot as a mocap source.

Integrates ``cmd_vel`` (base_link twist) through the model of thesis section
4.2 and publishes what OptiTrack would: the pose at 120 Hz, plus tf
map -> base_link.  With ``/use_sim_time`` it owns the clock: it publishes
``/clock`` and runs at ``~rate_factor`` times real time.

| parameter | default | meaning |
|---|---|---|
| ~robot | omni | robot YAML in cfg/robots (or a path) |
| ~model_set | (robot default) | black-box parameter set of the robot YAML |
| ~initial_pose | [0, 0, 0] | x [m], y [m], theta [rad] |
| ~pose_rate | 120.0 | mocap rate [Hz] |
| ~clock_rate | 600.0 | simulation step and /clock rate [Hz], a multiple of pose_rate |
| ~rate_factor | 1.0 | real-time factor (sim time only) |
| ~pose_noise_std | [0, 0, 0] | Gaussian mocap noise [m, m, rad] |
| ~cmd_timeout | 0.5 | no cmd_vel for this long [s] -> the plant is commanded zero |
| ~frame_id, ~base_frame | map, base_link | frames of the pose and tf |

Topics: subscribes ``cmd_vel`` (Twist), ``initialpose``
(PoseWithCovarianceStamped, teleports the robot); publishes ``pose``
(PoseStamped), ``~ground_truth`` (Odometry, noise-free, with velocity),
tf, and ``/clock`` in sim time.
"""
import threading
import time

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock

from omni_nav.core.geometry import Pose2D
from omni_nav.core.robot import load_robot
from omni_nav.ros import conversions as conv
from omni_nav.ros.params import ParamError, get_float, get_floats, run_node
from omni_nav.sim.plant import BlackBoxPlant


class SimulatorNode:
    """Owns the plant and the simulation loop thread."""

    def __init__(self):
        robot = load_robot(rospy.get_param('~robot', 'omni'), rospy.get_param('~model_set', None))
        self.plant = BlackBoxPlant(robot.model, get_floats('initial_pose', [0.0, 0.0, 0.0], 3))
        self.pose_rate = get_float('pose_rate', 120.0, minimum=1.0)
        clock_rate = get_float('clock_rate', 600.0, minimum=self.pose_rate)
        self.substeps = max(1, int(round(clock_rate / self.pose_rate)))
        self.step_s = 1.0 / (self.pose_rate * self.substeps)
        self.rate_factor = get_float('rate_factor', 1.0, minimum=0.01, maximum=100.0)
        self.noise = np.array(get_floats('pose_noise_std', [0.0, 0.0, 0.0], 3))
        if (self.noise < 0).any():
            raise ParamError('~pose_noise_std must be >= 0')
        self.cmd_timeout = get_float('cmd_timeout', 0.5, minimum=0.0)
        self.frame_id = rospy.get_param('~frame_id', 'map')
        self.base_frame = rospy.get_param('~base_frame', 'base_link')
        self.sim_time = bool(rospy.get_param('/use_sim_time', False))
        self.rng = np.random.default_rng(int(rospy.get_param('~seed', 0)))
        self.lock = threading.Lock()
        self.cmd = np.zeros(3)
        self.cmd_elapsed = 0.0    # simulated seconds since the last cmd_vel
        self.pose_pub = rospy.Publisher('pose', PoseStamped, queue_size=10)
        self.truth_pub = rospy.Publisher('~ground_truth', Odometry, queue_size=10)
        self.clock_pub = rospy.Publisher('/clock', Clock, queue_size=10) if self.sim_time else None
        self.tf = tf2_ros.TransformBroadcaster()
        rospy.Subscriber('cmd_vel', Twist, self.on_cmd_vel, queue_size=10)
        rospy.Subscriber('initialpose', PoseWithCovarianceStamped, self.on_initial_pose, queue_size=1)
        self.thread = threading.Thread(target=self.loop, name='sim_loop', daemon=True)
        self.thread.start()

    def on_cmd_vel(self, msg):
        if not conv.twist_is_finite(msg):
            rospy.logwarn_throttle(1.0, 'simulator: ignoring non-finite cmd_vel')
            return
        with self.lock:
            self.cmd = np.array(conv.twist_from_msg(msg))
            self.cmd_elapsed = 0.0

    def on_initial_pose(self, msg):
        pose = conv.pose2d_from_pose(msg.pose.pose)
        if not pose.is_finite():
            rospy.logwarn('simulator: ignoring non-finite initial pose')
            return
        with self.lock:
            self.plant.reset(pose)
        rospy.loginfo('simulator: robot moved to (%.3f, %.3f, %.3f)', *pose)

    def loop(self):
        try:
            self._loop()
        except rospy.ROSException:
            if not rospy.is_shutdown():
                raise

    def _loop(self):
        sim_s = rospy.get_time() if not self.sim_time else 0.0
        wall0 = time.monotonic()
        step = 0
        while not rospy.is_shutdown():
            with self.lock:
                if self.cmd_elapsed > self.cmd_timeout:
                    self.cmd[:] = 0.0
                self.plant.step(self.cmd, self.step_s)
                self.cmd_elapsed += self.step_s
                pose, vel = self.plant.pose, self.plant.velocity_body
            step += 1
            if self.sim_time:
                sim_s = step * self.step_s
                self.clock_pub.publish(Clock(clock=rospy.Time.from_sec(sim_s)))
                stamp = rospy.Time.from_sec(sim_s)
                wait = wall0 + sim_s / self.rate_factor - time.monotonic()
            else:
                stamp = rospy.Time.now()
                wait = wall0 + step * self.step_s - time.monotonic()
            if step % self.substeps == 0:
                self.publish(pose, vel, stamp)
            if wait > 0:
                time.sleep(wait)

    def publish(self, pose, vel, stamp):
        measured = Pose2D(*(np.array(pose) + self.rng.normal(0.0, self.noise))) \
            if self.noise.any() else pose
        self.pose_pub.publish(conv.pose_stamped(measured, self.frame_id, stamp))
        self.truth_pub.publish(conv.odometry_msg(pose, vel, self.frame_id, self.base_frame, stamp))
        self.tf.sendTransform(conv.transform_msg(measured, self.frame_id, self.base_frame, stamp))


def main():
    run_node('simulator', SimulatorNode)
