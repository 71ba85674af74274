"""Headless scenario runner: the nodes' core objects against the simulation.

Runs in simulated time with the ROS stack's rates (controller 100 Hz, mocap
120 Hz, lidar 7 Hz, spatial horizon and VFH 10 Hz) as a discrete-event
loop: the plant is integrated exactly from one event to the next.  The
pipeline is the one of the ROS graph: global planner -> spatial horizon ->
VFH (on the local costmap) -> PID position controller -> plant.  Without a
``nav`` configuration the waypoints go straight to the controller (the
chapter 5 experiments).
"""
import heapq
import math
from dataclasses import dataclass, field

import numpy as np

from omni_nav.core.geometry import Pose2D
from omni_nav.core.local_costmap import LocalCostmap, LocalCostmapParams
from omni_nav.core.planner import GlobalPlanner, PlannerParams, PlanningError
from omni_nav.core.position_controller import REACHED, ControllerParams, PositionController
from omni_nav.core.spatial_horizon import HorizonParams, SpatialHorizon
from omni_nav.core.vfh import CLEAR, STUCK, LineOfSight, VfhFilter, VfhParams
from omni_nav.core.vfh import preset as vfh_preset
from omni_nav.sim.faults import DelayLine, Faults
from omni_nav.sim.simulation import Simulation

CONTROL_RATE_HZ = 100.0
MOCAP_RATE_HZ = 120.0
NAV_RATE_HZ = 10.0
POSE_TIMEOUT_S = 0.05


@dataclass
class NavConfig:
    """The navigation layer of chapter 6: planner, horizon, costmap, VFH."""

    planner: PlannerParams = field(default_factory=PlannerParams)
    horizon: HorizonParams = field(default_factory=HorizonParams)
    costmap: LocalCostmapParams = field(default_factory=LocalCostmapParams)
    vfh: VfhParams = field(default_factory=VfhParams)
    replan_on_obstacles: bool = False    # observed obstacles go into the global plan
    line_of_sight: bool = False          # pull hidden subgoals back along the path
    goal_tolerance_m: float = 0.5        # make_plan tolerance


def nav_config(robot, variant='improved', **horizon):
    """The navigation layer for ``robot``: the ``thesis`` VFH or the ``improved`` stack.

    ``improved`` plans with a 5 cm padding on the inscribed radius and on the
    footprint (its configuration space at the start heading), uses the
    footprint-aware VFH with hysteresis, direction preference and escape,
    pulls hidden subgoals back along the path, and replans with the
    obstacles the lidar has seen.
    """
    improved = variant == 'improved'
    r_plan = robot.inscribed_radius_m + (0.05 if improved else 0.0)
    return NavConfig(
        planner=PlannerParams(inscribed_radius_m=r_plan, inflation_radius_m=max(0.55, r_plan + 0.1),
                              footprint=tuple(robot.footprint) if improved else ()),
        horizon=HorizonParams(**horizon),
        costmap=LocalCostmapParams(inscribed_radius_m=robot.inscribed_radius_m,
                                   inflation_radius_m=max(0.55, robot.inscribed_radius_m + 0.1)),
        vfh=vfh_preset(variant, robot), replan_on_obstacles=improved, line_of_sight=improved)


@dataclass
class Scenario:
    """One run: robot, world, start, goal or waypoints, stack configuration."""

    robot: object
    start: tuple
    waypoints: list
    world: object = None
    params: ControllerParams = None
    nav: NavConfig = None
    timeout_s: float = 60.0
    settle_after_s: float = 1.0        # keep recording after the goal
    success_radius_m: float = None     # None: success = the controller reached the goal
    faults: Faults = field(default_factory=Faults)
    seed: int = 0
    stop_on_collision: bool = False

    def controller_params(self):
        """Scenario parameters, or the robot's gains with thesis defaults."""
        if self.params is not None:
            return self.params
        r = self.robot
        return ControllerParams(kp=r.kp, ki=r.ki, kd=r.kd)


