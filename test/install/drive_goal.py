"""Helper of test_install_space.py: sim.launch (``planner`` argv[1]) on its own master (port argv[2]),
one goal round the single obstacle; exit 0 when it succeeds and no node printed a traceback."""
import os
import subprocess
import sys
import time


def main(planner, port):
    os.environ['ROS_MASTER_URI'] = 'http://localhost:%s' % port
    launch = subprocess.Popen(['roslaunch', '-p', port, 'omni_nav', 'sim.launch', 'world:=single_obstacle',
                               'planner:=%s' % planner], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        time.sleep(3.0)
        import actionlib
        import rospy
        from actionlib_msgs.msg import GoalStatus
        from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

        from omni_nav.ros import conversions as conv
        from omni_nav.ros.waiting import wait_for_clock
        rospy.init_node('install_space_test', disable_signals=True)
        if not wait_for_clock(60.0):
            return 'no /clock from the installed simulator'
        client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        if not client.wait_for_server(rospy.Duration(60.0)):
            return 'no move_base action server'
        client.send_goal(MoveBaseGoal(target_pose=conv.pose_stamped((2.8, -1.2, 0.0), 'map', rospy.Time.now())))
        if not client.wait_for_result(rospy.Duration(90.0)):
            return 'no result'
        if client.get_state() != GoalStatus.SUCCEEDED:
            return 'goal ended %d: %s' % (client.get_state(), client.get_goal_status_text())
    finally:
        launch.terminate()
        _, err = launch.communicate(timeout=30)
    err = err.decode(errors='replace')
    return err[-2000:] if 'Traceback' in err else ''


if __name__ == '__main__':
    why = main(sys.argv[1], sys.argv[2])
    print(why or 'ok')
    sys.exit(1 if why else 0)
