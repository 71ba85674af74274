"""The C++ GlobalPlanner and navfn timed in process on an omni_nav cost grid (issue 16).

``planner_timing`` (src/planner_timing, built where ros-planning/navigation's global_planner
and navfn are found) runs each planner's make_plan on a costmap_2d grid read from a file; this
module writes the grid, gives the planners a rosmaster of their own (they read their
parameters from it) and returns what they measured.
"""
import json
import os
import subprocess
import tempfile
import time

import numpy as np


def executable():
    """The planner_timing binary of this workspace, or None."""
    try:
        from catkin.find_in_workspaces import find_in_workspaces
    except ImportError:
        return None
    found = find_in_workspaces(['libexec'], project='omni_nav', path='planner_timing')
    return found[0] if found else None


def time_cpp_planners(costs, resolution, start, goal, repeats=5, port=11398):
    """make_plan of each C++ planner from cell ``start`` to ``goal`` (row, col) of ``costs``
    (costmap_2d values, row 0 at y = 0), ``repeats`` times.

    Returns [(label, median seconds, path length m)], or a string saying why they did not run.
    """
    binary = executable()
    if binary is None:
        return 'not built: global_planner and navfn were not found when omni_nav was built'
    import rosgraph
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port)
    master = subprocess.Popen(['rosmaster', '--core', '-p', str(port)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 30.0
        while not rosgraph.Master('/cpp_planners', master_uri=env['ROS_MASTER_URI']).is_online():
            if master.poll() is not None or time.monotonic() > deadline:
                return 'no rosmaster on port %d' % port
            time.sleep(0.1)
        with tempfile.NamedTemporaryFile(suffix='.costs') as grid:
            grid.write(np.ascontiguousarray(costs, dtype=np.uint8).tobytes())
            grid.flush()
            out = subprocess.run([binary, grid.name, str(costs.shape[0]), str(costs.shape[1]), repr(resolution),
                                  str(start[0]), str(start[1]), str(goal[0]), str(goal[1]), str(repeats)],
                                 env=env, capture_output=True, text=True, timeout=600)
    finally:
        master.terminate()
        master.wait(10)
    rows = [json.loads(line) for line in out.stdout.splitlines() if line.startswith('{')]
    if out.returncode != 0 or not rows:
        return 'planner_timing failed (exit %d): %s' % (out.returncode, out.stderr.strip()[-200:])
    return [(r['planner'], float(np.median(r['times_ms'])) / 1e3, float(r['length_m'])) for r in rows]