@dataclass
class RunResult:
    """Trajectory (one row per mocap sample) and the outcome of a run."""

    t: np.ndarray
    pose: np.ndarray              # (n, 3) true pose
    cmd_body: np.ndarray          # (n, 3) command held at each sample
    reached: bool
    time_to_goal_s: float
    collisions: int
    min_clearance_m: float
    waypoint_times_s: list = field(default_factory=list)
    plan: list = None             # the first global plan
    replans: int = 0
    stuck_events: int = 0
    failure: str = ''

    @property
    def success(self):
        return self.reached and self.collisions == 0

    def path_tracking_error(self, path=None):
        """Mean and max distance [m] from the trajectory to ``path`` (default: the first plan)."""
        path = path if path is not None else self.plan
        if not path:
            return math.nan, math.nan
        d = distances_to_polyline(self.pose[:, :2], np.asarray(path)[:, :2])
        return float(d.mean()), float(d.max())


def distances_to_polyline(points, polyline):
    """Distance of each point to the nearest segment of ``polyline``."""
    a, b = polyline[:-1], polyline[1:]
    ab = b - a
    denom = np.maximum((ab ** 2).sum(axis=1), 1e-12)
    p = points[:, None, :]
    t = np.clip(((p - a) * ab).sum(axis=2) / denom, 0.0, 1.0)
    closest = a + t[..., None] * ab
    return np.sqrt(((p - closest) ** 2).sum(axis=2)).min(axis=1)


class _Stack:
    """The ROS graph's objects wired as the nodes wire them."""

    def __init__(self, scenario):
        self.s = scenario
        self.controller = PositionController(scenario.controller_params())
        self.nav = scenario.nav
        self.goal = Pose2D(*scenario.waypoints[-1])
        self.pose = None
        self.pose_time = -math.inf
        self.replans = 0
        self.stuck_events = 0
        self.plan = None
        self.failure = ''
        if self.nav is None:
            self.controller.set_waypoints(scenario.waypoints)
            return
        self.planner = GlobalPlanner(self.nav.planner)
        self.planner.set_map(scenario.world.static_map)
        self.horizon = SpatialHorizon(self.nav.horizon)
        self.costmap = LocalCostmap(self.nav.costmap)
        self.costmap.set_static(scenario.world.static_map)
        self.vfh = VfhFilter(self.nav.vfh)
        self.have_costmap = False
        self.failures = 0

    def make_plan(self, start, now, reason='new_goal'):
        try:
            plan = self.planner.plan(start, self.goal, self.nav.goal_tolerance_m)
        except PlanningError as err:
            self.failures += 1
            self.failure = '%s: %s' % (err.reason, err)
            return False
        self.failures = 0
        if reason == 'new_goal' or self.horizon.accept_replan(reason, plan.length_m, start):
            self.horizon.set_path(plan.poses, plan.goal, now)
            if self.plan is None:
                self.plan = plan.poses
            self.replans += reason != 'new_goal'
        else:
            self.horizon.path_time = now
        return True

    def on_pose(self, pose, now):
        self.pose, self.pose_time = pose, now

    def on_scan(self, ranges, laser_pose, now, spec):
        if self.nav is None or ranges is None or self.pose is None:
            return
        self.costmap.update(ranges, spec.angles(), laser_pose, self.pose[:2], now, spec.range_min)
        self.have_costmap = True

    def on_nav_tick(self, now):
        if self.nav is None or self.pose is None or now - self.pose_time > POSE_TIMEOUT_S:
            return
        if self.horizon.points is None:
            if not self.make_plan(self.pose, now):
                return
        grid = self.costmap.grid() if self.have_costmap else None
        los = LineOfSight(grid, self.nav.vfh, self.pose.theta, self.vfh.cspace) \
            if self.nav.line_of_sight and grid is not None else None
        subgoal = self.horizon.update(self.pose, now, los)
        result = None
        if self.nav.vfh.enabled and self.have_costmap:
            result = self.vfh.filter(grid, self.pose, subgoal)
            self.controller.set_speed_limit(result.speed_limit_m_s)
            self.stuck_events += result.status == STUCK
            setpoint = result.setpoint
        else:
            setpoint = subgoal
        blocked = self.nav.replan_on_obstacles and (self.horizon.path_blocked or
                                                    (result is not None and result.status != CLEAR))
        reason = self.horizon.replan_reason(self.pose, now, blocked)
        if reason is not None:
            if self.nav.replan_on_obstacles and grid is not None:
                self.planner.merge_local(grid)
            self.make_plan(self.pose, now, reason)
            if self.failures >= self.nav.horizon.max_replan_failures:
                self.controller.stop()
                return
        if self.controller.active_waypoint is None or \
                math.dist(self.controller.active_waypoint[:2], setpoint[:2]) > 1e-6 or \
                abs(self.controller.active_waypoint[2] - setpoint[2]) > 1e-9:
            self.controller.set_goal(setpoint)

    def on_control_tick(self, now, dt):
        if self.pose is None or now - self.pose_time > POSE_TIMEOUT_S:
            return np.zeros(3), None
        out = self.controller.update(self.pose, dt)
        return out.cmd_body, out

    def at_goal(self, out):
        if out is None or out.status != REACHED:
            return False
        return self.nav is None or self.horizon.subgoal == self.goal


