"""VESC protocol codec, serial transport and emulator (no ROS)."""
