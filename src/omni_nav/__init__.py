"""omni_nav: navigation for 4-wheel omnidirectional platforms.

Layers: ``core`` (pure algorithms), ``sim`` (pure simulation), ``vesc``
(VESC protocol, transport, emulator) never import ROS; ``ros`` holds the
rospy nodes that wrap them.
"""
