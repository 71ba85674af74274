"""Waiting on conditions in ROS time (sim time or wall time alike)."""
import math
import time

import rospy


def wait_until(condition, timeout_s, poll_s=0.005):
    """Wait (ROS time) until ``condition()`` is true; return whether it became true."""
    deadline = rospy.get_time() + timeout_s
    while not rospy.is_shutdown():
        if condition():
            return True
        if rospy.get_time() > deadline:
            return False
        rospy.sleep(poll_s)
    return False


def wait_for_clock(timeout_s=20.0):
    """With /use_sim_time, wait until the simulator has published /clock."""
    end = time.monotonic() + timeout_s
    while rospy.get_time() == 0.0 and time.monotonic() < end:
        time.sleep(0.01)
    return rospy.get_time() > 0.0


def sleep_to_multiple(period_s):
    """Sleep (ROS time) to the next multiple of ``period_s``: a loop that calls this ticks at
    k * period, in phase with the simulator's and the headless runner's clocks."""
    now = rospy.get_time()
    rospy.sleep((math.floor(now / period_s + 1e-9) + 1) * period_s - now)
