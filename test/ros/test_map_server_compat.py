#!/usr/bin/env python3
"""rostest: omni_nav's map_server and the real one (ros-noetic-navigation) publish identical
OccupancyGrids for every map in maps/ and for generated maps that cover every grey level in each
mode (trinary, scale, raw), negated or not, with an origin yaw."""
import glob
import os
import subprocess
import tempfile
import unittest

import numpy as np
import rospkg
import rospy
import rostest
from nav_msgs.msg import OccupancyGrid

from omni_nav.ros.waiting import wait_until

MAPS = os.path.join(rospkg.RosPack().get_path('omni_nav'), 'maps')


def write_pgm(path, image):
    with open(path, 'wb') as f:
        f.write(b'P5\n%d %d\n255\n' % (image.shape[1], image.shape[0]))
        f.write(image.astype(np.uint8).tobytes())


def generated_maps(folder):
    """A 16 x 18 image of every grey level 0 ... 255 (and a few repeats), one YAML per variant."""
    image = np.concatenate([np.arange(256), np.arange(0, 256, 8)]).reshape(18, 16)
    write_pgm(os.path.join(folder, 'levels.pgm'), image)
    for mode in ('trinary', 'scale', 'raw'):
        for negate in (0, 1):
            path = os.path.join(folder, 'levels_%s_%d.yaml' % (mode, negate))
            with open(path, 'w') as f:
                f.write('image: levels.pgm\nresolution: 0.1\norigin: [-1.25, 0.5, 0.3]\n'
                        'negate: %d\noccupied_thresh: 0.6\nfree_thresh: 0.25\nmode: %s\n' % (negate, mode))
            yield path


class MapServerCompat(unittest.TestCase):
    def grid_of(self, cmd, ns):
        grids = []
        sub = rospy.Subscriber('/%s/map' % ns, OccupancyGrid, grids.append)
        proc = subprocess.Popen(cmd + ['map:=/%s/map' % ns, 'map_metadata:=/%s/map_metadata' % ns,
                                       'static_map:=/%s/static_map' % ns, '__name:=%s_map_server' % ns],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        try:
            got = wait_until(lambda: grids, 30.0)
        finally:
            proc.terminate()
            _, err = proc.communicate(timeout=20)
            sub.unregister()
        self.assertTrue(got, '%s published no map: %s' % (' '.join(cmd), err.decode()[-500:]))
        return grids[0]

    def test_identical_grids(self):
        with tempfile.TemporaryDirectory() as folder:
            files = sorted(glob.glob(os.path.join(MAPS, '*.yaml')))
            files = [f for f in files if not os.path.basename(f).startswith('world_')]
            files += list(generated_maps(folder))
            for path in files:
                with self.subTest(map=os.path.basename(path)):
                    real = self.grid_of(['rosrun', 'map_server', 'map_server', path], 'real')
                    ours = self.grid_of(['rosrun', 'omni_nav', 'map_server', path], 'ours')
                    self.assertEqual(ours.header.frame_id, real.header.frame_id)
                    for field in ('resolution', 'width', 'height'):
                        self.assertAlmostEqual(getattr(ours.info, field), getattr(real.info, field), places=6)
                    for a, b in ((ours.info.origin.position, real.info.origin.position),
                                 (ours.info.origin.orientation, real.info.origin.orientation)):
                        for axis in ('x', 'y', 'z') + (('w',) if hasattr(a, 'w') else ()):
                            self.assertAlmostEqual(getattr(a, axis), getattr(b, axis), places=6)
                    diff = np.nonzero(np.asarray(ours.data) != np.asarray(real.data))[0]
                    self.assertEqual(diff.size, 0, 'cells differ at %s: ours %s, real %s' % (
                        diff[:8].tolist(), np.asarray(ours.data)[diff[:8]].tolist(),
                        np.asarray(real.data)[diff[:8]].tolist()))


if __name__ == '__main__':
    rospy.init_node('test_map_server_compat')
    rostest.rosrun('omni_nav', 'map_server_compat', MapServerCompat)
