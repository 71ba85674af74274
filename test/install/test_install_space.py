"""The install space (``catkin_make install``, as a binary release is laid out) works on its own:
run by ``make install-test`` with install/setup.bash sourced instead of devel/setup.bash.

Every Python module imports from the install prefix, the nodes find the robot YAMLs and maps in
share/omni_nav, the installed scripts start, and sim.launch drives a goal to success (also with the
installed move_base plugins, where move_base is found).
"""
import os
import pkgutil
import subprocess
import sys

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
    for tool in ('run_scenarios', 'tune_pid', 'step_report', 'estimate_model', 'robot_description'):
        out = subprocess.run([os.path.join(bin_dir, tool), '--help'], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, (tool, out.stderr[-400:])
    out = subprocess.run([os.path.join(bin_dir, 'tune_pid'), '--robot', 'omni'], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0 and 'Kp' in out.stdout, out.stderr[-400:]


def move_base_missing():
    if subprocess.run(['rospack', 'find', 'move_base'], capture_output=True, check=False).returncode != 0:
        return 'move_base not found (ros-noetic-navigation)'
    if not os.path.exists(os.path.join(PREFIX, 'lib', 'libomni_nav_move_base_plugins.so')):
        return 'the move_base plugins were not built'
    return ''


@pytest.mark.parametrize('planner', ['embedded', 'plugin'])
def test_sim_launch_drives_a_goal(planner):
    if planner == 'plugin' and move_base_missing():
        pytest.skip(move_base_missing())
    port = PORT + (planner == 'plugin')
    out = subprocess.run([sys.executable, os.path.join(os.path.dirname(__file__), 'drive_goal.py'), planner,
                          str(port)], capture_output=True, text=True, timeout=400)
    assert out.returncode == 0, out.stdout[-1000:] + out.stderr[-2000:]


if __name__ == '__main__':
    sys.exit(pytest.main([__file__, '-q']))
