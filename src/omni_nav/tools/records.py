"""Read recorded runs (rosbag or CSV) into time series for the analysis tools.

CSV columns: ``t`` and any of ``x, y, theta`` (pose), ``vx, vy, wz`` (body
command), ``sx, sy, stheta`` (set-point); empty cells mean "no sample".
Bags: topics given by name; a pose topic may carry PoseStamped or
nav_msgs/Odometry, the command topic geometry_msgs/Twist, the set-point
topic PoseStamped.
"""
import csv
import math
import os
from dataclasses import dataclass, field

import numpy as np

from omni_nav.core.geometry import yaw_from_quaternion


class RecordError(ValueError):
    """A record lacks what a tool needs; the message says what."""


@dataclass
class Record:
    """Time series of one run (each array may be empty)."""

    t_pose: np.ndarray = field(default_factory=lambda: np.zeros(0))
    pose: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    t_cmd: np.ndarray = field(default_factory=lambda: np.zeros(0))
    cmd: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    t_setpoint: np.ndarray = field(default_factory=lambda: np.zeros(0))
    setpoint: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))

    def require(self, *what):
        for name in what:
            if getattr(self, 't_' + name).size == 0:
                raise RecordError('the record holds no %s samples' % name)
        return self


def _pose_of(msg):
    pose = msg.pose.pose if hasattr(msg.pose, 'pose') else msg.pose
    q = pose.orientation
    return (pose.position.x, pose.position.y, yaw_from_quaternion(q.x, q.y, q.z, q.w))


def read_bag(path, pose_topic='/pose', cmd_topic='/cmd_vel', setpoint_topic='/setpoint'):
    """A rosbag -> Record, using header stamps where messages have them."""
    import rosbag
    try:
        bag = rosbag.Bag(path)
    except (OSError, rosbag.ROSBagException) as err:
        raise RecordError('cannot open bag %s: %s' % (path, err)) from None
    with bag:
        topics = bag.get_type_and_topic_info().topics
        missing = [t for t in (pose_topic, cmd_topic) if t and t not in topics]
        if missing and not (setpoint_topic in topics and pose_topic in topics):
            raise RecordError('bag %s lacks topic(s) %s; it has: %s'
                              % (path, ', '.join(missing), ', '.join(sorted(topics)) or 'none'))
        series = {pose_topic: ([], []), cmd_topic: ([], []), setpoint_topic: ([], [])}
        for topic, msg, stamp in bag.read_messages(topics=[t for t in series if t in topics]):
            t = msg.header.stamp.to_sec() if hasattr(msg, 'header') and msg.header.stamp.to_sec() > 0 \
                else stamp.to_sec()
            if topic == cmd_topic:
                twist = msg.twist if hasattr(msg, 'twist') else msg       # Twist or TwistStamped
                value = (twist.linear.x, twist.linear.y, twist.angular.z)
            else:
                value = _pose_of(msg)
            series[topic][0].append(t)
            series[topic][1].append(value)
    rec = Record()
    rec.t_pose, rec.pose = _sorted(*series[pose_topic])
    rec.t_cmd, rec.cmd = _sorted(*series[cmd_topic])
    rec.t_setpoint, rec.setpoint = _sorted(*series[setpoint_topic])
    return rec


def _sorted(t, values):
    order = np.argsort(t, kind='stable')
    return np.asarray(t, dtype=float)[order], np.asarray(values, dtype=float).reshape(-1, 3)[order]


def read_csv(path):
    """A CSV -> Record."""
    try:
        with open(path, newline='') as stream:
            rows = list(csv.DictReader(stream))
    except OSError as err:
        raise RecordError('cannot read %s: %s' % (path, err.strerror)) from None
    if not rows or 't' not in rows[0]:
        raise RecordError('%s needs a header with a t column' % path)
    rec = Record()
    for prefix, cols in (('pose', ('x', 'y', 'theta')), ('cmd', ('vx', 'vy', 'wz')),
                         ('setpoint', ('sx', 'sy', 'stheta'))):
        if not all(c in rows[0] for c in cols):
            continue
        t, v = [], []
        for row in rows:
            cells = [row[c] for c in cols]
            if all(cell not in ('', None) for cell in cells):
                t.append(float(row['t']))
                v.append([float(c) for c in cells])
        setattr(rec, 't_' + prefix, np.asarray(t, dtype=float))
        setattr(rec, prefix, np.asarray(v, dtype=float).reshape(-1, 3))
    return rec


def read_record(path, **topics):
    """Dispatch on the extension: .bag or .csv."""
    if not os.path.exists(path):
        raise RecordError('%s does not exist' % path)
    if path.endswith('.bag'):
        return read_bag(path, **topics)
    if path.endswith('.csv'):
        return read_csv(path)
    raise RecordError('%s: expected a .bag or .csv file' % path)


def write_csv(path, t, pose=None, cmd=None, setpoint=None):
    """Write aligned samples as the CSV read_csv understands."""
    cols = ['t']
    for arr, names in ((pose, ['x', 'y', 'theta']), (cmd, ['vx', 'vy', 'wz']),
                       (setpoint, ['sx', 'sy', 'stheta'])):
        cols += names if arr is not None else []
    with open(path, 'w', newline='') as out:
        writer = csv.writer(out)
        writer.writerow(cols)
        for i, ti in enumerate(t):
            row = [repr(float(ti))]
            for arr in (pose, cmd, setpoint):
                if arr is not None:
                    row += [repr(float(v)) if math.isfinite(v) else '' for v in arr[i]]
            writer.writerow(row)
