"""Black-box plant of thesis section 4.2: per axis G(s) = k / (s (tau s + 1)).

The commanded body twist is rotated into the map frame (the frame in which
the thesis identified the model) and each axis follows a first-order lag
from commanded to actual velocity, integrated to position.  The input is
held constant over a step and the lag is integrated exactly, so any step
length gives the same trajectory at the sample instants.
"""
import math

import numpy as np

from omni_nav.core.first_order import lag_step
from omni_nav.core.geometry import Pose2D, body_to_world, integrate_twist, wrap_angle


class BlackBoxPlant:
    """Pose and world-frame velocity of a robot driven by body-frame commands."""

    def __init__(self, model, pose=(0.0, 0.0, 0.0)):
        self.model = tuple(model)
        self.reset(pose)

    def reset(self, pose):
        """Put the robot at ``pose`` at rest."""
        self.pose = Pose2D(*pose)
        self.velocity_world = np.zeros(3)

    def step(self, cmd_body, dt):
        """Advance ``dt`` seconds with the body command (vx, vy, wz) held."""
        if dt <= 0:
            return self.pose
        u_world = body_to_world(cmd_body, self.pose.theta)
        state = np.array(self.pose)
        for axis, axis_model in enumerate(self.model):
            v1, dx = lag_step(self.velocity_world[axis], u_world[axis],
                              axis_model.k, axis_model.tau_s, dt)
            self.velocity_world[axis] = v1
            state[axis] += dx
        self.pose = Pose2D(state[0], state[1], wrap_angle(state[2]))
        return self.pose

    @property
    def velocity_body(self):
        """Actual twist in base_link."""
        c, s = math.cos(self.pose.theta), math.sin(self.pose.theta)
        vx, vy, wz = self.velocity_world
        return np.array([c * vx + s * vy, -s * vx + c * vy, wz])


class KinematicPlant(BlackBoxPlant):
    """Plant driven by measured wheel speeds (hardware-in-the-loop mode).

    The wheel dynamics live in the (emulated) motor controllers, so the body
    twist from forward kinematics moves the robot directly.
    """

    def __init__(self, kinematics, pose=(0.0, 0.0, 0.0)):
        self.kinematics = kinematics
        super().__init__(model=(), pose=pose)

    def step_wheels(self, wheel_rad_s, dt):
        """Advance ``dt`` seconds with the wheel speeds [rad/s] held."""
        twist_body = self.kinematics.body_twist(wheel_rad_s)
        self.velocity_world = body_to_world(twist_body, self.pose.theta)
        self.pose = integrate_twist(self.pose, twist_body, dt)
        return self.pose
