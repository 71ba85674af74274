"""mocap_tf node: tf fixed frame -> base_link from a mocap PoseStamped (thesis section 3.2.1).

OptiTrack through vrpn_client_ros gives the rigid body's pose in the mocap
world, linked to ``map`` by an identity transform as in the thesis.  The
local costmap needs the laser pose from tf, so this node broadcasts it.

| parameter | default | meaning |
|---|---|---|
| ~frame_id | map | parent frame (the mocap world) |
| ~base_frame | base_link | child frame |

Topics: subscribes ``pose`` (PoseStamped); non-finite poses are dropped
with a throttled warning.
"""
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped

from omni_nav.ros import conversions as conv
from omni_nav.ros.params import run_node


class MocapTfNode:
    """Republishes each pose as a transform."""

    def __init__(self):
        self.frame_id = rospy.get_param('~frame_id', 'map')
        self.base_frame = rospy.get_param('~base_frame', 'base_link')
        self.tf = tf2_ros.TransformBroadcaster()
        rospy.Subscriber('pose', PoseStamped, self.on_pose, queue_size=10)

    def on_pose(self, msg):
        _, pose = conv.pose2d_from_msg(msg)
        if not pose.is_finite():
            rospy.logwarn_throttle(1.0, 'mocap_tf: non-finite pose dropped')
            return
        self.tf.sendTransform(conv.transform_msg(pose, self.frame_id, self.base_frame, msg.header.stamp))


def main():
    run_node('mocap_tf', MocapTfNode)
