"""Every launch file resolves (args, includes, nodes) in the built workspace."""
import subprocess

import pytest

from needs import ros_environment

CASES = [
    ('sim.launch', []), ('sim.launch', ['robot:=mecanum', 'world:=u_shape', 'vfh:=thesis', 'rviz:=true']),
    ('sim.launch', ['hardware:=emulated', 'navigation:=false']), ('demo.launch', []),
    ('robot.launch', []), ('robot.launch', ['planner:=move_base', 'vfh:=off']),
    ('navigation.launch', []), ('controller.launch', ['kp:=1.5']),
    ('sim.launch', ['planner:=plugin', 'rviz:=true']), ('sim.launch', ['planner:=move_base']),
    ('robot.launch', ['planner:=plugin', 'robot:=mecanum']),
]
# planner -> nodes that must run / must not (move_base itself is only resolved, not started).
PLANNER_NODES = {
    'plugin': ({'/move_base'}, {'/pid_controller', '/spatial_horizon', '/vfh', '/global_planner'}),
    'move_base': ({'/planner/move_base', '/pid_controller', '/spatial_horizon', '/vfh'}, {'/global_planner'}),
}


@pytest.mark.parametrize('launch,args', CASES)
def test_launch_file_resolves(launch, args):
    ros_environment()
    out = subprocess.run(['roslaunch', '--nodes', 'omni_nav', launch] + args, capture_output=True, text=True,
                         timeout=60, check=False)
    assert out.returncode == 0, out.stderr
    nodes = out.stdout.split()
    assert nodes, 'no nodes'
    planner = next((a.split(':=')[1] for a in args if a.startswith('planner:=')), 'embedded')
    if planner in PLANNER_NODES:
        present, absent = PLANNER_NODES[planner]
        assert present <= set(nodes) and not absent & set(nodes), nodes
    elif launch.startswith('sim') and 'navigation:=false' not in args:
        assert '/spatial_horizon' in nodes and '/vfh' in nodes
    if 'hardware:=emulated' in args:
        assert '/vesc_driver' in nodes
    if 'rviz:=true' in args:
        assert '/rviz' in nodes


def test_plugin_mode_passes_the_stack_arguments_to_both_plugins():
    ros_environment()
    out = subprocess.run(['roslaunch', '--dump-params', 'omni_nav', 'sim.launch', 'planner:=plugin', 'robot:=mecanum',
                          'vfh:=thesis', 'lookahead:=1.5'], capture_output=True, text=True, timeout=60, check=False)
    assert out.returncode == 0, out.stderr
    for line in ('/move_base/base_local_planner: omni_nav/OmniLocalPlanner',
                 '/move_base/base_global_planner: omni_nav/OmniGlobalPlanner',
                 '/move_base/OmniLocalPlanner/robot: mecanum', '/move_base/OmniLocalPlanner/preset: thesis',
                 '/move_base/OmniLocalPlanner/lookahead_m: 1.5', '/move_base/OmniGlobalPlanner/robot: mecanum',
                 '/move_base/make_plan_add_unreachable_goal: false'):
        assert line in out.stdout, line


def test_move_base_mode_neither_appends_unreachable_goals_nor_clears_costmaps():
    ros_environment()
    out = subprocess.run(['roslaunch', '--dump-params', 'omni_nav', 'sim.launch', 'planner:=move_base'],
                         capture_output=True, text=True, timeout=60, check=False)
    assert out.returncode == 0, out.stderr
    for line in ('/planner/move_base/make_plan_add_unreachable_goal: false',
                 '/planner/move_base/make_plan_clear_costmap: false',
                 '/spatial_horizon/make_plan_service: planner/move_base/make_plan'):
        assert line in out.stdout, line
    layers = out.stdout.split('/planner/move_base/global_costmap/plugins:')[1].split('\n/')[0]
    assert 'costmap_2d::ObstacleLayer' in layers          # make_plan sees what the lidar saw


def test_kp_override_reaches_the_controller():
    ros_environment()
    out = subprocess.run(['roslaunch', '--dump-params', 'omni_nav', 'controller.launch', 'kp:=1.5'],
                         capture_output=True, text=True, timeout=60, check=False)
    assert out.returncode == 0, out.stderr
    assert "/pid_controller/kp_x: 1.5" in out.stdout
