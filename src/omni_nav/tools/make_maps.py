"""Write the arena map and the obstacle worlds of ``maps/`` (run once, committed).

The arena is like the thesis's lab: the experiments span x -2.5...3.1 m and
y -2.7...0.3 m, so the walls stand at x -3.5 / 4.5 and y -3.5 / 1.5.  The
worlds put the obstacle set-ups of thesis Fig. 6.14 in it, unmapped.
python3 -m omni_nav.tools.make_maps maps/
"""
import os
import sys

import numpy as np

RESOLUTION = 0.05
ARENA = (-3.5, 4.5, -3.5, 1.5)   # x_min, x_max, y_min, y_max [m]
WALL_M = 0.1

WORLDS = {
    'arena': ('The empty arena.', [], (0.8512, -2.5971, -1.5089), (3.1, 0.1, 0.9389)),
    'single_obstacle': (
        'Fig. 6.14a: one obstacle across the straight line from start to goal.',
        [{'type': 'rectangle', 'center': [0.4, -1.2], 'size': [0.5, 0.8]}],
        (-2.0, -1.2, 0.0), (2.8, -1.2, 0.0)),
    'u_shape': (
        'Fig. 6.14b: the robot starts inside a U that opens away from the goal.',
        [{'type': 'rectangle', 'center': [0.45, -1.2], 'size': [0.1, 1.6]},
         {'type': 'rectangle', 'center': [-0.3, -1.95], 'size': [1.6, 0.1]},
         {'type': 'rectangle', 'center': [-0.3, -0.45], 'size': [1.6, 0.1]}],
        (-0.5, -1.2, 0.0), (2.8, -1.2, 0.0)),
    's_shape': (
        'Fig. 6.14c: two staggered walls the robot weaves through.',
        [{'type': 'rectangle', 'center': [-0.6, -1.9], 'size': [0.1, 3.0]},
         {'type': 'rectangle', 'center': [1.4, -0.1], 'size': [0.1, 3.0]}],
        (-2.2, -2.0, 0.0), (3.2, -0.5, 0.0)),
}


# Mapped walls of the path-following course: the S-shape, known in advance.
COURSE_WALLS = [((-0.6, -1.9), (0.1, 3.0)), ((1.4, -0.1), (0.1, 3.0))]


def arena_image(walls=()):
    """PGM pixels (row 0 at the top): 254 free, 0 wall; ``walls`` as ((cx, cy), (w, h)) rectangles."""
    x0, x1, y0, y1 = ARENA
    w, h = int(round((x1 - x0) / RESOLUTION)), int(round((y1 - y0) / RESOLUTION))
    img = np.full((h, w), 254, dtype=np.uint8)
    t = int(round(WALL_M / RESOLUTION))
    img[:t, :] = img[-t:, :] = 0
    img[:, :t] = img[:, -t:] = 0
    for (cx, cy), (ww, hh) in walls:
        c0, c1 = int(round((cx - ww / 2 - x0) / RESOLUTION)), int(round((cx + ww / 2 - x0) / RESOLUTION))
        r0, r1 = int(round((y1 - cy - hh / 2) / RESOLUTION)), int(round((y1 - cy + hh / 2) / RESOLUTION))
        img[max(r0, 0):r1, max(c0, 0):c1] = 0
    return img


def write_pgm(path, img):
    with open(path, 'wb') as out:
        out.write(b'P5\n# omni_nav arena\n%d %d\n255\n' % (img.shape[1], img.shape[0]))
        out.write(img.tobytes())


def write_map(folder, name, walls=()):
    write_pgm(os.path.join(folder, name + '.pgm'), arena_image(walls))
    with open(os.path.join(folder, name + '.yaml'), 'w') as out:
        out.write('image: %s.pgm\nresolution: %.3f\norigin: [%.1f, %.1f, 0.0]\n'
                  'negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n'
                  % (name, RESOLUTION, ARENA[0], ARENA[2]))


def main(folder):
    os.makedirs(folder, exist_ok=True)
    write_map(folder, 'arena')
    write_map(folder, 'course', COURSE_WALLS)
    with open(os.path.join(folder, 'world_course.yaml'), 'w') as out:
        out.write('# The S-shape walls in the map: a path-following course with bends (Figs. 6.5, 6.16).\n'
                  'map: course.yaml\nstart: [-2.2, -2.0, 0.0]\ngoal: [3.2, -0.5, 0.0]\nobstacles: []\n')
    for name, (doc, obstacles, start, goal) in WORLDS.items():
        lines = ['# %s' % doc, 'map: arena.yaml', 'start: %s' % list(start), 'goal: %s' % list(goal),
                 'obstacles:' + ('' if obstacles else ' []')]
        lines += ['  - %s' % _flow(o) for o in obstacles]
        with open(os.path.join(folder, 'world_%s.yaml' % name), 'w') as out:
            out.write('\n'.join(lines) + '\n')


def _flow(obstacle):
    parts = ['%s: %s' % (k, v if not isinstance(v, str) else v) for k, v in obstacle.items()]
    return '{' + ', '.join(parts) + '}'


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else 'maps')
