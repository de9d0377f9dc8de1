"""timejerk: time-jerk optimal trajectory planning for industrial robot arms.

The compiled core lives in the private extension ``timejerk._core``; this module re-exports
the public API. Units are SI throughout: metres, radians, seconds.

Subpackages and modules beside it: ``timejerk.taskfile`` (TOML task files), ``timejerk.io.export``
(CSV, JSON, URScript), ``timejerk.plots`` (matplotlib), ``timejerk.paper`` (the paper's
experiment: ``timejerk reproduce``), ``timejerk.testing`` (benchmark functions for the swarm).
"""

from timejerk._core import (
    Arc,
    ArgumentError,
    BoundaryHandling,
    ConstraintHandling,
    CrossoverWeights,
    Error,
    Evaluation,
    EvaluationBatch,
    InertiaSchedule,
    Initialization,
    JointSpline,
    JointType,
    Line,
    Method,
    ParticleSwarm,
    Path,
    PathDeviation,
    PlanOptions,
    Result,
    Robot,
    SCurve,
    SqpAlgorithm,
    SqpIteration,
    SqpOptions,
    SqpResult,
    SqpStatus,
    SwarmOptions,
    SwarmResult,
    SwarmStatus,
    Task,
    TimeJerkObjective,
    Trajectory,
    TrajectoryCheck,
    TrajectorySamples,
    UnreachableError,
    __version__,
    path_deviation,
    sqp_minimize,
)
from timejerk.io.export import (
    TrajectoryLimitError,
    export_csv,
    export_json,
    export_urscript,
    load_trajectory_json,
    read_trajectory_json,
)
from timejerk.pareto import ParetoPoint, pareto
from timejerk.planning import optimize
from timejerk.certify.controller import certify_controller as _certify_controller
from timejerk.retime import PositionLimitError, load_joint_path, retime
from timejerk.io.ros import export_bag, export_ros_yaml
from timejerk.taskfile import TaskFile, dump_task, load_task, load_task_file

# The task-file methods of Task live here, above the core: the core does not import Python.
Task.from_toml = staticmethod(load_task)
Task.from_toml.__doc__ = ("Task.from_toml(path) -> Task: the task of a TOML task file (format: "
                          "timejerk.taskfile); ValueError naming the key for a malformed file.")
Task.to_toml = dump_task
# What a controller executes from a checked trajectory (timejerk.certify.controller), likewise above it.
TrajectoryCheck.controller = property(
    lambda check: _certify_controller(check.trajectory),
    doc="What ros2_controllers' joint_trajectory_controller executes from the waypoints as knots "
        "(quintic): a timejerk.certify.controller.ControllerCertificate, computed on access.")

__all__ = [
    "Arc",
    "ArgumentError",
    "BoundaryHandling",
    "ConstraintHandling",
    "CrossoverWeights",
    "Error",
    "Evaluation",
    "EvaluationBatch",
    "export_bag",
    "export_csv",
    "export_json",
    "export_ros_yaml",
    "export_urscript",
    "InertiaSchedule",
    "Initialization",
    "JointSpline",
    "JointType",
    "Line",
    "load_joint_path",
    "load_task_file",
    "load_trajectory_json",
    "Method",
    "optimize",
    "path_deviation",
    "pareto",
    "ParetoPoint",
    "ParticleSwarm",
    "Path",
    "PathDeviation",
    "PlanOptions",
    "PositionLimitError",
    "read_trajectory_json",
    "Result",
    "retime",
    "Robot",
    "SCurve",
    "SqpAlgorithm",
    "SqpIteration",
    "SqpOptions",
    "SqpResult",
    "SqpStatus",
    "sqp_minimize",
    "SwarmOptions",
    "SwarmResult",
    "SwarmStatus",
    "Task",
    "TaskFile",
    "TimeJerkObjective",
    "Trajectory",
    "TrajectoryCheck",
    "TrajectoryLimitError",
    "TrajectorySamples",
    "UnreachableError",
    "__version__",
]
