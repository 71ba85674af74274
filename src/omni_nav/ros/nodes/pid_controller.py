"""pid_controller node: the position controller of thesis chapter 5.

A 100 Hz timer, independent of the pose callback (section 5.1.2), runs the
three PIDs on the newest pose and publishes the body-frame ``cmd_vel``.
No pose for ``~pose_timeout`` (50 ms) -> zero velocity until poses return.

| parameter | default | meaning |
|---|---|---|
| ~robot | omni | robot YAML: initial gains when kp_x, ... are not set |
| ~rate | 100.0 | control timer [Hz] |
| ~pose_timeout | 0.05 | stop when the newest pose is older than this [s] |
| ~frame_id | map | frame of poses and set-points (empty set-point frame = this) |
| kp_x ... switch_distance_m | cfg/PositionController.cfg | dynamic_reconfigure, see README |

Topics: subscribes ``setpoint`` (PoseStamped), ``waypoints`` (nav_msgs/Path),
``pose`` (PoseStamped) and ``odom`` (Odometry), whichever publishes;
publishes ``cmd_vel`` (Twist, base_link), ``~status`` (std_msgs/String,
latched: idle, moving, reached, stale_pose) and ``~target`` (PoseStamped,
latched: the waypoint being approached, whenever it changes).
"""
import threading

import rospy
from dynamic_reconfigure.server import Server
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import String

from omni_nav.cfg import PositionControllerConfig
from omni_nav.core.geometry import Pose2D
from omni_nav.core.position_controller import ControllerParams, PositionController
from omni_nav.core.robot import load_robot
from omni_nav.ros import conversions as conv
from omni_nav.ros.params import get_float, run_node

STALE = 'stale_pose'
AXES = ('x', 'y', 'theta')


SCALAR_KEYS = ('n_filter', 'max_linear_m_s', 'max_angular_rad_s', 'error_saturation_m',
               'saturation_mode', 'xy_tolerance_m', 'yaw_tolerance_rad', 'navigation_mode',
               'switch_distance_m')


def params_from_config(config):
    """dynamic_reconfigure config dict -> validated ControllerParams."""
    gains = {g: tuple(config['%s_%s' % (g, a)] for a in AXES) for g in ('kp', 'ki', 'kd')}
    return ControllerParams(**gains, **{k: config[k] for k in SCALAR_KEYS}).validate()


def write_config(params, config):
    """Copy ControllerParams into a dynamic_reconfigure config dict."""
    for axis, name in enumerate(AXES):
        for gain in ('kp', 'ki', 'kd'):
            config['%s_%s' % (gain, name)] = getattr(params, gain)[axis]
    for key in SCALAR_KEYS:
        config[key] = getattr(params, key)
    return config


class PidControllerNode:
    """Wires topics, the timer and dynamic_reconfigure to a PositionController."""

    def __init__(self):
        robot = load_robot(rospy.get_param('~robot', 'omni'))
        for axis, name in enumerate(AXES):
            for gain, values in (('kp', robot.kp), ('ki', robot.ki), ('kd', robot.kd)):
                if not rospy.has_param('~%s_%s' % (gain, name)):
                    rospy.set_param('~%s_%s' % (gain, name), values[axis])
        self.frame_id = rospy.get_param('~frame_id', 'map')
        self.pose_timeout = get_float('pose_timeout', 0.05, minimum=0.001)
        rate = get_float('rate', 100.0, minimum=1.0, maximum=1000.0)
        self.lock = threading.Lock()
        self.pose = None
        self.pose_time = None
        self.last_tick = None
        self.status = None
        self.controller = PositionController(ControllerParams(kp=robot.kp, ki=robot.ki, kd=robot.kd))
        self.cmd_pub = rospy.Publisher('cmd_vel', conv.Twist, queue_size=10)
        self.status_pub = rospy.Publisher('~status', String, queue_size=1, latch=True)
        self.target_pub = rospy.Publisher('~target', PoseStamped, queue_size=10, latch=True)
        self.target = None
        self.reconfigure = Server(PositionControllerConfig, self.on_reconfigure)
        rospy.Subscriber('pose', PoseStamped, self.on_pose, queue_size=1)
        rospy.Subscriber('odom', Odometry, self.on_pose, queue_size=1)
        rospy.Subscriber('setpoint', PoseStamped, self.on_setpoint, queue_size=1)
        rospy.Subscriber('waypoints', Path, self.on_waypoints, queue_size=1)
        self.publish_status(self.controller.status)
        self.timer = rospy.Timer(rospy.Duration(1.0 / rate), self.on_timer)

    def on_reconfigure(self, config, _level):
        try:
            params = params_from_config(config)
        except ValueError as err:
            rospy.logerr('pid_controller: refused reconfiguration: %s', err)
            return write_config(self.controller.params, config)
        self.controller.set_params(params)
        rospy.loginfo('pid_controller: kp=%s ki=%s kd=%s mode=%s', params.kp, params.ki,
                      params.kd, params.navigation_mode)
        return config

    def frame_ok(self, frame_id, what):
        if frame_id in ('', self.frame_id):
            return True
        rospy.logwarn_throttle(2.0, 'pid_controller: %s in frame %r, expected %r; ignored'
                               % (what, frame_id, self.frame_id))
        return False

    def on_pose(self, msg):
        frame_id, pose = conv.pose2d_from_msg(msg)
        if not pose.is_finite():
            rospy.logwarn_throttle(1.0, 'pid_controller: non-finite pose ignored')
            return
        if not self.frame_ok(frame_id, 'pose'):
            return
        with self.lock:
            self.pose, self.pose_time = pose, rospy.get_time()

    def set_targets(self, frame_id, poses, what):
        if not self.frame_ok(frame_id, what):
            return
        if not all(Pose2D(*p).is_finite() for p in poses):
            rospy.logwarn_throttle(1.0, 'pid_controller: non-finite %s refused' % what)
            return
        self.controller.set_waypoints(poses)

    def on_setpoint(self, msg):
        frame_id, pose = conv.pose2d_from_msg(msg)
        self.set_targets(frame_id, [pose], 'setpoint')

    def on_waypoints(self, msg):
        self.set_targets(msg.header.frame_id, conv.poses_from_path(msg), 'waypoints')

    def publish_status(self, status):
        if status != self.status:
            self.status = status
            self.status_pub.publish(String(data=status))

    def on_timer(self, event):
        now = rospy.get_time()
        dt = (now - self.last_tick) if self.last_tick is not None else 0.0
        self.last_tick = now
        with self.lock:
            pose, pose_time = self.pose, self.pose_time
        if pose is None or now - pose_time > self.pose_timeout:
            self.cmd_pub.publish(conv.twist_msg((0.0, 0.0, 0.0)))
            if pose is not None:
                rospy.logwarn_throttle(1.0, 'pid_controller: pose older than %.0f ms, stopping'
                                       % (self.pose_timeout * 1e3))
            self.publish_status(STALE if pose is not None else self.controller.status)
            return
        if dt <= 0.0:
            return
        out = self.controller.update(pose, dt)
        self.cmd_pub.publish(conv.twist_msg(out.cmd_body))
        self.publish_status(out.status)
        target = self.controller.active_waypoint
        if target is not None and target != self.target:
            self.target = target
            self.target_pub.publish(conv.pose_stamped(target, self.frame_id, rospy.Time.now()))


def main():
    run_node('pid_controller', PidControllerNode)
