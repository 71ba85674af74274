"""The install space (``catkin_make install``, as a binary release is laid out) works on its own:
run by ``make install-test`` with install/setup.bash sourced instead of devel/setup.bash.

Every Python module imports from the install prefix, the nodes find the robot YAMLs and maps in
share/omni_nav, the installed scripts start, and sim.launch drives a goal to success.
"""
import os
import pkgutil
import subprocess
import sys
import time

import pytest

PREFIX = os.environ.get('OMNI_NAV_INSTALL_PREFIX', '')
PORT = 11396


@pytest.fixture(scope='module', autouse=True)
def install_prefix():
    if not PREFIX:
        pytest.fail('OMNI_NAV_INSTALL_PREFIX is not set: run make install-test')
    assert os.path.isfile(os.path.join(PREFIX, 'share', 'omni_nav', 'package.xml'))


def test_every_module_imports_from_the_install_prefix():
    import omni_nav
    assert os.path.realpath(omni_nav.__file__).startswith(os.path.realpath(PREFIX)), omni_nav.__file__
    names = [m.name for m in pkgutil.walk_packages(omni_nav.__path__, 'omni_nav.')]
    assert 'omni_nav.tools.run_scenarios' in names and 'omni_nav.core.local_planner' in names
    failed = {}
    for name in names:
        try:
            __import__(name)
        except Exception as err:          # noqa: BLE001 - the report names every failure
            failed[name] = repr(err)
    assert not failed, failed


def test_data_comes_from_share():
    from omni_nav.core.package_paths import package_root
    from omni_nav.core.robot import load_robot
    assert package_root() == os.path.join(os.path.realpath(PREFIX), 'share', 'omni_nav')
    assert load_robot('mecanum').footprint and load_robot('omni').footprint


def test_run_scenarios_finds_the_worlds(tmp_path):
    scenarios = tmp_path / 'one.yaml'
    scenarios.write_text('scenarios:\n  - {name: omni single obstacle, robot: omni, world: single_obstacle, kp: 2.0}\n')
    out = subprocess.run([os.path.join(PREFIX, 'lib', 'omni_nav', 'run_scenarios'), str(scenarios)],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-800:]
    assert '| omni single obstacle | yes |' in out.stdout, out.stdout


def test_installed_scripts_start():
    bin_dir = os.path.join(PREFIX, 'lib', 'omni_nav')
    for tool in ('run_scenarios', 'tune_pid', 'step_report', 'estimate_model'):
        out = subprocess.run([os.path.join(bin_dir, tool), '--help'], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, (tool, out.stderr[-400:])
    out = subprocess.run([os.path.join(bin_dir, 'tune_pid'), '--robot', 'omni'], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0 and 'Kp' in out.stdout, out.stderr[-400:]


def test_sim_launch_drives_a_goal():
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % PORT)
    os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
    launch = subprocess.Popen(['roslaunch', '-p', str(PORT), 'omni_nav', 'sim.launch', 'world:=single_obstacle'],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        time.sleep(3.0)
        import actionlib
        import rospy
        from actionlib_msgs.msg import GoalStatus
        from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

        from omni_nav.ros import conversions as conv
        from omni_nav.ros.waiting import wait_for_clock
        rospy.init_node('install_space_test', disable_signals=True)
        assert wait_for_clock(60.0), 'no /clock from the installed simulator'
        client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        assert client.wait_for_server(rospy.Duration(60.0)), 'no move_base action server'
        client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped((2.8, -1.2, 0.0), 'map', rospy.Time.now())))
        assert client.wait_for_result(rospy.Duration(90.0)), 'no result'
        assert client.get_state() == GoalStatus.SUCCEEDED, client.get_goal_status_text()
    finally:
        launch.terminate()
        _, err = launch.communicate(timeout=30)
    assert 'Traceback' not in err.decode(errors='replace'), err.decode(errors='replace')[-2000:]


if __name__ == '__main__':
    sys.exit(pytest.main([__file__, '-q']))
