"""Task files: a planning task in TOML (``load_task``, ``dump_task``, ``load_task_file``).

A task file holds one task and, optionally, how to optimise it. Units: metres, radians
(``*_deg`` keys take degrees), seconds; positions in the robot's base frame::

    [robot]
    model = "ur10"                 # ur3 ur5 ur10 ur3e ur5e ur10e ur16e, or instead:
    # urdf = "arm.urdf"            #   a URDF (path relative to this file) with the chain
    # base = "base_link"           #   from link `base` to link `tip`
    # tip = "tool0"
    initial_configuration = [2.02, -0.85, 1.62, 0.81, 1.57, 0.45]  # [rad]: picks the IK branch

    [[path.segments]]              # the segments, in order of travel
    type = "line"
    start = [0.45, -0.56, 0.10]    # required on the first segment only
    end = [0.60, -0.56, 0.10]
    rpy_deg = [180, 0, 0]          # tool orientation at the start (required on the first)

    [[path.segments]]              # starts at the previous end, with its end orientation
    type = "arc"                   # by centre, axis and angle:
    center = [0.60, -0.31, 0.10]   #   rotates the start about the line through `center`
    axis = [0, 0, 1]               #   along `axis` (right-handed; a negative angle turns
    angle_deg = 90                 #   the other way); `angle` [rad] or `angle_deg`
    end_rpy_deg = [180, 0, 45]     # orientation at the end (slerped along the segment)

    [[path.segments]]
    type = "arc"                   # or through a via point: the circle through start, via, end
    via = [0.75, -0.21, 0.10]      #   (here a half turn of radius 0.1 m back towards -x)
    end = [0.65, -0.31, 0.10]

    [timing]                       # the S-curve time scale that samples the path
    intervals = 100                # N (N + 1 waypoints)
    duration = 20.0                # T_uniform [s]
    accel_fraction = 0.25          # acceleration phase / duration
    jerk_fraction = 0.3333333333333333   # jerk phase / acceleration phase

    [limits]                       # one number, or one per joint
    vmax = 1.0                     # [rad/s]
    amax = [2, 2, 2, 3, 3, 3]      # [rad/s^2]
    # jmax = 20.0                  # [rad/s^3]; optional (default: no jerk limit)
    max_joint_step = 0.25          # [rad] between neighbouring waypoints (branch-jump guard)
    # joint_limits = "joint_limits.yaml"   # MoveIt's file (relative to this one); with it,
    # velocity_scaling = 0.5               # each joint's limit is vmax/amax/jmax above if given,
    # acceleration_scaling = 0.5           # else the file's, else the URDF's velocity; the
    #                                      # scaling factors (0, 1] multiply vmax and amax

    [objective]
    a = 0.9                        # fitness = a T + b J
    b = 0.1
    degree = 7                     # joint spline degree: 3, 5 or 7

    [optimizer]                    # timejerk.optimize's settings, used by `timejerk plan`
    method = "hpso"                # uniform, pso, hpso, or beyond the paper sqp, hpso+sqp
    seed = 0
    particles = 100
    iterations = 400
    threads = 2
    box_lo = 0.25                  # the dt search box, in uniform intervals T_uniform / N
    box_hi = 2.0
    # ... and any other SwarmOptions field: c1, c2, inertia, subgroups, initialization = "box"

Rules. ``[robot]`` and at least one ``[[path.segments]]`` are required; every other table and key
is optional with the defaults shown (those of ``timejerk.Task`` and ``timejerk.optimize``). A
segment's ``start`` defaults to the previous segment's end, its start orientation to the previous
end orientation, its end orientation to its start orientation (constant). An orientation is a
quaternion ``orientation = [x, y, z, w]`` (normalised), or roll-pitch-yaw ``rpy = [r, p, y]`` [rad]
or ``rpy_deg`` with R = Rz(yaw) Ry(pitch) Rx(roll) (fixed axes x, y, z: URDF's convention); the end
orientation likewise as ``end_orientation``, ``end_rpy`` or ``end_rpy_deg``. Junctions must be
continuous (position 1e-9 m, tangent 1 deg, orientation 1e-9 rad).

Errors. Every value is checked; a malformed file raises ``ValueError`` whose message names the
key (0-based indices, as in TOML arrays) and the value, e.g. ``limits.vmax[3] must be > 0, got
-1``, ``path.segments[2].via: the three points are collinear (...)`` or ``unknown key
`timing.duraton`; did you mean `timing.duration`?``. A path the robot cannot follow raises
``timejerk.UnreachableError`` naming the segment and the waypoint.

API: ``load_task_file(path) -> TaskFile`` (the Task, the ``[optimizer]`` settings and the robot
table), ``parse_task_file(text, base_dir)``, ``load_task(path) -> Task`` (``tj.load_task``),
``dump_task(task, ...) -> str`` (``tj.dump_task``; every number in shortest round-trip form,
so the file reads back to the same task; a URDF robot needs its ``[robot]`` table, which
``TaskFile.to_toml()`` supplies).

Modules: ``schema`` (the leaf: known keys, robot names, the number/vector/limit readers and the
mapping of the core's error fields to keys), ``path`` (the segments), ``reader`` (the tables, the
Task), ``writer`` (the text). Each imports only ``schema`` and the modules named before it here,
never the other way round.
"""

from __future__ import annotations

from timejerk.taskfile.reader import TaskFile, load_task, load_task_file, parse_task_file
from timejerk.taskfile.writer import dump_task

__all__ = ["TaskFile", "dump_task", "load_task", "load_task_file", "parse_task_file"]
