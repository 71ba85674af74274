"""run_scenarios: run a file of headless scenarios and print their metrics.

rosrun omni_nav run_scenarios cfg/scenarios/thesis_obstacles.yaml
(or python3 -m omni_nav.tools.run_scenarios FILE).  One progress line per
scenario on stderr; a Markdown table of success, time to goal, collisions,
minimum clearance, path-tracking error and simulation speed on stdout.
Exit code 1 if any scenario failed, 2 if the file is unusable.
"""
import argparse
import sys
import time

from omni_nav.core.grid_map import read_yaml
from omni_nav.core.package_paths import package_path
from omni_nav.core.position_controller import ControllerParams
from omni_nav.core.robot import RobotConfigError, load_robot
from omni_nav.core.navigation import nav_params
from omni_nav.sim.runner import Scenario, run_scenario
from omni_nav.sim.world import WorldError, load_world


class ScenarioFileError(ValueError):
    """The scenario file cannot be used."""


def world_path(name):
    return name if name.endswith('.yaml') else package_path('maps', 'world_%s.yaml' % name)


def build(entry, defaults):
    spec = dict(defaults, **entry)
    try:
        robot = load_robot(spec['robot'])
        world = load_world(world_path(spec.get('world', 'arena')))
    except KeyError as err:
        raise ScenarioFileError('scenario %r lacks %s' % (spec.get('name', '?'), err)) from None
    except (RobotConfigError, WorldError) as err:
        raise ScenarioFileError(str(err)) from None
    stack = spec.get('stack', 'improved')
    if stack not in ('none', 'thesis', 'improved'):
        raise ScenarioFileError('stack must be none, thesis or improved, got %r' % stack)
    kp, ki = float(spec.get('kp', robot.kp[0])), float(spec.get('ki', 0.0))
    start = tuple(spec.get('start') or world.start or (0.0, 0.0, 0.0))
    goal = tuple(spec.get('goal') or world.goal)
    return Scenario(robot, start, [goal], world=world if stack != 'none' or world else None,
                    nav=None if stack == 'none' else nav_params(robot, stack),
                    params=ControllerParams(kp=(kp,) * 3, ki=(ki,) * 3),
                    timeout_s=float(spec.get('timeout', 60.0)), seed=int(spec.get('seed', 0)))


def main(argv=None):
    parser = argparse.ArgumentParser(prog='run_scenarios', description=__doc__.splitlines()[0])
    parser.add_argument('file', help='scenario YAML (see cfg/scenarios/)')
    args = parser.parse_args(argv)
    try:
        spec = read_yaml(args.file, 'scenario file', ScenarioFileError) or {}
        entries = spec.get('scenarios') or []
        if not entries:
            raise ScenarioFileError('%s lists no scenarios' % args.file)
        scenarios = [(e.get('name', 'scenario %d' % i), build(e, spec.get('defaults') or {}))
                     for i, e in enumerate(entries, 1)]
    except (ScenarioFileError, AttributeError, TypeError) as err:
        print('run_scenarios: %s' % err, file=sys.stderr)
        return 2
    print('| scenario | success | time to goal [s] | collisions | min clearance [m] | mean / max path error [m] '
          '| speed |')
    print('|---|---|---|---|---|---|---|')
    failures = 0
    for k, (name, scenario) in enumerate(scenarios, 1):
        t0 = time.perf_counter()
        run = run_scenario(scenario)
        wall = time.perf_counter() - t0
        mean, worst = run.path_tracking_error() if run.plan else (float('nan'), float('nan'))
        ok = run.success
        failures += not ok
        print('  [%d/%d] %s: %s (%.1f s simulated in %.1f s)' % (k, len(scenarios), name,
                                                                 'success' if ok else 'FAILED', run.t[-1], wall),
              file=sys.stderr, flush=True)
        print('| %s | %s | %.2f | %d | %.3f | %.3f / %.3f | %.0fx |' % (
            name, 'yes' if ok else 'NO' + (' (%s)' % run.failure if run.failure else ''), run.time_to_goal_s,
            run.collisions, run.min_clearance_m, mean, worst, run.t[-1] / wall), flush=True)
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
