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
    sqp_minimize,
)
from timejerk.errors import ControllerLimitError, PositionLimitError, TrajectoryLimitError
from timejerk.io.export import (
    export_csv,
    export_json,
    export_urscript,
    load_trajectory_json,
    read_trajectory_json,
)
from timejerk.pareto import ParetoPoint, pareto
from timejerk.planning import optimize
from timejerk.certify.controller import certify_controller
from timejerk.retime import load_joint_path, retime
from timejerk.io.ros import export_bag, export_ros_yaml
from timejerk.taskfile import TaskFile, dump_task, load_task, load_task_file

__all__ = [
    "Arc",
    "ArgumentError",
    "BoundaryHandling",
    "certify_controller",
    "ControllerLimitError",
    "ConstraintHandling",
    "CrossoverWeights",
    "dump_task",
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
    "load_task",
    "load_task_file",
    "load_trajectory_json",
    "Method",
    "optimize",
    "pareto",
    "ParetoPoint",
    "ParticleSwarm",
    "Path",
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
