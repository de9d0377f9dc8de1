"""Retime a 7-joint Panda joint path and export it for ros2_control, without ROS.

    python examples/retime_panda.py [OUT_DIR]

Needs the `example-robot-data` package (a test extra) for the Panda's URDF. Writes OUT_DIR
(default results/retime_panda/): the path as CSV, the retimed trajectory as a JointTrajectory
YAML and an MCAP rosbag2, and prints the certificates: our limits over continuous time, the
position range, and what joint_trajectory_controller executes from the exported knots. An
existing bag folder is kept (bags are never overwritten).
"""

import importlib.metadata
import pathlib
import sys

import numpy as np

import timejerk as tj
from timejerk.certify import controller

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "results/retime_panda")
out.mkdir(parents=True, exist_ok=True)
urdf = importlib.metadata.distribution("example-robot-data").locate_file(
    "cmeel.prefix/share/example-robot-data/robots/panda_description/urdf/panda.urdf")
panda = tj.Robot.from_urdf(str(urdf), "panda_link0", "panda_link8")

# a reach-and-turn motion from the home pose, 80 waypoints (what a planner would hand over)
home = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
s = np.linspace(0.0, 1.0, 80)[:, None]
q = home + np.array([1.2, 0.5, 0.8, 0.7, 1.0, 0.6, 1.5]) * np.sin(np.pi * s) * (
    0.8 * np.sin(2 * np.pi * s + np.arange(7) * 0.7) + 0.2)
np.savetxt(out / "path.csv", q, delimiter=",", header=",".join(panda.joint_names), comments="")

path = tj.load_joint_path(out / "path.csv")  # named columns, matched to the robot's joints
result = tj.retime(path, panda, amax=[15, 7.5, 10, 12.5, 15, 20, 20],
                   jmax=[7500, 3750, 5000, 6250, 7500, 10000, 10000], a=1.0, b=0.0)
lowest, highest = controller.position_range(result)
print(f"retimed {len(q)} waypoints: T = {result.total_time:.4f} s, feasible {result.feasible} "
      f"({result.method.name})")
print("certified position range [rad]:",
      ", ".join(f"[{lo:.3f}, {hi:.3f}]" for lo, hi in zip(lowest, highest)))
yaml_report = tj.export_ros_yaml(result, out / "trajectory.yaml")
bag = out / "trajectory_bag"
if not bag.exists():
    tj.export_bag(result, bag, storage="mcap")
print(yaml_report.controller.summary())
print(f"wrote {out}/path.csv, trajectory.yaml and trajectory_bag/")
