#!/usr/bin/env python3
"""rostest: the thesis worlds with both robots in both move_base modes (issue 13's matrix), each
goal through the move_base action of its own sim.launch; the cases the other move_base rostests
drive (U-shape mecanum in both modes, S-shape omni in plugin mode) are left out here."""
import json
import os
import subprocess
import sys
import unittest

import rospkg
import rospy
import rostest

WORLDS = ('arena', 'single_obstacle', 'u_shape', 's_shape')
COVERED = {('move_base', 'u_shape', 'mecanum'), ('plugin', 'u_shape', 'mecanum'), ('plugin', 's_shape', 'omni')}
PORT = 11450


class MoveBaseWorlds(unittest.TestCase):
    def test_every_world_robot_and_mode(self):
        helper = os.path.join(rospkg.RosPack().get_path('omni_nav'), 'test', 'install', 'drive_goal.py')
        cases = [(m, w, r) for m in ('move_base', 'plugin') for w in WORLDS for r in ('omni', 'mecanum')
                 if (m, w, r) not in COVERED]
        for k, (mode, world, robot) in enumerate(cases):
            with self.subTest(mode=mode, world=world, robot=robot):
                out = subprocess.run([sys.executable, helper, mode, str(PORT + k), world, robot],
                                     capture_output=True, text=True, timeout=400)
                lines = out.stdout.strip().splitlines()
                self.assertTrue(lines, out.stderr[-800:])
                result = json.loads(lines[-1])
                self.assertEqual(result['state'], 3, result)           # SUCCEEDED
                self.assertFalse(result['collided'], result)
                self.assertNotIn('traceback', result)
                self.assertEqual(out.returncode, 0, result)


if __name__ == '__main__':
    rospy.init_node('test_move_base_worlds')
    rostest.rosrun('omni_nav', 'move_base_worlds', MoveBaseWorlds)