def run_scenario(scenario):
    """Run ``scenario`` until the goal (plus settling), a failure or the time-out."""
    sim = Simulation(scenario.robot, scenario.start, scenario.world, faults=scenario.faults,
                     seed=scenario.seed)
    stack = _Stack(scenario)
    delay = DelayLine(scenario.faults.latency_s)
    spec = sim.lidar.spec if sim.lidar is not None else None
    periods = {'mocap': 1.0 / MOCAP_RATE_HZ, 'control': 1.0 / CONTROL_RATE_HZ, 'nav': 1.0 / NAV_RATE_HZ}
    if spec is not None:
        periods['scan'] = 1.0 / spec.rate_hz
    # (time, priority, name, tick): sensors before consumers at equal times.
    priority = {'mocap': 0, 'scan': 1, 'nav': 2, 'control': 3}
    events = [(0.0, priority[name], name, 0) for name in periods]
    heapq.heapify(events)
    cmd = np.zeros(3)
    t = 0.0
    end = scenario.timeout_s
    ts, poses, cmds, wp_times = [], [], [], []
    reached_at = None
    last_index = 0
    while events:
        t_ev, prio, name, tick = heapq.heappop(events)
        if t_ev > end:
            break
        sim.advance(cmd, t_ev - t)
        t = t_ev
        heapq.heappush(events, ((tick + 1) * periods[name], prio, name, tick + 1))
        if name == 'mocap':
            if sim.check_collision() and scenario.stop_on_collision:
                end = t
            measured = sim.mocap(t)
            if measured is not None:
                delay.push(t, ('pose', measured))
            ts.append(t)
            poses.append(sim.pose)
            cmds.append(cmd.copy())
            if scenario.success_radius_m is not None and reached_at is None and \
                    math.dist(sim.pose[:2], stack.goal[:2]) <= scenario.success_radius_m:
                reached_at = t
                end = min(end, t + scenario.settle_after_s)
        elif name == 'scan':
            ranges = sim.scan()
            if ranges is not None:
                delay.push(t, ('scan', (ranges, sim.laser_pose())))
        for captured, (kind, item) in delay.pop_ready(t):
            if kind == 'pose':
                stack.on_pose(item, t)
            else:
                stack.on_scan(item[0], item[1], captured, spec)
        if name == 'nav':
            stack.on_nav_tick(t)
            if stack.nav is not None and stack.failures >= stack.nav.horizon.max_replan_failures:
                end = t
        elif name == 'control':
            cmd, out = stack.on_control_tick(t, periods['control'])
            if out is not None and out.waypoint_index != last_index and stack.nav is None:
                wp_times.append(t)
                last_index = out.waypoint_index
            if scenario.success_radius_m is None and reached_at is None and stack.at_goal(out):
                reached_at = t
                wp_times.append(t)
                end = min(end, t + scenario.settle_after_s)
    return RunResult(np.array(ts), np.array(poses), np.array(cmds), reached_at is not None,
                     reached_at if reached_at is not None else math.nan, sim.collisions,
                     sim.min_clearance, wp_times, stack.plan, stack.replans, stack.stuck_events,
                     stack.failure)
