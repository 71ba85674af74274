"""Headless scenario runner: the nodes' core objects against the plant.

Runs in simulated time with the ROS stack's rates (controller 100 Hz, mocap
120 Hz) as a discrete-event loop: the plant is integrated exactly from one
event to the next, so the result does not depend on a base step.
"""
from dataclasses import dataclass, field

import numpy as np

from omni_nav.core.position_controller import MOVING, REACHED, ControllerParams, PositionController
from omni_nav.sim.plant import BlackBoxPlant

CONTROL_RATE_HZ = 100.0
MOCAP_RATE_HZ = 120.0


@dataclass
class Scenario:
    """A position-control run: robot, start pose, waypoints and limits."""

    robot: object
    start: tuple
    waypoints: list
    params: ControllerParams = None
    timeout_s: float = 60.0
    settle_after_s: float = 1.0      # keep recording after the last waypoint
    pose_noise_std: tuple = (0.0, 0.0, 0.0)  # mocap noise [m, m, rad]
    seed: int = 0

    def controller_params(self):
        """Scenario parameters, or the robot's gains with thesis defaults."""
        if self.params is not None:
            return self.params
        r = self.robot
        return ControllerParams(kp=r.kp, ki=r.ki, kd=r.kd)


@dataclass
class RunResult:
    """Trajectory (one row per mocap sample) and outcome of a run."""

    t: np.ndarray
    pose: np.ndarray            # (n, 3) true pose
    cmd_body: np.ndarray        # (n, 3) last command at each sample
    reached: bool
    time_to_goal_s: float
    waypoint_times_s: list = field(default_factory=list)


def run_scenario(scenario):
    """Run ``scenario`` to the last waypoint (plus settling) or the time-out."""
    rng = np.random.default_rng(scenario.seed)
    plant = BlackBoxPlant(scenario.robot.model, scenario.start)
    controller = PositionController(scenario.controller_params())
    controller.set_waypoints(scenario.waypoints)
    noise = np.asarray(scenario.pose_noise_std, dtype=float)
    dt_ctrl = 1.0 / CONTROL_RATE_HZ
    i_ctrl = i_pose = 0
    t = 0.0
    cmd = np.zeros(3)
    measured = None
    ts, poses, cmds, wp_times = [], [], [], []
    last_index = 0
    reached_at = None
    end = scenario.timeout_s
    while t < end:
        t_ctrl, t_pose = i_ctrl * dt_ctrl, i_pose / MOCAP_RATE_HZ
        t_next = min(t_ctrl, t_pose)
        plant.step(cmd, t_next - t)
        t = t_next
        if t_pose <= t:
            i_pose += 1
            measured = np.array(plant.pose) + (rng.normal(0.0, noise) if noise.any() else 0.0)
            ts.append(t)
            poses.append(plant.pose)
            cmds.append(cmd.copy())
        if t_ctrl <= t:
            i_ctrl += 1
            if measured is None:
                continue
            out = controller.update(measured, dt_ctrl)
            cmd = out.cmd_body
            if out.waypoint_index != last_index:
                wp_times.append(t)
                last_index = out.waypoint_index
            if out.status == REACHED and reached_at is None:
                reached_at = t
                wp_times.append(t)
                end = min(end, t + scenario.settle_after_s)
            elif out.status == MOVING:
                reached_at = None
    return RunResult(np.array(ts), np.array(poses), np.array(cmds),
                     reached_at is not None,
                     reached_at if reached_at is not None else float('nan'), wp_times)
