"""global_planner node: the embedded stand-in for move_base's make_plan.

Plans on the static ``map`` inflated like costmap_2d (optionally with the
obstacles seen in ``local_costmap``), serves nav_msgs/GetPlan and publishes
the last plan.  An empty start frame means "from the robot pose".  A failed
request returns an empty plan, as GlobalPlanner does, and the reason is
logged and published on ``~status``.

| parameter | default | meaning |
|---|---|---|
| ~robot | omni | robot YAML: the footprint radii |
| ~plan_radius | inscribed | lethal zone around obstacles: inscribed or circumscribed radius ... |
| ~plan_padding | 0.05 | ... plus this padding [m]; also the footprint's padding |
| ~footprint_aware | true | inflate the footprint's configuration space at the start heading, not a circle |
| ~inflation_radius | max(0.55, plan radius + 0.1) | [m] costmap_2d inflation_radius |
| ~cost_scaling_factor | 10.0 | costmap_2d inflation exponent |
| ~use_astar | true | A* (true) or Dijkstra |
| ~allow_unknown | true | plan through unknown cells |
| ~neutral_cost, ~cost_factor, ~lethal_cost | 50, 3.0, 253 | GlobalPlanner cost model |
| ~orientation_mode | forward | none, forward or goal |
| ~smooth | true | any-angle shortcuts of the grid path |
| ~default_tolerance | 0.0 | used when a request's tolerance is 0 [m] |
| ~use_observed_obstacles | true | fold ``local_costmap`` lethal cells into the plan |
| ~service | move_base/make_plan | name of the GetPlan service |
| ~frame_id | map | fixed frame |

Topics: subscribes ``map``, ``pose``, ``local_costmap``; publishes ``~plan``
(nav_msgs/Path) and ``~status`` (std_msgs/String, latched: ok or the reason).
"""
import threading

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Path
from nav_msgs.srv import GetPlan, GetPlanResponse
from std_msgs.msg import String

from omni_nav.core.planner import GlobalPlanner, PlannerParams, PlanningError
from omni_nav.core.robot import load_robot
from omni_nav.ros import conversions as conv
from omni_nav.ros.frames import FrameError, FrameTransformer
from omni_nav.ros.params import ParamError, get_choice, get_float, run_node


def planner_params_from_ros(robot):
    """PlannerParams from the private parameters (robot radii as defaults)."""
    radius_name = get_choice('plan_radius', 'inscribed', ('inscribed', 'circumscribed'))
    radius = robot.circumscribed_radius_m if radius_name == 'circumscribed' else robot.inscribed_radius_m
    padding = get_float('plan_padding', 0.05, minimum=0.0)
    radius += padding
    footprint = tuple(robot.footprint) if rospy.get_param('~footprint_aware', True) else ()
    try:
        return PlannerParams(
            use_astar=bool(rospy.get_param('~use_astar', True)),
            allow_unknown=bool(rospy.get_param('~allow_unknown', True)),
            neutral_cost=get_float('neutral_cost', 50.0),
            cost_factor=get_float('cost_factor', 3.0),
            lethal_cost=int(rospy.get_param('~lethal_cost', 253)),
            inscribed_radius_m=radius,
            inflation_radius_m=get_float('inflation_radius', max(0.55, radius + 0.1)),
            cost_scaling_factor=get_float('cost_scaling_factor', 10.0),
            orientation_mode=get_choice('orientation_mode', 'forward', ('none', 'forward', 'goal')),
            smooth=bool(rospy.get_param('~smooth', True)),
            footprint=footprint, footprint_padding_m=padding).validate()
    except ValueError as err:
        raise ParamError(str(err)) from None


class GlobalPlannerNode:
    """Holds the map, answers make_plan."""

    def __init__(self):
        robot = load_robot(rospy.get_param('~robot', 'omni'))
        self.planner = GlobalPlanner(planner_params_from_ros(robot))
        self.default_tolerance = get_float('default_tolerance', 0.0, minimum=0.0)
        self.frames = FrameTransformer(rospy.get_param('~frame_id', 'map'))
        self.lock = threading.Lock()
        self.robot_pose = None
        self.plan_pub = rospy.Publisher('~plan', Path, queue_size=1, latch=True)
        self.status_pub = rospy.Publisher('~status', String, queue_size=1, latch=True)
        rospy.Subscriber('map', OccupancyGrid, self.on_map, queue_size=1)
        rospy.Subscriber('pose', PoseStamped, self.on_pose, queue_size=1)
        if rospy.get_param('~use_observed_obstacles', True):
            rospy.Subscriber('local_costmap', OccupancyGrid, self.on_local, queue_size=1)
        self.service = rospy.Service(rospy.get_param('~service', 'move_base/make_plan'), GetPlan,
                                     self.on_make_plan)

    def on_map(self, msg):
        with self.lock:
            self.planner.set_map(conv.grid_from_msg(msg))
        rospy.loginfo('global_planner: map %d x %d at %.3f m', msg.info.width, msg.info.height,
                      msg.info.resolution)

    def on_pose(self, msg):
        _, pose = conv.pose2d_from_msg(msg)
        if pose.is_finite():
            self.robot_pose = pose

    def on_local(self, msg):
        if msg.header.frame_id.lstrip('/') != self.frames.fixed_frame:
            rospy.logwarn_throttle(5.0, 'global_planner: local costmap in frame %r, expected %r; ignored'
                                   % (msg.header.frame_id, self.frames.fixed_frame))
            return
        with self.lock:
            if self.planner.grid is not None:
                self.planner.merge_local(conv.grid_from_msg(msg))

    def fail(self, text):
        rospy.logerr('global_planner: %s', text)
        self.status_pub.publish(String(data=text))
        return GetPlanResponse()

    def on_make_plan(self, req):
        try:
            goal = self.frames.to_fixed(req.goal)
            if req.start.header.frame_id == '':
                if self.robot_pose is None:
                    return self.fail('no robot pose yet for an empty start')
                start = self.robot_pose
            else:
                start = self.frames.to_fixed(req.start)
        except FrameError as err:
            return self.fail(str(err))
        tolerance = req.tolerance if req.tolerance > 0 else self.default_tolerance
        try:
            with self.lock:
                plan = self.planner.plan(start, goal, tolerance)
        except PlanningError as err:
            return self.fail('%s: %s' % (err.reason, err))
        msg = conv.path_msg(plan.poses, self.frames.fixed_frame, rospy.Time.now())
        self.plan_pub.publish(msg)
        self.status_pub.publish(String(data='ok'))
        if plan.goal_replaced:
            rospy.logwarn('global_planner: goal blocked, planned to (%.2f, %.2f) within the tolerance',
                          plan.goal[0], plan.goal[1])
        return GetPlanResponse(plan=msg)


def main():
    run_node('global_planner', GlobalPlannerNode)
