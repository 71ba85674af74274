"""One simulated robot in a world: plant, mocap, lidar, collision tracking.

Shared by the ROS simulator node and the headless runner so both see the
same physics and sensors; the caller drives time.
"""
import math

import numpy as np

from omni_nav.core.geometry import Pose2D
from omni_nav.sim.faults import Faults
from omni_nav.sim.lidar import Lidar, LidarSpec
from omni_nav.sim.plant import BlackBoxPlant
from omni_nav.sim.world import footprint_contact


class Simulation:
    """Black-box plant of ``robot`` in ``world`` (None: free space, no lidar)."""

    def __init__(self, robot, start, world=None, lidar_spec=LidarSpec(), faults=Faults(), seed=0,
                 plant=None):
        self.robot = robot
        self.world = world
        self.faults = faults.validate()
        self.rng = np.random.default_rng(seed)
        self.plant = plant or BlackBoxPlant(robot.model, start)
        self.plant.reset(start)
        self.lidar = Lidar(world, lidar_spec, self.rng) if world is not None else None
        self.in_collision = False
        self.collisions = 0
        self.min_clearance = math.inf

    @property
    def pose(self):
        return self.plant.pose

    def teleport(self, pose):
        """Put the robot at ``pose`` at rest (RViz 2D Pose Estimate)."""
        self.plant.reset(pose)

    def advance(self, cmd_body, dt):
        """Integrate the plant ``dt`` seconds with ``cmd_body`` held."""
        return self.plant.step(cmd_body, dt)

    def check_collision(self):
        """Update the collision state at the true pose; True on a new collision."""
        if self.world is None:
            return False
        hit, clearance = footprint_contact(self.world, self.robot.footprint, self.pose)
        new = hit and not self.in_collision
        self.in_collision = hit
        self.collisions += int(new)
        self.min_clearance = min(self.min_clearance, clearance)
        return new

    def mocap(self, t):
        """Mocap sample at time ``t`` (noise applied), or None if it is lost."""
        if self.faults.pose_lost(t, self.rng):
            return None
        return Pose2D(*self.faults.noisy(self.pose, self.rng))

    def laser_pose(self):
        """Pose of the laser in the map frame (mount offset from the robot YAML)."""
        lx, ly, _lz, lyaw = self.robot.laser_pose
        x, y, th = self.pose
        c, s = math.cos(th), math.sin(th)
        return (x + c * lx - s * ly, y + s * lx + c * ly, th + lyaw)

    def scan(self):
        """One lidar scan (ranges) at the true pose, or None if lost or no world."""
        if self.lidar is None or self.faults.scan_lost(self.rng):
            return None
        return self.lidar.scan(self.laser_pose())
