"""Moving AI grid benchmark files (Sturtevant 2012): .map and .scen readers."""
from dataclasses import dataclass

import numpy as np

PASSABLE = set('.GS')


@dataclass(frozen=True)
class Scenario:
    """One .scen line: start and goal as (x = column, y = row from the top)."""

    bucket: int
    map_name: str
    start: tuple
    goal: tuple
    optimal_length: float
    decimals: int             # digits after the point of the printed optimal length

    def length_tolerance(self):
        """Half a unit of the printed precision, plus 1e-6 relative."""
        return 0.5 * 10.0 ** -self.decimals + 1e-6 * self.optimal_length


def read_map(path):
    """Boolean passable grid (rows from the top, as in the file)."""
    with open(path) as stream:
        lines = stream.read().splitlines()
    header = {}
    i = 0
    while lines[i].strip() != 'map':
        key, _, value = lines[i].partition(' ')
        header[key] = value.strip()
        i += 1
    height, width = int(header['height']), int(header['width'])
    rows = lines[i + 1:i + 1 + height]
    if len(rows) != height or any(len(r) < width for r in rows):
        raise ValueError('%s: expected %d rows of %d cells' % (path, height, width))
    return np.array([[ch in PASSABLE for ch in r[:width]] for r in rows], dtype=bool)


def read_scen(path):
    """All scenarios of a .scen file."""
    out = []
    with open(path) as stream:
        for line in stream:
            parts = line.rstrip('\n').split('\t')
            if len(parts) < 9 or parts[0].startswith('version'):
                continue
            text = parts[8].strip()
            decimals = len(text.partition('.')[2])
            out.append(Scenario(int(parts[0]), parts[1], (int(parts[4]), int(parts[5])),
                                (int(parts[6]), int(parts[7])), float(text), decimals))
    return out
