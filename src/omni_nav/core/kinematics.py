"""Wheel kinematics of n-wheel omnidirectional platforms (thesis section 4.1).

Inverse kinematics (eq. 4.8): wheel speeds = T_k @ body twist, one row per
wheel built from its position (x_i, y_i), frame angle beta_i, roller angle
gamma_i and the wheel radius r.  The forward model is the pseudo-inverse of
T_k (the printed eq. 4.15 has a typo in its last row, so it is not used).
"""
import math

import numpy as np

from omni_nav.core.geometry import body_to_world, world_to_body


def wheel_matrix(wheels, radius_m):
    """T_k of eq. 4.8: (n, 3) matrix from body twist (v, vn, w) to wheel rad/s."""
    rows = []
    for w in wheels:
        s_gb = math.sin(w.gamma_rad + w.beta_rad)
        c_gb = math.cos(w.gamma_rad + w.beta_rad)
        denom = radius_m * math.sin(w.gamma_rad)
        rows.append([s_gb / denom, -c_gb / denom,
                     (-w.y_m * s_gb - w.x_m * c_gb) / denom])
    return np.array(rows)


class Kinematics:
    """Inverse and forward kinematics of one robot, with a wheel-speed limit."""

    def __init__(self, robot):
        self.robot = robot
        self.inverse_matrix = wheel_matrix(robot.wheels, robot.wheel_radius_m)
        self.forward_matrix = np.linalg.pinv(self.inverse_matrix)

    def wheel_speeds(self, twist_body):
        """Body twist (vx [m/s], vy [m/s], wz [rad/s]) -> wheel speeds [rad/s]."""
        return self.inverse_matrix @ np.asarray(twist_body, dtype=float)

    def body_twist(self, wheel_rad_s):
        """Wheel speeds [rad/s] -> least-squares body twist (vx, vy, wz)."""
        return self.forward_matrix @ np.asarray(wheel_rad_s, dtype=float)

    def wheel_speeds_from_world(self, twist_world, theta_rad):
        """Eq. 4.11: world twist -> wheel speeds, q_w = T_k R(theta)^T q_r."""
        return self.wheel_speeds(world_to_body(twist_world, theta_rad))

    def world_twist(self, wheel_rad_s, theta_rad):
        """Wheel speeds -> world twist."""
        return body_to_world(self.body_twist(wheel_rad_s), theta_rad)


def limit_wheel_speeds(wheel_rad_s, max_rad_s):
    """Scale all wheels by one factor so that none exceeds ``max_rad_s``.

    Scaling together keeps the direction of motion (a per-wheel clip would
    change the twist).  Returns (limited speeds, scale factor <= 1).
    """
    wheel_rad_s = np.asarray(wheel_rad_s, dtype=float)
    peak = float(np.max(np.abs(wheel_rad_s))) if wheel_rad_s.size else 0.0
    if peak <= max_rad_s or peak == 0.0:
        return wheel_rad_s.copy(), 1.0
    scale = max_rad_s / peak
    return wheel_rad_s * scale, scale


def rad_s_to_erpm(wheel_rad_s, motor):
    """Wheel speed [rad/s] -> motor electrical RPM (pole pairs x gear)."""
    return np.asarray(wheel_rad_s, dtype=float) * motor.erpm_per_rad_s


def erpm_to_rad_s(erpm, motor):
    """Motor electrical RPM -> wheel speed [rad/s]."""
    return np.asarray(erpm, dtype=float) / motor.erpm_per_rad_s
