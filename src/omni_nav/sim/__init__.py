"""Pure simulation: plant, worlds, lidar, headless scenario runner (no ROS)."""
