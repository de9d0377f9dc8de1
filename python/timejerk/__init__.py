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
    Dynamics,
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
    Payload,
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
from timejerk.errors import (BoundaryStateError, ControllerLimitError, PositionLimitError,
                             TrajectoryLimitError)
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
from timejerk.io.replacement import export_replacement_yaml
from timejerk.certify.replacement import certify_replacement
from timejerk.splice import JoinedTrajectory, chain, splice
from timejerk.taskfile import TaskFile, dump_task, load_task, load_task_file

__all__ = [
    "Arc",
    "ArgumentError",
    "BoundaryHandling",
    "BoundaryStateError",
    "certify_replacement",
    "chain",
    "certify_controller",
    "ControllerLimitError",
    "ConstraintHandling",
    "CrossoverWeights",
    "dump_task",
    "Dynamics",
    "Error",
    "Evaluation",
    "EvaluationBatch",
    "export_bag",
    "export_csv",
    "export_json",
    "export_replacement_yaml",
    "export_ros_yaml",
    "export_urscript",
    "InertiaSchedule",
    "JoinedTrajectory",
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
    "path_deviation",
    "pareto",
    "ParetoPoint",
    "ParticleSwarm",
    "Path",
    "Payload",
    "PathDeviation",
    "PlanOptions",
    "PositionLimitError",
    "read_trajectory_json",
    "Result",
    "retime",
    "Robot",
    "SCurve",
    "splice",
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
