"""Pure algorithms: stdlib, numpy and scipy only (no rospy, no messages)."""
