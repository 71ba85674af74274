"""Every launch file resolves (args, includes, nodes) in the built workspace."""
import subprocess

import pytest

from needs import ros_environment

CASES = [
    ('sim.launch', []), ('sim.launch', ['robot:=mecanum', 'world:=u_shape', 'vfh:=thesis', 'rviz:=true']),
    ('sim.launch', ['hardware:=emulated', 'navigation:=false']), ('demo.launch', []),
    ('robot.launch', []), ('robot.launch', ['planner:=move_base', 'vfh:=off']),
    ('navigation.launch', []), ('controller.launch', ['kp:=1.5']),
]


@pytest.mark.parametrize('launch,args', CASES)
def test_launch_file_resolves(launch, args):
    ros_environment()
    out = subprocess.run(['roslaunch', '--nodes', 'omni_nav', launch] + args, capture_output=True, text=True,
                         timeout=60, check=False)
    assert out.returncode == 0, out.stderr
    nodes = out.stdout.split()
    assert nodes, 'no nodes'
    if launch.startswith('sim') and 'navigation:=false' not in args:
        assert '/spatial_horizon' in nodes and '/vfh' in nodes
    if 'hardware:=emulated' in args:
        assert '/vesc_driver' in nodes
    if 'rviz:=true' in args:
        assert '/rviz' in nodes


def test_kp_override_reaches_the_controller():
    ros_environment()
    out = subprocess.run(['roslaunch', '--dump-params', 'omni_nav', 'controller.launch', 'kp:=1.5'],
                         capture_output=True, text=True, timeout=60, check=False)
    assert out.returncode == 0, out.stderr
    assert "/pid_controller/kp_x: 1.5" in out.stdout
