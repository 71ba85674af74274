"""Compiled (numba) A* / Dijkstra on an 8-connected grid without corner cutting.

Step cost: step length (1 or sqrt 2 cells) times the cell multiplier of the
cell entered; a multiplier < 0 marks a cell impassable.  A diagonal step is
allowed only when both side cells are passable (no corner cutting), which
is the Moving AI convention.  The heuristic is the octile distance times
the smallest multiplier, so A* stays optimal.
"""
import math

import numba
import numpy as np

SQRT2 = math.sqrt(2.0)
_DR = np.array([1, -1, 0, 0, 1, 1, -1, -1], dtype=np.int64)
_DC = np.array([0, 0, 1, -1, 1, -1, 1, -1], dtype=np.int64)


@numba.njit(cache=True)
def _heap_push(keys, vals, size, key, val):
    i = size
    keys[i] = key
    vals[i] = val
    while i > 0:
        parent = (i - 1) >> 1
        if keys[parent] <= keys[i]:
            break
        keys[parent], keys[i] = keys[i], keys[parent]
        vals[parent], vals[i] = vals[i], vals[parent]
        i = parent
    return size + 1


@numba.njit(cache=True)
def _heap_pop(keys, vals, size):
    key, val = keys[0], vals[0]
    size -= 1
    keys[0], vals[0] = keys[size], vals[size]
    i = 0
    while True:
        left = 2 * i + 1
        if left >= size:
            break
        child = left
        if left + 1 < size and keys[left + 1] < keys[left]:
            child = left + 1
        if keys[i] <= keys[child]:
            break
        keys[child], keys[i] = keys[i], keys[child]
        vals[child], vals[i] = vals[i], vals[child]
        i = child
    return key, val, size


@numba.njit(cache=True)
def _search(mult, start, goal, heuristic_weight, dr, dc):
    rows, cols = mult.shape
    n = rows * cols
    flat = mult.ravel()
    g = np.full(n, np.inf)
    parent = np.full(n, -1, dtype=np.int64)
    closed = np.zeros(n, dtype=np.bool_)
    keys = np.empty(max(1024, n // 4), dtype=np.float64)
    vals = np.empty(keys.size, dtype=np.int64)
    gr, gc = goal // cols, goal % cols
    g[start] = 0.0
    size = _heap_push(keys, vals, 0, 0.0, start)
    expanded = 0
    while size > 0:
        _, cur, size = _heap_pop(keys, vals, size)
        if closed[cur]:
            continue
        closed[cur] = True
        expanded += 1
        if cur == goal:
            break
        r, c = cur // cols, cur % cols
        for k in range(8):
            nr, nc = r + dr[k], c + dc[k]
            if nr < 0 or nr >= rows or nc < 0 or nc >= cols:
                continue
            nxt = nr * cols + nc
            m = flat[nxt]
            if m < 0 or closed[nxt]:
                continue
            if k >= 4:
                if flat[r * cols + nc] < 0 or flat[nr * cols + c] < 0:
                    continue
                step = 1.4142135623730951 * m
            else:
                step = m
            cand = g[cur] + step
            if cand < g[nxt]:
                g[nxt] = cand
                parent[nxt] = cur
                h = 0.0
                if heuristic_weight > 0.0:
                    ar, ac = abs(nr - gr), abs(nc - gc)
                    h = heuristic_weight * (max(ar, ac) + 0.41421356237309515 * min(ar, ac))
                if size >= keys.size:
                    keys = np.concatenate((keys, np.empty(keys.size, dtype=np.float64)))
                    vals = np.concatenate((vals, np.empty(vals.size, dtype=np.int64)))
                size = _heap_push(keys, vals, size, cand + h, nxt)
    return g[goal], parent, expanded


def search(multiplier, start, goal, use_astar=True):
    """Cheapest path between cells ``start`` and ``goal`` (row, col).

    Returns (cost, list of (row, col) from start to goal, cells expanded);
    cost is inf and the list empty when the goal cannot be reached.
    """
    mult = np.ascontiguousarray(multiplier, dtype=np.float64)
    cols = mult.shape[1]
    s = int(start[0]) * cols + int(start[1])
    t = int(goal[0]) * cols + int(goal[1])
    passable = mult[mult >= 0]
    weight = float(passable.min()) if use_astar and passable.size else 0.0
    cost, parent, expanded = _search(mult, s, t, weight, _DR, _DC)
    if not math.isfinite(cost):
        return math.inf, [], int(expanded)
    cells = [t]
    while cells[-1] != s:
        cells.append(int(parent[cells[-1]]))
    cells.reverse()
    return float(cost), [(c // cols, c % cols) for c in cells], int(expanded)
