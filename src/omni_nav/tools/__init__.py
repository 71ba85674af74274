"""Command-line tools, reports and plots (no ROS in the analysis code)."""
