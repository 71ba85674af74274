"""Bresenham lines for many rays at once (thesis section 6.3.1, Fig. 6.10).

Along the driving axis (the larger of |dx|, |dy|) the coordinate steps by
one cell; the passive coordinate is the driving-axis fraction rounded,
which is what Bresenham's error-bound recursion produces for integer end
points.  All rays are returned as one padded (n_rays, max_len) table with a
validity mask, so costs along every ray are one numpy gather.
"""
import numpy as np


def _round_half_away(values):
    return np.sign(values) * np.floor(np.abs(values) + 0.5)


def bresenham_rays(c0, r0, c1, r1):
    """Cells of the lines from (c0, r0) to each (c1[i], r1[i]).

    Returns (cols, rows, valid): int arrays of shape (n, m) and a bool mask;
    row i holds the cells of line i from its start to its end inclusive.
    """
    c1 = np.atleast_1d(np.asarray(c1, dtype=np.int64))
    r1 = np.atleast_1d(np.asarray(r1, dtype=np.int64))
    dc, dr = c1 - int(c0), r1 - int(r0)
    n = np.maximum(np.abs(dc), np.abs(dr))
    m = int(n.max()) + 1 if n.size else 1
    i = np.arange(m)[None, :]
    safe = np.maximum(n, 1)[:, None]
    frac_c = dc[:, None] * i / safe
    frac_r = dr[:, None] * i / safe
    cols = int(c0) + _round_half_away(frac_c).astype(np.int64)
    rows = int(r0) + _round_half_away(frac_r).astype(np.int64)
    valid = i <= n[:, None]
    return cols, rows, valid


def bresenham_line(c0, r0, c1, r1):
    """One line as a list of (col, row), in integer arithmetic (the scalar reference)."""
    dc, dr = c1 - c0, r1 - r0
    n = max(abs(dc), abs(dr))
    if n == 0:
        return [(c0, r0)]

    def rounded(num):  # round(num / n) with halves away from zero, integers only
        q = (2 * abs(num) + n) // (2 * n)
        return q if num >= 0 else -q

    return [(c0 + rounded(i * dc), r0 + rounded(i * dr)) for i in range(n + 1)]
