"""Reading and writing: atomic file sets, joint paths, ROS 2 messages and bags, exports."""
