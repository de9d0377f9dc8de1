"""
timejerk's C++ core: kinematics, path, S-curve, splines and their certified bounds, objective, PSO/HPSO, the SQP planner and the trajectory check.
"""
from __future__ import annotations
import collections.abc
import enum
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['Arc', 'ArgumentError', 'BenchmarkFunction', 'BenchmarkFunctionKind', 'BoundaryHandling', 'BoundaryStateError', 'CERTIFIED_RELATIVE_TOLERANCE', 'CORNER_ROUNDS', 'CartesianDeviation', 'ConstraintHandling', 'CrossoverWeights', 'DEFAULT_PATH_TOLERANCE', 'DUPLICATE_TOLERANCE', 'Dynamics', 'END_STEP_TOLERANCE', 'Error', 'Evaluation', 'EvaluationBatch', 'FreeMotion', 'FreeMotionOptions', 'InertiaSchedule', 'Initialization', 'JOINT_PATH_MAX_JOINT_STEP', 'JointSpline', 'JointType', 'KNOTS_PER_STRETCH', 'LAGRANGIAN_BESIDE_INTERVALS', 'LAGRANGIAN_MIN_INTERVALS', 'LAGRANGIAN_TIME_ALONE_INTERVALS', 'Line', 'Method', 'PATH_TOLERANCE_ROUNDING', 'PROCESS_RIPPLE', 'ParticleSwarm', 'Path', 'PathDeviation', 'Payload', 'PlanOptions', 'ProcessCertificate', 'ProcessSpeedError', 'REST_LAYOUT_CORNERS', 'Result', 'Robot', 'SCurve', 'SqpAlgorithm', 'SqpIteration', 'SqpOptions', 'SqpResult', 'SqpStatus', 'SwarmOptions', 'SwarmResult', 'SwarmStatus', 'Task', 'TimeJerkObjective', 'ToolAccelerationBound', 'ToolSpeedBound', 'ToolSpeedRange', 'Trajectory', 'TrajectoryCheck', 'TrajectorySamples', 'UnreachableError', 'bernstein_value', 'cartesian_deviation', 'certified_max_abs', 'certified_range', 'distinct_waypoints', 'free_motion', 'hermite_bernstein', 'line_limits', 'optimal_duration', 'optimize', 'path_deviation', 'reach_bounds', 'rest_layout', 'sqp_minimize', 'straight_stretches', 'stretch_layout', 'time_optimal_duration', 'tool_acceleration', 'tool_acceleration_bound', 'tool_speed_bound', 'tool_speed_range']
class Error(RuntimeError):
    """
    Base class of timejerk's errors: a well-formed but impossible request.
    """
class UnreachableError(Error):
    """
    A pose or path point the robot cannot reach (or not without a branch jump).
    
    Attributes (0-based, None when not known): waypoint, joint, segment (the path segment holding the waypoint).
    """
    joint = None
    segment = None
    waypoint = None
class ProcessSpeedError(Error):
    """
    A process speed (Line/Arc speed=) the joint limits cannot hold on its segment, or one that would start or end the path at speed from rest (add a lead-in / lead-out segment).
    
    Attributes: segment (0-based), arc_length (of the first failing point along the path [m]), joint (0-based, None for a rest start).
    """
    arc_length = None
    joint = None
    segment = None
class ArgumentError(ValueError):
    """
    Malformed input: a ValueError whose parts are kept.
    
    Attributes: argument (its name, e.g. 'vmax', 'start', 'particles'), element ('' or the index, e.g. '[3]'), reason (e.g. 'must be > 0, got -1'), segment (the 0-based path segment it concerns, or None). str(error) reads '<argument><element> <reason>', after a context such as 'Line: ' or 'SwarmOptions.'.
    """
    argument: typing.ClassVar[str] = ''
    element: typing.ClassVar[str] = ''
    reason: typing.ClassVar[str] = ''
    segment = None
class BoundaryStateError(Error):
    """
    A start or end state that no trajectory within the limits can take: already beyond a
        limit, one from which the planner found no trajectory within the limits that follows the
        path (e.g. too fast to stop before a reversal), or one that moves the tool across a
        Cartesian path or accelerates it off it. Nothing was written. Fields: end ("start" or
        "end"), joint (0-based, -1: the tool's motion over all joints), quantity ("velocity",
        "acceleration", "jerk", "torque", "path deviation" [m/s across a Cartesian path or rad across
        a joint path], "path deviation acceleration" [m: the least deviation from a Cartesian
        path that any motion within the limits incurs from the state's acceleration across it;
        limit: the tolerance], "orientation deviation" [rad/s]), value and limit in its unit, excess =
        |value| - limit (> 0).
    """
    def __init__(self, message, end, joint, quantity, value, limit):
        ...
class JointType(enum.Enum):
    """
    Kind of a movable joint (continuous = revolute without limits).
    """
    continuous: typing.ClassVar[JointType]
    prismatic: typing.ClassVar[JointType]
    revolute: typing.ClassVar[JointType]
    @classmethod
    def __new__(cls, value):
        ...
class Robot:
    """
    A serial arm's kinematics and joint limits.
    
    Built-in Universal Robots arms (``Robot.ur10()`` etc.) use UR's published DH parameters with
    closed-form forward kinematics, Jacobian and all analytic IK solutions; ``Robot.from_urdf``
    reads a chain from a URDF and solves IK numerically from a seed (Orocos KDL).
    
    Units: joint values [rad] (prismatic joints [m]), positions [m]. Poses are (4, 4) homogeneous
    transforms of the flange in the base frame (UR: DH frames 0 and 6, i.e. ROS ur_description's
    ``base`` and ``tool0``).
    
    Thread-safety: methods of a built-in arm may run concurrently; a URDF robot serialises calls on
    an internal lock, so give each thread its own ``copy.copy(robot)`` for parallel speed.
    """
    @staticmethod
    def builtin_names() -> list[str]:
        """
        The names of the built-in arms (list of str): ur3 ... ur16e.
        """
    @staticmethod
    def from_urdf(source: str | os.PathLike[str], base: str, tip: str) -> Robot:
        """
        The chain from link ``base`` to link ``tip`` of a URDF.
        
        ``source`` is a file path, or the XML text itself when it starts with '<'. Revolute, continuous,
        prismatic and fixed joints are supported. Limits come from ``<limit>``: positions [rad] or [m]
        (continuous joints: -inf, inf), velocities [rad/s] or [m/s] (0 or missing: inf). Raises
        ValueError for an unreadable file, malformed XML/URDF (including loops), an unknown link, a tip
        not below the base, or a floating, planar or mimic joint; urdfdom prints nothing.
        """
    @staticmethod
    def named(name: str) -> Robot:
        """
        The built-in arm `name` (one of builtin_names()); ValueError otherwise.
        """
    @staticmethod
    def ur10() -> Robot:
        """
        The UR10 (CB3), from UR's DH table.
        """
    @staticmethod
    def ur10e() -> Robot:
        """
        The UR10e, from UR's DH table.
        """
    @staticmethod
    def ur16e() -> Robot:
        """
        The UR16e, from UR's DH table.
        """
    @staticmethod
    def ur3() -> Robot:
        """
        The UR3 (CB3; wrist 3 unlimited), from UR's DH table.
        """
    @staticmethod
    def ur3e() -> Robot:
        """
        The UR3e, from UR's DH table.
        """
    @staticmethod
    def ur5() -> Robot:
        """
        The UR5 (CB3), from UR's DH table.
        """
    @staticmethod
    def ur5e() -> Robot:
        """
        The UR5e, from UR's DH table.
        """
    def __copy__(self) -> Robot:
        ...
    def __deepcopy__(self, memo: dict) -> Robot:
        ...
    def __repr__(self) -> str:
        ...
    def fk(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Flange pose in the base frame (homogeneous transform).
        
        q (dof,) [rad] or [m] -> (4, 4); a batch q (m, dof) -> (m, 4, 4).
        """
    def ik(self, pose: numpy.typing.ArrayLike, seed: numpy.typing.ArrayLike | None = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        Inverse kinematics of a (4, 4) flange pose in the base frame.
        
        Without ``seed`` (built-in arms only): all analytic solutions as (k, 6), 1 <= k <= 8, angles in
        (-pi, pi], ordered by shoulder, wrist, elbow branch; at a wrist singularity (q5 = 0 or pi) q6 = 0
        (or the nearest value keeping the elbow in reach). A URDF robot raises ValueError: it needs a
        seed.
        
        With ``seed`` (dof,): the solution nearest to it, (dof,), within the position limits, revolute
        angles shifted by multiples of 2 pi towards the seed (built-in arms: among the analytic
        solutions, q6 from the seed at a wrist singularity; URDF robots: KDL's numeric solver from the
        seed, accurate to 1e-9 m and rad).
        
        Raises UnreachableError (message with the position) when there is no solution, ValueError for a
        malformed pose or seed.
        """
    def inverse_dynamics(self, q: numpy.typing.ArrayLike, qd: numpy.typing.ArrayLike, qdd: numpy.typing.ArrayLike, payload: typing.Any = None, gravity: numpy.typing.ArrayLike = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint torques tau [N m] (KDL's recursive Newton-Euler) at q [rad], qd [rad/s], qdd [rad/s^2]: each (n,) -> (n,), or (k, n) -> (k, n). payload: a Payload or dict {mass [kg], center_of_mass (3,) [m] in the flange frame} (None: none); gravity (3,) in the base frame [m/s^2] (None: (0, 0, -9.81)). No friction (see Dynamics).
        """
    def jacobian(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Geometric Jacobian (6, dof) at q (dof,): rows 0-2 flange-origin linear velocity [m/s],
        rows 3-5 angular velocity [rad/s], both in the base frame, per unit joint speed.
        """
    def manipulability(self, q: numpy.typing.ArrayLike) -> float:
        """
        Yoshikawa's manipulability sqrt(det(J J^T)) at q (dof,); for dof < 6 sqrt(det(J^T J)).
        0 at singular configurations; [m^3] for a 6R arm.
        """
    def mass_matrix(self, q: numpy.typing.ArrayLike, payload: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        The joint-space mass matrix M(q) (n, n) [kg m^2] at q (n,) [rad].
        """
    @property
    def dof(self) -> int:
        """
        Number of movable joints.
        """
    @property
    def effort_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (dof,) published joint torque limits [N m] (or force [N]); inf where none is given (URDF <limit effort>, or UR's for the built-in arms).
        """
    @property
    def has_analytic_ik(self) -> bool:
        """
        True for the built-in UR arms (ik(pose) returns all solutions).
        """
    @property
    def joint_names(self) -> list[str]:
        """
        Movable joints, base to tip.
        """
    @property
    def joint_types(self) -> list[JointType]:
        """
        JointType per joint.
        """
    @property
    def name(self) -> str:
        """
        'ur10' etc., or the URDF's robot name.
        """
    @property
    def position_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (dof, 2) lower and upper position limits [rad] or [m].
        """
    @property
    def velocity_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (dof,) joint speed limits [rad/s] or [m/s] (inf: unlimited).
        """
class Payload:
    """
    A rigid load fixed to the flange (the tip link frame).
    """
    def __init__(self, mass: typing.SupportsFloat | typing.SupportsIndex = 0.0, center_of_mass: numpy.typing.ArrayLike = (0.0, 0.0, 0.0), inertia: numpy.typing.ArrayLike = None) -> None:
        """
        mass [kg] >= 0; center_of_mass (3,) in the flange frame [m]; inertia (3, 3) about the centre of mass [kg m^2] (None: a point mass).
        """
    def __repr__(self) -> str:
        ...
    @property
    def center_of_mass(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) flange frame [m]
        """
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        (3, 3) about the centre of mass [kg m^2]
        """
    @property
    def mass(self) -> float:
        """
        [kg]
        """
class Dynamics:
    """
    Inverse dynamics of a robot (Orocos KDL's recursive Newton-Euler):
    tau = M(q) qdd + C(q, qd) qd + g(q) + viscous * qd + coulomb * sign(qd) [N m].
    Gravity in the base frame [m/s^2]; the payload fixed to the flange; viscous [N m s/rad] and coulomb [N m] friction per joint (one entry or n; None for none).
    """
    def __init__(self, robot: Robot, *, gravity: numpy.typing.ArrayLike = None, payload: typing.Any = None, viscous: numpy.typing.ArrayLike = None, coulomb: numpy.typing.ArrayLike = None) -> None:
        """
        The dynamics of `robot`: gravity (3,) in the base frame [m/s^2] (None: (0, 0, -9.81)); payload a Payload, a dict {mass, center_of_mass[, inertia]} or None (none); viscous [N m s/rad] and coulomb [N m] friction, one entry or (n,), >= 0 (None: none). ValueError naming the argument for a malformed, non-finite or negative value.
        """
    def inverse_dynamics(self, q: numpy.typing.ArrayLike, qd: numpy.typing.ArrayLike, qdd: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint torques tau [N m] at q [rad], qd [rad/s], qdd [rad/s^2]: each (n,) -> (n,), or (k, n) -> (k, n).
        """
    def mass_matrix(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        The joint-space mass matrix M(q) (n, n) [kg m^2] at q (n,) [rad].
        """
    @property
    def coulomb(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) Coulomb friction [N m] (empty: none)
        """
    @property
    def dof(self) -> int:
        """
        n, joints.
        """
    @property
    def gravity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) gravity in the base frame [m/s^2]
        """
    @property
    def payload(self) -> Payload:
        """
        the Payload
        """
    @property
    def viscous(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) viscous friction [N m s/rad] (empty: none)
        """
class Line:
    """
    A straight path segment from start to end [m], with the tool orientation slerped from start_orientation to end_orientation by arc length. Orientations are a (3, 3) rotation matrix or a (4,) quaternion (x, y, z, w) (scalar last, as in ROS and SciPy); quaternions are normalised (zero norm: ValueError). They are returned as (4,) quaternions (x, y, z, w).
    """
    def __init__(self, start: numpy.typing.ArrayLike, end: numpy.typing.ArrayLike, start_orientation: numpy.typing.ArrayLike | None = None, end_orientation: numpy.typing.ArrayLike | None = None, speed: typing.SupportsFloat | typing.SupportsIndex | None = None) -> None:
        """
        Args:
            start: (3,) start point [m].
            end: (3,) end point [m], at least 1e-9 m from start.
            start_orientation: (3, 3) rotation or (4,) quaternion (x, y, z, w);
                None: identity.
            end_orientation: the same; None: start_orientation (constant orientation).
            speed: process speed [m/s] the tool holds on this segment (ripple <= 1 %);
                None: free (time-jerk optimal).
        
        Raises:
            ValueError: non-finite or coincident points, a bad orientation or speed.
        """
    def __repr__(self) -> str:
        ...
    def orientation(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Orientation at arc length s [m] (clamped): the shorter-arc slerp from start_orientation to end_orientation by s / length.
        
        s: a float -> (4,), or an array of shape S -> S + (4,); quaternions (x, y, z, w).
        """
    def position(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Point at arc length s [m] along this segment (clamped to [0, length]).
        
        s: a float -> (3,), or an array of shape S -> S + (3,) [m].
        """
    def tangent(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Unit direction of travel at arc length s [m] (clamped to [0, length]).
        
        s: a float -> (3,), or an array of shape S -> S + (3,).
        """
    def with_speed(self, speed: typing.SupportsFloat | typing.SupportsIndex | None) -> Line:
        """
        A copy with process speed `speed` [m/s] (finite, > 0; None: no process speed).
        """
    @property
    def end(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) last point [m].
        """
    @property
    def end_orientation(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (4,) orientation at the end, quaternion (x, y, z, w).
        """
    @property
    def length(self) -> float:
        """
        Arc length [m].
        """
    @property
    def speed(self) -> float | None:
        """
        Process speed [m/s] the tool holds on this segment, or None.
        """
    @property
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) first point [m].
        """
    @property
    def start_orientation(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (4,) orientation at the start, quaternion (x, y, z, w).
        """
class Arc:
    """
    A circular path segment in any plane of space, from start via a point to end [m], with the tool orientation slerped from start_orientation to end_orientation by arc length. Orientations are a (3, 3) rotation matrix or a (4,) quaternion (x, y, z, w) (scalar last, as in ROS and SciPy); quaternions are normalised (zero norm: ValueError). They are returned as (4,) quaternions (x, y, z, w).
    """
    @staticmethod
    def from_center(center: numpy.typing.ArrayLike, axis: numpy.typing.ArrayLike, angle: typing.SupportsFloat | typing.SupportsIndex, start: numpy.typing.ArrayLike, start_orientation: numpy.typing.ArrayLike | None = None, end_orientation: numpy.typing.ArrayLike | None = None, speed: typing.SupportsFloat | typing.SupportsIndex | None = None) -> Arc:
        """
        The arc that rotates `start` by `angle` about the line through `center` along `axis`.
        
        Args:
            center: (3,) any point of the rotation axis [m]; the circle's centre is its projection onto the plane through start normal to axis.
            axis: (3,) rotation axis, any non-zero length (right-handed).
            angle: swept angle [rad], 0 < |angle| < 2 pi; negative turns the other way (the stored axis is then flipped so that angle > 0).
            start: (3,) first point [m], >= 1e-9 m off the axis.
            start_orientation, end_orientation, speed: as for Arc().
        """
    def __init__(self, start: numpy.typing.ArrayLike, via: numpy.typing.ArrayLike, end: numpy.typing.ArrayLike, start_orientation: numpy.typing.ArrayLike | None = None, end_orientation: numpy.typing.ArrayLike | None = None, speed: typing.SupportsFloat | typing.SupportsIndex | None = None) -> None:
        """
        The arc of the circle through three points that starts at start, passes via and ends at end.
        
        Args:
            start, via, end: (3,) points [m], pairwise >= 1e-9 m apart, not collinear.
            start_orientation: (3, 3) rotation or (4,) quaternion (x, y, z, w);
                None: identity.
            end_orientation: the same; None: start_orientation (constant orientation).
            speed: process speed [m/s] the tool holds on this segment (as for Line).
        
        Raises:
            ValueError: non-finite, coincident or collinear points, a bad orientation or speed.
        """
    def __repr__(self) -> str:
        ...
    def orientation(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Orientation at arc length s [m] (clamped): the shorter-arc slerp from start_orientation to end_orientation by s / length.
        
        s: a float -> (4,), or an array of shape S -> S + (4,); quaternions (x, y, z, w).
        """
    def position(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Point at arc length s [m] along this segment (clamped to [0, length]).
        
        s: a float -> (3,), or an array of shape S -> S + (3,) [m].
        """
    def tangent(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Unit direction of travel at arc length s [m] (clamped to [0, length]).
        
        s: a float -> (3,), or an array of shape S -> S + (3,).
        """
    def with_speed(self, speed: typing.SupportsFloat | typing.SupportsIndex | None) -> Arc:
        """
        A copy with process speed `speed` [m/s] (finite, > 0; None: no process speed).
        """
    @property
    def angle(self) -> float:
        """
        Swept angle [rad], in (0, 2 pi).
        """
    @property
    def axis(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) unit normal of the arc's plane; travel is a positive rotation about it.
        """
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) centre of the circle [m].
        """
    @property
    def end(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) last point [m].
        """
    @property
    def end_orientation(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (4,) orientation at the end, quaternion (x, y, z, w).
        """
    @property
    def length(self) -> float:
        """
        Arc length [m].
        """
    @property
    def radius(self) -> float:
        """
        Radius [m].
        """
    @property
    def speed(self) -> float | None:
        """
        Process speed [m/s] the tool holds on this segment, or None.
        """
    @property
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) first point [m].
        """
    @property
    def start_orientation(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (4,) orientation at the start, quaternion (x, y, z, w).
        """
    @property
    def via(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) the via point given, or the arc's mid-point for from_center [m].
        """
class Path:
    """
    A tangent-continuous chain of Line and Arc segments, parametrised by arc length s [m] in [0, length].
    
    Construction checks every junction (segments numbered from 1 in messages): positions agree to 1e-9 m, tangents within 1 deg, orientations to 1e-9 rad. Queries accept s within 1e-9 m of [0, length] (clamped); further out or NaN is a ValueError. At a junction the later segment is used.
    """
    def __init__(self, segments: collections.abc.Iterable[Line | Arc]) -> None:
        """
        Args:
            segments: the Line and Arc segments in order of travel (at least one).
        
        Raises:
            ValueError: no segment, or a junction that is not continuous, e.g. 'between segments 2 and 3: tangent turns 37.2 deg (at most 1 deg allowed); insert an arc'.
        """
    def __repr__(self) -> str:
        ...
    def orientation(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Tool orientation at arc length s [m], quaternion (x, y, z, w).
        
        s: a float -> (4,), or an array of shape S -> S + (4,).
        """
    def pose(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Homogeneous tool pose at arc length s [m]: rotation from the slerped orientation, translation = position(s) [m].
        
        s: a float -> (4, 4), or an array of shape S -> S + (4, 4).
        """
    def position(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Tool position at arc length s [m].
        
        s: a float -> (3,), or an array of shape S -> S + (3,) [m].
        """
    def tangent(self, s: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Unit direction of travel at arc length s [m].
        
        s: a float -> (3,), or an array of shape S -> S + (3,).
        """
    @property
    def length(self) -> float:
        """
        Total arc length [m] (exact).
        """
    @property
    def segment_starts(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (n,) arc length at which each segment begins [m] (the first is 0).
        """
    @property
    def segments(self) -> list[Line | Arc]:
        """
        The segments, in order (copies).
        """
class SCurve:
    """
    Seven-segment ("double-S") jerk-limited rest-to-rest motion.
    
    A scalar motion s(t) from 0 to ``distance`` that starts and ends at rest, with jerk
    +J, 0, -J, 0, -J, 0, +J over phases of durations (Tj, Tc, Tj, Tv, Tj, Tc, Tj): Tj jerk phase,
    Tc constant acceleration, Tv cruise at the peak velocity V; Ta = 2 Tj + Tc is the acceleration
    time and T = 2 Ta + Tv the duration. Peaks: A = J Tj, V = A (Ta - Tj); distance = V (Ta + Tv).
    
    ``SCurve(distance, vmax, amax, jmax)`` is the minimum-time profile under the limits
    (Biagiotti & Melchiorri 2008, sec. 3.4), in all four cases (vmax and amax reached, vmax not
    reached, amax not reached, neither). ``SCurve.with_duration`` is the symmetric profile of a given
    duration (the time scale of a task, paper eq. (1)).
    
    A negative distance mirrors the profile (position, velocity, acceleration and jerk change sign);
    ``distance`` keeps the sign, ``vmax``/``amax``/``jmax`` are magnitudes. Distance 0 gives a
    zero-duration profile.
    
    Units: distance in the unit of the motion (m along a path, or rad), time s, velocity unit/s,
    acceleration unit/s^2, jerk unit/s^3.
    """
    class State:
        """
        The kinematic state of an SCurve at one instant.
        """
        def __iter__(self) -> collections.abc.Iterator:
            """
            Iterates (position, velocity, acceleration, jerk), so a State unpacks like a tuple.
            """
        def __repr__(self) -> str:
            ...
        @property
        def acceleration(self) -> float:
            """
            d2s/dt2 [unit/s^2].
            """
        @property
        def jerk(self) -> float:
            """
            d3s/dt3 [unit/s^3].
            """
        @property
        def position(self) -> float:
            """
            s(t) [unit].
            """
        @property
        def velocity(self) -> float:
            """
            ds/dt [unit/s].
            """
    @staticmethod
    def with_duration(distance: typing.SupportsFloat | typing.SupportsIndex, duration: typing.SupportsFloat | typing.SupportsIndex, accel_fraction: typing.SupportsFloat | typing.SupportsIndex = 0.25, jerk_fraction: typing.SupportsFloat | typing.SupportsIndex = 0.3333333333333333) -> SCurve:
        """
        The symmetric profile that takes exactly ``duration``.
        
        Ta = accel_fraction * duration is the acceleration (and deceleration) time, Tj = jerk_fraction *
        Ta each jerk phase, duration - 2 Ta the cruise; the peaks follow from the distance D:
        V = D / (T - Ta), A = V / (Ta - Tj), J = A / Tj.
        
        Args:
            distance: signed distance to travel [unit], finite (0: at rest throughout).
            duration: total time T [s], finite and > 0.
            accel_fraction: Ta / T, in (0, 0.5] (0.5: no cruise).
            jerk_fraction: Tj / Ta, in (0, 0.5] (0.5: no constant-acceleration phase).
        
        Raises:
            ValueError: an argument out of range (the message names it).
        """
    def __init__(self, distance: typing.SupportsFloat | typing.SupportsIndex, vmax: typing.SupportsFloat | typing.SupportsIndex, amax: typing.SupportsFloat | typing.SupportsIndex, jmax: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        The minimum-time rest-to-rest profile.
        
        Args:
            distance: signed distance to travel [unit], finite.
            vmax: velocity limit [unit/s], finite and > 0.
            amax: acceleration limit [unit/s^2], finite and > 0.
            jmax: jerk limit [unit/s^3], finite and > 0.
        
        Raises:
            ValueError: a limit <= 0 or NaN, or a non-finite distance (the message names it).
        """
    def __repr__(self) -> str:
        ...
    def evaluate(self, t: numpy.typing.ArrayLike) -> SCurve.State | numpy.typing.NDArray[numpy.float64]:
        """
        Position, velocity, acceleration and jerk at time t.
        
        t is clamped to [0, duration]: for t < 0 the state is (0, 0, 0, 0), for t >= duration exactly
        (distance, 0, 0, 0). The jerk is right-continuous at phase boundaries.
        
        Args:
            t: time [s]: a float, or an array of any shape.
        
        Returns:
            For a scalar t, an ``SCurve.State`` (unpacks as ``p, v, a, j = curve.evaluate(t)``); for an
            array of shape S, an array of shape S + (4,) whose last axis is (position [unit],
            velocity [unit/s], acceleration [unit/s^2], jerk [unit/s^3]).
        
        Raises:
            ValueError: t is NaN (naming the entry of an array).
        """
    @property
    def amax(self) -> float:
        """
        Peak |acceleration| reached [unit/s^2].
        """
    @property
    def distance(self) -> float:
        """
        Signed distance travelled [unit].
        """
    @property
    def duration(self) -> float:
        """
        Total time T [s].
        """
    @property
    def jmax(self) -> float:
        """
        |jerk| of the jerk phases [unit/s^3].
        """
    @property
    def phase_durations(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (7,) durations of the phases [s]: (Tj, Tc, Tj, Tv, Tj, Tc, Tj); they sum to duration.
        """
    @property
    def vmax(self) -> float:
        """
        Peak |velocity| reached [unit/s].
        """
class JointSpline:
    """
    For every joint, the interpolating spline of odd degree k in {3, 5, 7} through waypoints at the
    times t_i = sum(dt[:i]), with knots at those times and rest boundary conditions.
    
    k = 2m+1 gives a C^(k-1) spline whose derivatives 1..m vanish at both ends: k = 7 (default, the
    paper's "seven times spline"): velocity, acceleration and jerk start and end at zero; k = 5:
    velocity and acceleration; k = 3: only the velocity (a cubic spline cannot also make the end
    accelerations zero, and its jerk jumps at every knot). Maxima are certified over continuous
    time (Bernstein convex hulls with branch and bound), not sampled.
    """
    def __init__(self, waypoints: numpy.typing.ArrayLike, dt: numpy.typing.ArrayLike, degree: typing.SupportsIndex = 7, rest: typing.Any = None, *, start_state: typing.Any = None, end_state: typing.Any = None, start_higher: typing.Any = None) -> None:
        """
        waypoints: (N+1, n) [rad], N >= 1; dt: (N,) [s], finite and > 0; degree: 3, 5 or 7; rest: None or (N+1,) bools, True where the spline stops (derivatives 1..m zero); start_state, end_state: None (rest) or (3, n) velocity [rad/s], acceleration [rad/s^2], jerk [rad/s^3] at t = 0 and t = T (rows beyond m must be 0); start_higher: None or (m, n) derivatives m+1..2m at t = 0 [rad/s^r] (the full start state, so that q .. q^(k-1) continue a running motion: knots 1..m are then free knots whose positions are solved; waypoints returns them).
        """
    def __repr__(self) -> str:
        ...
    def bernstein(self, joint: typing.SupportsIndex, segment: typing.SupportsIndex, derivative: typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Bernstein coefficients (k+1-d,) of the d-th derivative of `joint` on `segment` (d = 0: relative to waypoints[segment, joint]) [rad/s^d].
        """
    def evaluate(self, t: numpy.typing.ArrayLike, derivative: typing.SupportsIndex = 0) -> typing.Any:
        """
        d^derivative q / dt^derivative at t [s] in [0, T]: a scalar t gives (n,), an array (m,) gives (m, n), in rad/s^derivative; derivative in 0..k.
        """
    def jerk_integral(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Exact integral of jerk^2 over [0, T] per joint (n,) [rad^2/s^5] (closed form).
        """
    def max_abs(self, derivative: typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Certified max over [0, T] of |d^derivative q / dt^derivative| per joint (n,) [rad/s^d], derivative in 0..3: never below the true maximum, at most 1e-6 relative above it.
        """
    def position_range(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (n, 2) certified lowest and highest position per joint over [0, T] [rad] (certified_range over the spline's pieces).
        """
    @property
    def degree(self) -> int:
        """
        Spline degree k.
        """
    @property
    def dof(self) -> int:
        """
        Number of joints n.
        """
    @property
    def dt(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Interval lengths (N,) [s].
        """
    @property
    def duration(self) -> float:
        """
        T = sum(dt) [s].
        """
    @property
    def intervals(self) -> int:
        """
        Number of intervals N.
        """
    @property
    def rest(self) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
        """
        (N+1,) bools: True at the knots where the spline stops (the ends always).
        """
    @property
    def times(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Knot times t_0 = 0 ... t_N = T (N+1,) [s].
        """
    @property
    def waypoints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Waypoints (N+1, n) [rad].
        """
class Evaluation:
    """
    The time-jerk objective and the certified joint maxima for one dt.
    """
    def __repr__(self) -> str:
        ...
    @property
    def feasible(self) -> bool:
        """
        Every certified maximum within its limit (over continuous time).
        """
    @property
    def fitness(self) -> float:
        """
        a T + b J.
        """
    @property
    def fitness_gradient(self) -> typing.Any:
        """
        (N,) d fitness / d dt_i [1/s], or None unless evaluate(dt, gradient=True).
        """
    @property
    def jerk(self) -> float:
        """
        J = sum_j sqrt(int jerk_j^2 dt / T) [rad/s^3].
        """
    @property
    def jerk_gradient(self) -> typing.Any:
        """
        (N,) d J / d dt_i [rad/s^4], or None.
        """
    @property
    def max_acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) certified max |q''| [rad/s^2].
        """
    @property
    def max_acceleration_gradient(self) -> typing.Any:
        """
        (n, N) d max|q_p''| / d dt_i [rad/s^3], or None.
        """
    @property
    def max_jerk(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) certified max |q'''| [rad/s^3].
        """
    @property
    def max_jerk_gradient(self) -> typing.Any:
        """
        (n, N) d max|q_p'''| / d dt_i [rad/s^4], or None.
        """
    @property
    def max_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) certified max |q'| [rad/s].
        """
    @property
    def max_velocity_gradient(self) -> typing.Any:
        """
        (n, N) d max|q_p'| / d dt_i [rad/s^2] at the located argmax (a subgradient at ties), or None.
        """
    @property
    def total_time(self) -> float:
        """
        T = sum(dt) [s].
        """
    @property
    def total_time_gradient(self) -> typing.Any:
        """
        (N,) d T / d dt_i = 1 [-], or None.
        """
    @property
    def violation(self) -> float:
        """
        Sum over joints and limited quantities of max(0, max/limit - 1); 0 iff feasible.
        """
class EvaluationBatch:
    """
    TimeJerkObjective.evaluate for M rows of dt: row r of every array belongs to X[r].
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def feasible(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        (M,) bool.
        """
    @property
    def fitness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (M,).
        """
    @property
    def jerk(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (M,) [rad/s^3].
        """
    @property
    def max_acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (M, n) [rad/s^2].
        """
    @property
    def max_jerk(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (M, n) [rad/s^3].
        """
    @property
    def max_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (M, n) [rad/s].
        """
    @property
    def total_time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (M,) [s].
        """
    @property
    def violation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (M,).
        """
class TimeJerkObjective:
    """
    The paper's time-jerk objective (eq. 2-4) over the interval lengths dt between waypoints:
    T = sum(dt), J = sum_j sqrt(int_0^T jerk_j(t)^2 dt / T), fitness = a T + b J, with the joint
    maxima certified over continuous time; feasible iff every certified maximum is within its limit.
    violation = sum over joints and limited quantities of max(0, max/limit - 1) (0 iff feasible).
    """
    def __init__(self, waypoints: numpy.typing.ArrayLike, vmax: numpy.typing.ArrayLike, amax: numpy.typing.ArrayLike, jmax: numpy.typing.ArrayLike | None = None, a: typing.SupportsFloat | typing.SupportsIndex = 0.9, b: typing.SupportsFloat | typing.SupportsIndex = 0.1, degree: typing.SupportsIndex = 7, rest: typing.Any = None, *, start_state: typing.Any = None, end_state: typing.Any = None, start_higher: typing.Any = None) -> None:
        """
        waypoints: (N+1, n) [rad]; vmax [rad/s], amax [rad/s^2], jmax [rad/s^3] or None: (n,) or a scalar, > 0; a [1/s], b [s^3/rad]: weights >= 0; degree: 3, 5 or 7; rest: None or (N+1,) bools, True where the spline stops (derivatives 1..m zero); start_state, end_state: None (rest) or (3, n) velocity [rad/s], acceleration [rad/s^2], jerk [rad/s^3] at the ends (rows beyond m must be 0); start_higher: None or (m, n) derivatives m+1..2m at the start [rad/s^r] (the full start state: knots 1..m are then free knots, their waypoint rows not interpolated).
        """
    def __repr__(self) -> str:
        ...
    def evaluate(self, dt: numpy.typing.ArrayLike, gradient: bool = False) -> Evaluation:
        """
        The objective at dt (N,) [s] (finite, > 0). gradient=True also computes the exact derivatives with respect to dt (the *_gradient attributes; one adjoint solve on the factored spline system); otherwise they are None and nothing extra is computed.
        """
    def evaluate_batch(self, X: numpy.typing.ArrayLike, threads: typing.SupportsIndex = 1) -> EvaluationBatch:
        """
        evaluate() for every row of X (M, N) [s], in C++ with the GIL released, on `threads` std::threads (1..256); bit-identical to row-by-row evaluate() for any thread count.
        """
    @property
    def a(self) -> float:
        """
        Weight of T [1/s].
        """
    @property
    def amax(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) [rad/s^2].
        """
    @property
    def b(self) -> float:
        """
        Weight of J [s^3/rad].
        """
    @property
    def degree(self) -> int:
        """
        Spline degree k.
        """
    @property
    def dimension(self) -> int:
        """
        N, the length of dt.
        """
    @property
    def dof(self) -> int:
        """
        Number of joints n.
        """
    @property
    def jmax(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"] | None:
        """
        (n,) [rad/s^3] or None.
        """
    @property
    def vmax(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) [rad/s].
        """
    @property
    def waypoints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N+1, n) [rad].
        """
class SqpAlgorithm(enum.Enum):
    """
    NLopt algorithm of sqp_minimize.
    """
    auglag_lbfgs: typing.ClassVar[SqpAlgorithm]
    automatic: typing.ClassVar[SqpAlgorithm]
    ccsaq: typing.ClassVar[SqpAlgorithm]
    lagrangian: typing.ClassVar[SqpAlgorithm]
    mma: typing.ClassVar[SqpAlgorithm]
    slsqp: typing.ClassVar[SqpAlgorithm]
    @classmethod
    def __new__(cls, value):
        ...
class SqpStatus(enum.Enum):
    """
    How sqp_minimize ended.
    """
    converged: typing.ClassVar[SqpStatus]
    infeasible: typing.ClassVar[SqpStatus]
    max_evaluations: typing.ClassVar[SqpStatus]
    stalled: typing.ClassVar[SqpStatus]
    @classmethod
    def __new__(cls, value):
        ...
class SqpOptions:
    """
    Options of sqp_minimize, set by name: SqpOptions(max_evaluations=500). Validated when it runs (ArgumentError naming the field).
    """
    def __init__(self, **kwargs) -> None:
        """
        SqpOptions(**fields): the defaults with the given fields set by name.
        """
    def validate(self) -> None:
        """
        The checks sqp_minimize makes first; ArgumentError naming the field.
        """
    @property
    def algorithm(self) -> SqpAlgorithm:
        """
        SqpAlgorithm or its name: slsqp, mma, ccsaq, auglag_lbfgs or automatic (default).
        """
    @algorithm.setter
    def algorithm(self, arg1: typing.Any) -> None:
        ...
    @property
    def box_hi(self) -> float:
        """
        Upper bound of dt_i in reference intervals.
        """
    @box_hi.setter
    def box_hi(self, arg1: typing.SupportsFloat) -> None:
        ...
    @property
    def box_lo(self) -> float:
        """
        Lower bound of dt_i in reference intervals.
        """
    @box_lo.setter
    def box_lo(self, arg1: typing.SupportsFloat) -> None:
        ...
    @property
    def ftol_rel(self) -> float:
        """
        Relative fitness tolerance.
        """
    @ftol_rel.setter
    def ftol_rel(self, arg1: typing.SupportsFloat) -> None:
        ...
    @property
    def gap_rel(self) -> float:
        """
        Lagrangian engine: the polish also ends at a settled subproblem (violation and complementarity below 1e-3) whose end, scaled onto the limits, is certified within this (relative) of the end's own fitness, in [0, 1); 0 (default): only ftol_rel's test.
        """
    @gap_rel.setter
    def gap_rel(self, arg1: typing.SupportsFloat) -> None:
        ...
    @property
    def gradient_fraction(self) -> float:
        """
        Constraint rows below this fraction of their limit carry no gradient.
        """
    @gradient_fraction.setter
    def gradient_fraction(self, arg1: typing.SupportsFloat) -> None:
        ...
    @property
    def margin(self) -> float:
        """
        The constraint model's limits are (1 - margin) x limit, in [0, 0.5).
        """
    @margin.setter
    def margin(self, arg1: typing.SupportsFloat) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        Cap on objective+gradient evaluations (>= 1).
        """
    @max_evaluations.setter
    def max_evaluations(self, arg1: typing.SupportsIndex) -> None:
        ...
    @property
    def max_time(self) -> float:
        """
        Wall-clock cap [s]; 0: none.
        """
    @max_time.setter
    def max_time(self, arg1: typing.SupportsFloat) -> None:
        ...
    @property
    def per_joint(self) -> bool:
        """
        One constraint per (quantity, segment, joint) instead of per (quantity, segment).
        """
    @per_joint.setter
    def per_joint(self, arg1: typing.Any) -> None:
        ...
    @property
    def reference_interval(self) -> float:
        """
        The uniform interval the box is relative to [s]; 0: mean of the start.
        """
    @reference_interval.setter
    def reference_interval(self, arg1: typing.SupportsFloat) -> None:
        ...
    @property
    def xtol_rel(self) -> float:
        """
        Relative tolerance on log dt.
        """
    @xtol_rel.setter
    def xtol_rel(self, arg1: typing.SupportsFloat) -> None:
        ...
class SqpIteration:
    """
    One objective+gradient evaluation of a run.
    """
    def __repr__(self) -> str:
        ...
    @property
    def best_fitness(self) -> float:
        """
        Best certified-feasible fitness so far (inf before the first).
        """
    @property
    def evaluation(self) -> int:
        """
        1-based evaluation count.
        """
    @property
    def fitness(self) -> float:
        """
        Fitness at this point.
        """
    @property
    def violation(self) -> float:
        """
        Certified violation (0 iff feasible).
        """
class SqpResult:
    """
    The result of sqp_minimize.
    """
    def __repr__(self) -> str:
        ...
    @property
    def algorithm(self) -> SqpAlgorithm:
        """
        The SqpAlgorithm that ran.
        """
    @property
    def dt(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) [s] the best certified-feasible iterate.
        """
    @property
    def evaluation(self) -> Evaluation:
        """
        Evaluation at dt.
        """
    @property
    def evaluations(self) -> int:
        """
        Objective+gradient evaluations.
        """
    @property
    def feasible(self) -> bool:
        """
        dt certified feasible.
        """
    @property
    def history(self) -> list[SqpIteration]:
        """
        list of SqpIteration, per evaluation.
        """
    @property
    def message(self) -> str:
        """
        What stopped the run, in words.
        """
    @property
    def nlopt_result(self) -> int:
        """
        NLopt's result code.
        """
    @property
    def status(self) -> SqpStatus:
        """
        SqpStatus.
        """
class Method(enum.Enum):
    """
    How timejerk.optimize plans a task; SwarmOptions.method takes the swarm methods (pso, hpso).
    """
    hpso: typing.ClassVar[Method]
    hpso_sqp: typing.ClassVar[Method]
    knots: typing.ClassVar[Method]
    pso: typing.ClassVar[Method]
    sqp: typing.ClassVar[Method]
    uniform: typing.ClassVar[Method]
    @classmethod
    def __new__(cls, value):
        ...
class Initialization(enum.Enum):
    """
    How the swarm starts.
    """
    around: typing.ClassVar[Initialization]
    box: typing.ClassVar[Initialization]
    box_with_baseline: typing.ClassVar[Initialization]
    @classmethod
    def __new__(cls, value):
        ...
class ConstraintHandling(enum.Enum):
    """
    How violations rank particles in every best comparison.
    """
    feasibility_rules: typing.ClassVar[ConstraintHandling]
    penalty: typing.ClassVar[ConstraintHandling]
    @classmethod
    def __new__(cls, value):
        ...
class BoundaryHandling(enum.Enum):
    """
    What happens to a coordinate leaving the box.
    """
    clamp: typing.ClassVar[BoundaryHandling]
    reflect: typing.ClassVar[BoundaryHandling]
    @classmethod
    def __new__(cls, value):
        ...
class InertiaSchedule(enum.Enum):
    """
    Inertia w over the run.
    """
    constant: typing.ClassVar[InertiaSchedule]
    linear: typing.ClassVar[InertiaSchedule]
    @classmethod
    def __new__(cls, value):
        ...
class CrossoverWeights(enum.Enum):
    """
    How the crossover weights p of eq. (10) are drawn.
    """
    per_dimension: typing.ClassVar[CrossoverWeights]
    per_pair: typing.ClassVar[CrossoverWeights]
    @classmethod
    def __new__(cls, value):
        ...
class SwarmStatus(enum.Enum):
    """
    Why a swarm run stopped.
    """
    cancelled: typing.ClassVar[SwarmStatus]
    max_iterations: typing.ClassVar[SwarmStatus]
    target_reached: typing.ClassVar[SwarmStatus]
    @classmethod
    def __new__(cls, value):
        ...
class BenchmarkFunctionKind(enum.Enum):
    """
    A standard benchmark function.
    """
    ackley: typing.ClassVar[BenchmarkFunctionKind]
    rastrigin: typing.ClassVar[BenchmarkFunctionKind]
    rosenbrock: typing.ClassVar[BenchmarkFunctionKind]
    sphere: typing.ClassVar[BenchmarkFunctionKind]
    @classmethod
    def __new__(cls, value):
        ...
class SwarmOptions:
    """
    Options of ParticleSwarm (defaults: the paper's Table I), set by name: SwarmOptions(particles=50, initialization='box'). Every field is validated when set (ValueError naming it; enum fields also take the member's name); options that depend on each other are checked by ParticleSwarm.
    
    Fields and defaults:
        method = Method.hpso: Method: pso or hpso (default).
        particles = 100: Swarm size M (Table I: 100), >= 1.
        iterations = 400: Iterations (Table I: 400), >= 1; each evaluates all particles once.
        c1 = 1.49445: Cognitive coefficient (Table I: 1.49445), >= 0.
        c2 = 1.49445: Social coefficient (Table I: 1.49445), >= 0.
        inertia = 0.8: Inertia w (Table I: 0.8), >= 0; the start value of a linear schedule.
        inertia_end = 0.4: Final w of a linear schedule, >= 0.
        inertia_schedule = InertiaSchedule.constant: constant or linear.
        velocity_fraction = 0.2: |v_j| <= velocity_fraction * (hi_j - lo_j), in (0, 1].
        subgroups = 4: HPSO subgroups S, in [1, particles].
        breeding_probability = 0.2: HPSO: chance p_b of a particle to enter the breeding pool, in [0, 1].
        cross_subgroup_probability = 0.1: HPSO: chance a mate comes from another subgroup, in [0, 1].
        crossover_weights = CrossoverWeights.per_dimension: HPSO: per_dimension (default) or per_pair crossover weights of eq. (10).
        initialization = Initialization.box_with_baseline: box, box_with_baseline (default) or around.
        around_noise = 0.1: Noise of `around` relative to the box width, in (0, 1].
        constraint_handling = ConstraintHandling.feasibility_rules: feasibility_rules (default) or penalty.
        penalty = 1000.0: rho of the penalty mode, >= 0 [fitness per unit violation].
        boundary = BoundaryHandling.clamp: clamp (default) or reflect.
        target_fitness = float('-inf'): Stop when the best feasible fitness is <= this (-inf: never).
        threads = 2: Evaluation threads, the calling one included, in [1, 256].
        seed = 0: The only source of randomness, in [0, 2**64).
    """
    __hash__: typing.ClassVar[None] = None
    def __copy__(self) -> SwarmOptions:
        ...
    def __deepcopy__(self, memo: dict) -> SwarmOptions:
        ...
    def __eq__(self, other: SwarmOptions) -> bool:
        ...
    def __init__(self, **kwargs) -> None:
        """
        SwarmOptions(**fields): the defaults with the given fields set by name (validated one by one; ValueError naming the field, or an unknown name).
        """
    def __repr__(self) -> str:
        ...
    @property
    def around_noise(self) -> typing.Any:
        """
        Noise of `around` relative to the box width, in (0, 1].
        """
    @around_noise.setter
    def around_noise(self, arg1: typing.Any) -> None:
        ...
    @property
    def boundary(self) -> typing.Any:
        """
        clamp (default) or reflect.
        """
    @boundary.setter
    def boundary(self, arg1: typing.Any) -> None:
        ...
    @property
    def breeding_probability(self) -> typing.Any:
        """
        HPSO: chance p_b of a particle to enter the breeding pool, in [0, 1].
        """
    @breeding_probability.setter
    def breeding_probability(self, arg1: typing.Any) -> None:
        ...
    @property
    def c1(self) -> typing.Any:
        """
        Cognitive coefficient (Table I: 1.49445), >= 0.
        """
    @c1.setter
    def c1(self, arg1: typing.Any) -> None:
        ...
    @property
    def c2(self) -> typing.Any:
        """
        Social coefficient (Table I: 1.49445), >= 0.
        """
    @c2.setter
    def c2(self, arg1: typing.Any) -> None:
        ...
    @property
    def constraint_handling(self) -> typing.Any:
        """
        feasibility_rules (default) or penalty.
        """
    @constraint_handling.setter
    def constraint_handling(self, arg1: typing.Any) -> None:
        ...
    @property
    def cross_subgroup_probability(self) -> typing.Any:
        """
        HPSO: chance a mate comes from another subgroup, in [0, 1].
        """
    @cross_subgroup_probability.setter
    def cross_subgroup_probability(self, arg1: typing.Any) -> None:
        ...
    @property
    def crossover_weights(self) -> typing.Any:
        """
        HPSO: per_dimension (default) or per_pair crossover weights of eq. (10).
        """
    @crossover_weights.setter
    def crossover_weights(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia(self) -> typing.Any:
        """
        Inertia w (Table I: 0.8), >= 0; the start value of a linear schedule.
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia_end(self) -> typing.Any:
        """
        Final w of a linear schedule, >= 0.
        """
    @inertia_end.setter
    def inertia_end(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia_schedule(self) -> typing.Any:
        """
        constant or linear.
        """
    @inertia_schedule.setter
    def inertia_schedule(self, arg1: typing.Any) -> None:
        ...
    @property
    def initialization(self) -> typing.Any:
        """
        box, box_with_baseline (default) or around.
        """
    @initialization.setter
    def initialization(self, arg1: typing.Any) -> None:
        ...
    @property
    def iterations(self) -> typing.Any:
        """
        Iterations (Table I: 400), >= 1; each evaluates all particles once.
        """
    @iterations.setter
    def iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def method(self) -> typing.Any:
        """
        Method: pso or hpso (default).
        """
    @method.setter
    def method(self, arg1: typing.Any) -> None:
        ...
    @property
    def particles(self) -> typing.Any:
        """
        Swarm size M (Table I: 100), >= 1.
        """
    @particles.setter
    def particles(self, arg1: typing.Any) -> None:
        ...
    @property
    def penalty(self) -> typing.Any:
        """
        rho of the penalty mode, >= 0 [fitness per unit violation].
        """
    @penalty.setter
    def penalty(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        The only source of randomness, in [0, 2**64).
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def subgroups(self) -> typing.Any:
        """
        HPSO subgroups S, in [1, particles].
        """
    @subgroups.setter
    def subgroups(self, arg1: typing.Any) -> None:
        ...
    @property
    def target_fitness(self) -> typing.Any:
        """
        Stop when the best feasible fitness is <= this (-inf: never).
        """
    @target_fitness.setter
    def target_fitness(self, arg1: typing.Any) -> None:
        ...
    @property
    def threads(self) -> typing.Any:
        """
        Evaluation threads, the calling one included, in [1, 256].
        """
    @threads.setter
    def threads(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity_fraction(self) -> typing.Any:
        """
        |v_j| <= velocity_fraction * (hi_j - lo_j), in (0, 1].
        """
    @velocity_fraction.setter
    def velocity_fraction(self, arg1: typing.Any) -> None:
        ...
class SwarmResult:
    """
    The outcome of ParticleSwarm.minimize.
    """
    def __repr__(self) -> str:
        ...
    @property
    def evaluations(self) -> int:
        """
        Objective evaluations.
        """
    @property
    def feasible(self) -> bool:
        """
        Whether x is feasible.
        """
    @property
    def fitness(self) -> float:
        """
        Fitness of x.
        """
    @property
    def history(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Fitness of the best point after each iteration, (iterations,).
        """
    @property
    def iterations(self) -> int:
        """
        Iterations run.
        """
    @property
    def mean_history(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Mean fitness of the swarm in each iteration, (iterations,).
        """
    @property
    def seed(self) -> int:
        """
        The seed of the run.
        """
    @property
    def status(self) -> SwarmStatus:
        """
        Why the run stopped.
        """
    @property
    def violation(self) -> float:
        """
        Violation of x (0 when feasible).
        """
    @property
    def wall_time(self) -> float:
        """
        Wall time of the run [s].
        """
    @property
    def x(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Best point (D,), feasible whenever a feasible point was evaluated.
        """
class BenchmarkFunction:
    """
    A standard test function (sphere, Rosenbrock, Rastrigin, Ackley) with its usual box and known minimum. Passed to ParticleSwarm.minimize it runs in C++ without the GIL.
    """
    def __call__(self, x: numpy.typing.ArrayLike) -> float:
        """
        The value at x (D,).
        """
    def __init__(self, kind: BenchmarkFunctionKind, dimension: typing.SupportsIndex, cost: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        `cost` [s] is a busy wait added to every evaluation (for parallel benchmarks).
        """
    @property
    def cost(self) -> float:
        """
        Busy wait per evaluation [s].
        """
    @property
    def dimension(self) -> int:
        """
        D.
        """
    @property
    def hi(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Upper corner of the usual box (D,).
        """
    @property
    def kind(self) -> BenchmarkFunctionKind:
        """
        Which function.
        """
    @property
    def lo(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Lower corner of the usual box (D,).
        """
    @property
    def minimizer(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The known global minimiser (D,).
        """
    @property
    def minimum(self) -> float:
        """
        The known global minimum.
        """
class ParticleSwarm:
    """
    Standard PSO (the paper's Algorithm 1) and hybrid PSO (subgroups and breeding, eq. 7-10) over a box; deterministic for a seed whatever the thread count.
    """
    def __init__(self, options: SwarmOptions | None = None, **kwargs) -> None:
        """
        A copy of `options` (None: SwarmOptions()) with any field overridden by keyword, e.g. ParticleSwarm(method=Method.pso, seed=3); validates them all (ValueError naming the option, or an unknown name). `options` itself is never changed.
        """
    def __repr__(self) -> str:
        ...
    def minimize(self, objective: typing.Any, lo: numpy.typing.ArrayLike, hi: numpy.typing.ArrayLike, baseline: numpy.typing.ArrayLike | None = None, callback: typing.Any = None) -> SwarmResult:
        """
        Minimises `objective` over the box [lo, hi] (each (D,), lo < hi).
        
        objective: a callable x (D,) -> fitness or (fitness, violation) (violation >= 0, 0 = feasible), called with the GIL held, so threads > 1 serialise on it (and add GIL hand-overs: prefer threads=1); or a BenchmarkFunction, evaluated in C++ in parallel without the GIL.
        baseline: (D,) in the box, required by Initialization.box_with_baseline and around.
        callback: None or callable (iteration, best_fitness, mean_fitness) after each iteration; a falsy result other than None cancels (status cancelled).
        Ctrl-C stops the run within one iteration and raises KeyboardInterrupt; exceptions of the objective or callback propagate. The GIL is released for the run.
        """
    @property
    def options(self) -> SwarmOptions:
        """
        The options (a copy: changing it does not change the swarm).
        """
class Task:
    """
    An immutable planning task: a robot, a Cartesian path, the S-curve time scale that samples it at
    N + 1 uniform times, the joint limits, the fitness weights and the spline degree. Construction
    solves the joint waypoints by IK with branch continuity (each waypoint is the solution closest to
    the previous one; the first, the one closest to initial_configuration) and caches them.
    
    Raises ValueError for malformed settings and timejerk.UnreachableError when a waypoint cannot be
    reached, lies outside the joint position limits, or jumps more than max_joint_step [rad] from its
    neighbour (a singularity or a branch change on the way); the message names the waypoint index,
    the joint and the jump, and the error's fields waypoint, joint and segment give them 0-based.
    """
    @staticmethod
    def from_joint_path(waypoints: numpy.typing.ArrayLike, robot: typing.Any = None, joint_names: typing.Any = None, duration: typing.Any = None, times: typing.Any = None, rest: typing.Any = None, waypoint_indices: typing.Any = None, knots: typing.Any = 'waypoints', **kwargs) -> Task:
        """
        A joint-space task: the waypoints are given (no Cartesian path, no IK).
        
        Task.from_joint_path(waypoints, robot=None, joint_names=None, duration=None, times=None,
                             rest=None, waypoint_indices=None, knots="waypoints", *,
                             vmax=..., amax=...,
                             jmax=None, a=0.9, b=0.1, degree=7, max_joint_step=inf,
                             accel_fraction=0.25, jerk_fraction=1/3, position_limits=None,
                             path_tolerance=None)
        
        waypoints (M, n) [rad]: consecutive duplicates (every joint within DUPLICATE_TOLERANCE, 1e-12
        rad; a stream holding still) are merged, keeping the first of each run and its time, as
        load_joint_path does; at least 2 distinct waypoints must remain (ValueError otherwise): N =
        distinct - 1 intervals. max_joint_step [rad]: no guard by default (a joint path's steps are
        the user's); JOINT_PATH_MAX_JOINT_STEP (pi/2) catches a branch flip in recorded data. robot (optional): its joint names, its
        position limits (every waypoint must lie within them) and its URDF velocity limits as the
        default vmax. joint_names: default the robot's, else joint_1 .. joint_n. The baseline timing
        uniform_dt (what method "uniform" returns and the swarms search around) is the S-curve time scale
        (accel_fraction, jerk_fraction) over the waypoints' cumulative distance sum max_j |dq_j| / vmax_j,
        so that the motion starts and ends smoothly however dense the waypoints; times (M,) [s], the
        waypoints' given times (strictly increasing), shape it instead. duration: its total T
        [s]; None: the shortest within the limits (closed form: the spline's maxima scale as T^-1, T^-2,
        T^-3), recomputed by replace() when the limits change. vmax [rad/s], amax [rad/s^2] (required),
        jmax [rad/s^3] or None: one number or one per joint; position_limits: None or (n, 2) [rad]
        beside the robot's (e.g. joint_limits.yaml's; the tighter applies). The task has no path,
        time_scale or
        arc_lengths (None); initial_configuration is the first waypoint. ValueError for a malformed
        waypoint, one outside the position limits or a step larger than max_joint_step (naming the
        waypoint and the joint).
        
        Knot layout (knots apart from the user's waypoints; timejerk.retime builds it): rest (M,)
        bools, True where the trajectory stops (derivatives 1..m zero at that row; the ends always
        rest), None for the ends only; waypoint_indices: the rows that are the user's waypoints,
        strictly increasing from 0 to M-1 (None: every row). Either requires rows without consecutive
        duplicates (ValueError).
        
        Moving ends: start_velocity, start_acceleration, start_jerk, end_velocity, end_acceleration,
        end_jerk as for Task (n,) each, None for zero. With any of them, duration=None scans the
        uniform scale for the shortest feasible one (the closed form holds at rest only).
        
        knots: "waypoints" (default): the rows are the knots, one spline interval per pair (or the
        layout given by rest and waypoint_indices). "auto": the task lays the knots out itself, the
        layout timejerk.retime plans at path tolerance 0, with a rest knot at every corner, so that the
        trajectory stays on the polyline: for time alone (b = 0, no torque limits) rest_layout, each
        straight stretch's knots and times near its own time optimum (~200 knots per stretch), so that
        method "uniform" is already near it; else stretch_layout (KNOTS_PER_STRETCH per stretch), the
        knots the optimiser times. times, rest and waypoint_indices cannot be given with it;
        waypoint_indices then gives the input waypoints among the knots, and replace() lays the knots
        out again for new limits, degree or weights. path_tolerance [rad] (finite, >= 0): the bound on the
        certified distance from the polyline of the waypoints that Trajectory.check reports
        (TrajectoryCheck.max_joint_deviation); default DEFAULT_PATH_TOLERANCE (0.01) with knots "auto",
        None (no bound) otherwise. The task's own layout rests at every corner, so it holds for any
        tolerance (above REST_LAYOUT_CORNERS corners time alone too gets stretch_layout, and at
        path_tolerance > 0 every corner flows there instead: the corner rounds' first layout). Its corners are not chosen yet (flowing_corners None): timejerk.optimize (any
        method) chooses them in corner rounds, so that at path_tolerance > 0
        corners are passed without stopping, jerk-limited, within the certified tolerance (the result's
        task records flowing_corners and corner_offsets); timejerk.retime(knots="auto") is this task
        and that plan. ValueError for any other knots value or a negative or non-finite
        path_tolerance.
        """
    @staticmethod
    def paper() -> Task:
        """
        The paper's experiment on our own path: UR10, N = 100, T_uniform = 20 s, vmax = 1 rad/s,
        amax = 2 rad/s^2 on every joint, a = 0.9, b = 0.1, degree 7. The path is a glue bead laid over a
        step on a table (z = 0.10 m in the UR10 base frame): a 0.15 m line along +x from
        (0.45, -0.56, 0.10); a horizontal 90 deg left corner of radius 0.25 m; a vertical arc of radius
        0.45 m climbing 30 deg; a 0.20 m line up the ramp; a vertical arc levelling out on the step
        (z = 0.32 m); a horizontal 90 deg left corner of radius 0.25 m, ending at (0.60, 0.56, 0.32)
        heading -x. The nozzle stays normal to the surface and yaws 45 deg through each corner.
        Length 1.607 m, cruise speed 0.107 m/s; the uniform trajectory is feasible with its peak joint
        acceleration at about two thirds of amax.
        """
    def __copy__(self) -> Task:
        ...
    def __deepcopy__(self, memo: dict) -> Task:
        ...
    def __init__(self, robot: Robot, path: Path, initial_configuration: numpy.typing.ArrayLike, **kwargs) -> None:
        """
        Task(robot, path, initial_configuration, *, intervals=100, duration=20.0, accel_fraction=0.25,
             jerk_fraction=0.3333333333333333, vmax=1.0, amax=2.0, jmax=None, a=0.9, b=0.1, degree=7,
             max_joint_step=0.25, position_limits=None)
        
        initial_configuration (n,) [rad] picks the IK branch; intervals N; duration T_uniform [s];
        accel_fraction, jerk_fraction: the S-curve's shape (see SCurve.with_duration); vmax [rad/s],
        amax [rad/s^2], jmax [rad/s^3] (None: no jerk limit): one number or one per joint; a, b: the
        fitness weights (fitness = a T + b J); degree: 3, 5 or 7; max_joint_step [rad];
        position_limits: None or (n, 2) lower, upper [rad] beside the robot's (the tighter applies, to
        the waypoints and to Trajectory.check; +-inf: none).
        
        Moving ends (beyond the paper, which starts and ends at rest): start_velocity [rad/s],
        start_acceleration [rad/s^2], start_jerk [rad/s^3] and likewise end_*: (n,) joint values or
        None for zero. Degree 7 takes all three, degree 5 velocity and acceleration, degree 3 velocity
        only (ValueError for a nonzero quantity the degree cannot fix).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> Task:
        """
        A copy with the given fields changed (like dataclasses.replace): robot, path,
        initial_configuration, or any setting of the constructor. The waypoints are re-solved only when
        the geometry or the sampling changed (robot, path, initial_configuration, intervals, duration,
        accel_fraction, jerk_fraction, max_joint_step).
        """
    def with_corners(self, flowing: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], corner_offset: typing.Any = None) -> Task:
        """
        A copy of a task with knots "auto" laid out with these corners: flowing (indices of joint_path,
        strictly increasing, each a corner) are passed without stopping on stretch_layout's knots,
        confined by knots at corner_offset[i] [rad] ((M,), 0: none; None: none) from corner i on both
        neighbouring segments; every other corner rests (none flowing: the task's own
        rest-at-every-corner layout). Its corners are then chosen: optimize plans it as it is, without
        corner rounds. ValueError for another task, an index that is no corner, or an offset not
        finite and >= 0.
        """
    def with_start_knots(self, fractions: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> Task:
        """
        A joint-space task with knots 'waypoints': a copy with knots inserted into its first interval at `fractions` (increasing in (0, 1)) of it, on the line between its first two waypoints (and their times), none of the user's waypoints: the free knots of a full start state (start_higher), whose positions the spline solves. ValueError for another task or fractions out of order or range.
        """
    @property
    def a(self) -> float:
        """
        Weight of the total time T in the fitness.
        """
    @property
    def accel_fraction(self) -> float:
        """
        S-curve acceleration phase / duration [-].
        """
    @property
    def amax(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) joint acceleration limits [rad/s^2].
        """
    @property
    def arc_lengths(self) -> typing.Any:
        """
        (N+1,) arc lengths s(t_i) of the waypoints [m] (None for a joint-space task).
        """
    @property
    def b(self) -> float:
        """
        Weight of the jerk measure J in the fitness.
        """
    @property
    def corner_offsets(self) -> typing.Any:
        """
        With chosen corners: (M,) [rad] the distance of the knots that confine each flowing corner on its neighbouring segments (0: none); None: not chosen yet.
        """
    @property
    def corners(self) -> list[int]:
        """
        Interior indices of joint_path where the direction changes (corners, reversals).
        """
    @property
    def coulomb(self) -> typing.Any:
        """
        (n,) Coulomb friction [N m] of the torque limits (empty: none), or None.
        """
    @property
    def degree(self) -> int:
        """
        Degree of the joint splines (3, 5 or 7).
        """
    @property
    def dof(self) -> int:
        """
        n, joints.
        """
    @property
    def duration(self) -> float:
        """
        T_uniform, the duration of the S-curve time scale [s].
        """
    @property
    def end_path_motion(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        (5,) the same for the end state.
        """
    @property
    def end_state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (3, n) the joint state at the end, rows as start_state (the end_velocity, end_acceleration and end_jerk settings).
        """
    @property
    def flowing_corners(self) -> typing.Any:
        """
        With knots 'auto': the corners (indices of joint_path) the trajectory passes without stopping, as chosen by optimize's corner rounds or with_corners ([]: every corner rests); None: not chosen yet.
        """
    @property
    def gravity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) gravity in the base frame [m/s^2] of the torque limits.
        """
    @property
    def initial_configuration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) the IK seed of the first waypoint [rad] (joint-space: the first waypoint).
        """
    @property
    def intervals(self) -> int:
        """
        N, the number of time intervals (N + 1 waypoints).
        """
    @property
    def intervals_fixed(self) -> bool:
        """
        intervals was given: a tolerance is then certified and reported, not used to choose N.
        """
    @property
    def jerk_fraction(self) -> float:
        """
        S-curve jerk phase / acceleration phase [-].
        """
    @property
    def jmax(self) -> typing.Any:
        """
        (n,) joint jerk limits [rad/s^3], or None.
        """
    @property
    def joint_names(self) -> list[str]:
        """
        (n,) joint names (the robot's, or given to from_joint_path).
        """
    @property
    def joint_path(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (M, n) the merged input waypoints [rad] (with knots 'auto' the user's polyline, else waypoints; a Cartesian task: its waypoints).
        """
    @property
    def knots(self) -> str:
        """
        How the knots were placed: 'auto' (the task's own layout) or 'waypoints'.
        """
    @property
    def max_joint_step(self) -> float:
        """
        Largest joint change between neighbouring waypoints [rad].
        """
    @property
    def moving(self) -> bool:
        """
        True when a start or end state is not rest.
        """
    @property
    def objective(self) -> TimeJerkObjective:
        """
        The TimeJerkObjective of these waypoints, limits, weights, degree.
        """
    @property
    def orientation_tolerance(self) -> typing.Any:
        """
        Largest certified orientation deviation from the path [rad], or None.
        """
    @property
    def path(self) -> typing.Any:
        """
        The Cartesian path (None for a joint-space task).
        """
    @property
    def path_tolerance(self) -> typing.Any:
        """
        The bound on the certified distance from the waypoints' polyline [rad], or None.
        """
    @property
    def payload(self) -> Payload:
        """
        The Payload at the flange of the torque limits.
        """
    @property
    def position_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (n, 2) the position limits that apply [rad]: the tighter of the robot's and the position_limits setting, +-inf where neither has one.
        """
    @property
    def process_bands(self) -> list:
        """
        The process segments (Line/Arc speed=) as planned: a list of (segment, first, last, speed), the 0-based segment, the intervals first..last (inclusive) that cover it, held at speed [m/s] within +-1 %; empty without process segments.
        """
    @property
    def rest(self) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
        """
        (N+1,) bools: True at the knots where the trajectory stops (the ends always).
        """
    @property
    def robot(self) -> typing.Any:
        """
        The robot (None for a joint-space task without one).
        """
    @property
    def start_higher(self) -> typing.Any:
        """
        (m, n) the start's derivatives m+1..2m [rad/s^r] (degree 2m+1; the start_higher setting: knots 1..m are then free knots), or None.
        """
    @property
    def start_path_motion(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        (5,) a Cartesian task's start state along its path: the tool's speed along the tangent s' [m/s] (where its time scale starts), acceleration s'' [m/s^2], speed across the path [m/s], turn away from the path's orientation [rad/s], acceleration across the path beyond its centripetal s'^2 / r [m/s^2]; zero at rest and for a joint-space task.
        """
    @property
    def start_state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (3, n) the joint state at the start: velocity [rad/s], acceleration [rad/s^2], jerk [rad/s^3] (zero at rest; the start_velocity, start_acceleration and start_jerk settings).
        """
    @property
    def time_scale(self) -> typing.Any:
        """
        The paper's S-curve s(t) over the path length and duration (None for a joint-space task). A Cartesian task with a moving end samples a scale from its path speeds instead (start_path_motion; arc_lengths holds the samples).
        """
    @property
    def times(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N+1,) baseline times: cumulative uniform_dt from 0 [s].
        """
    @property
    def tolerance(self) -> typing.Any:
        """
        Largest certified distance of FK(q(t)) from the path [m], or None. With one (and intervals not given) optimize() picks the smallest N that meets it.
        """
    @property
    def tool_acceleration_max(self) -> typing.Any:
        """
        Tool (flange) acceleration limit [m/s^2], or None: planner constraint rows at tool_samples points per interval, certified over continuous time by check().
        """
    @property
    def tool_samples(self) -> int:
        """
        Samples per interval of the tool-speed rows.
        """
    @property
    def tool_speed_max(self) -> typing.Any:
        """
        Tool (flange) speed limit [m/s], or None: planner constraint rows at tool_samples points per interval, certified over continuous time by check().
        """
    @property
    def torque_max(self) -> typing.Any:
        """
        (n,) joint torque limits used [N m] (the robot's effort limits when set to 'robot'), or None without torque limits. Checked by the planners at torque_samples points per interval, each interval's peak refined between them; not certified.
        """
    @property
    def torque_samples(self) -> int:
        """
        Samples per interval of the torque constraint.
        """
    @property
    def uniform_dt(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) the baseline dt, summing to duration [s]: all equal to duration / N (joint-space: the S-curve over the waypoints).
        """
    @property
    def viscous(self) -> typing.Any:
        """
        (n,) viscous friction [N m s/rad] of the torque limits (empty: none), or None.
        """
    @property
    def vmax(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) joint velocity limits [rad/s].
        """
    @property
    def waypoint_indices(self) -> list[int]:
        """
        The knot indices of the user's waypoints (first 0, last N).
        """
    @property
    def waypoints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N+1, n) joint waypoints [rad].
        """
class ToolSpeedBound:
    """
    The certified peak tool (flange) speed of a trajectory.
    """
    def __repr__(self) -> str:
        ...
    @property
    def attained(self) -> float:
        """
        The largest speed at an evaluated point [m/s] (a lower bound).
        """
    @property
    def certified(self) -> float:
        """
        Certified max of |J_v(q) q'| over [0, T] [m/s].
        """
    @property
    def evaluations(self) -> int:
        """
        Jacobian evaluations.
        """
    @property
    def time(self) -> float:
        """
        Time of `attained` [s].
        """
class ToolSpeedRange:
    """
    The certified lowest and highest tool speed over a time window.
    """
    def __repr__(self) -> str:
        ...
    @property
    def attained_maximum(self) -> float:
        """
        The highest speed at an evaluated point [m/s] (<= maximum).
        """
    @property
    def attained_minimum(self) -> float:
        """
        The lowest speed at an evaluated point [m/s] (>= minimum).
        """
    @property
    def evaluations(self) -> int:
        """
        Jacobian evaluations.
        """
    @property
    def maximum(self) -> float:
        """
        Certified highest tool speed over the window [m/s].
        """
    @property
    def maximum_time(self) -> float:
        """
        Time of attained_maximum [s].
        """
    @property
    def minimum(self) -> float:
        """
        Certified lowest tool speed over the window [m/s].
        """
    @property
    def minimum_time(self) -> float:
        """
        Time of attained_minimum [s].
        """
class ToolAccelerationBound:
    """
    The certified peak tool (flange) acceleration of a trajectory.
    """
    def __repr__(self) -> str:
        ...
    @property
    def attained(self) -> float:
        """
        The largest acceleration at an evaluated point [m/s^2] (a lower bound).
        """
    @property
    def certified(self) -> float:
        """
        Certified max of |p''(t)| over [0, T] [m/s^2].
        """
    @property
    def evaluations(self) -> int:
        """
        Jacobian evaluations.
        """
    @property
    def time(self) -> float:
        """
        Time of `attained` [s].
        """
class ProcessCertificate:
    """
    The tool speed on one process segment, certified over continuous time on the window of its speed band.
    """
    def __repr__(self) -> str:
        ...
    @property
    def attained_maximum(self) -> float:
        """
        The highest speed at an evaluated point [m/s].
        """
    @property
    def attained_minimum(self) -> float:
        """
        The lowest speed at an evaluated point [m/s].
        """
    @property
    def end_time(self) -> float:
        """
        Window end [s].
        """
    @property
    def evaluations(self) -> int:
        """
        Jacobian evaluations.
        """
    @property
    def maximum(self) -> float:
        """
        Certified highest tool speed in the window [m/s].
        """
    @property
    def minimum(self) -> float:
        """
        Certified lowest tool speed in the window [m/s].
        """
    @property
    def ripple(self) -> float:
        """
        Certified max |v / speed - 1| over the window [-] (part of within_limits: <= 0.01).
        """
    @property
    def segment(self) -> int:
        """
        0-based path segment.
        """
    @property
    def speed(self) -> float:
        """
        Process speed [m/s].
        """
    @property
    def spread(self) -> float:
        """
        (maximum - minimum) / speed [-].
        """
    @property
    def start_time(self) -> float:
        """
        Window start [s].
        """
class CartesianDeviation:
    """
    What cartesian_deviation found: the executed tool path FK(q(t)) against the task's path, certified over continuous time.
    """
    def __repr__(self) -> str:
        ...
    @property
    def evaluations(self) -> int:
        """
        Forward-kinematics evaluations made.
        """
    @property
    def orientation(self) -> float:
        """
        Certified max rotation angle from the path's orientation [rad].
        """
    @property
    def orientation_attained(self) -> float:
        """
        The largest orientation deviation at an evaluated point [rad].
        """
    @property
    def orientation_time(self) -> float:
        """
        Time of orientation_attained [s].
        """
    @property
    def position(self) -> float:
        """
        Certified max distance of FK(q(t)) from the path [m].
        """
    @property
    def position_attained(self) -> float:
        """
        The largest distance at an evaluated point [m] (a lower bound).
        """
    @property
    def position_time(self) -> float:
        """
        Time of position_attained [s].
        """
class TrajectorySamples:
    """
    A trajectory sampled at a fixed rate (Trajectory.sample).
    """
    def __len__(self) -> int:
        ...
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (m, n) joint positions [rad].
        """
    @property
    def qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (m, n) joint velocities [rad/s].
        """
    @property
    def qdd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (m, n) joint accelerations [rad/s^2].
        """
    @property
    def qddd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (m, n) joint jerks [rad/s^3].
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (m,) sample times [s].
        """
class TrajectoryCheck:
    """
    What Trajectory.check found (the check made before every export).
    """
    @property
    def certified(self) -> Evaluation:
        """
        The Evaluation at dt: maxima certified over continuous time.
        """
    @property
    def certified_deviation(self) -> CartesianDeviation:
        """
        A Cartesian task: the CartesianDeviation of FK(q(t)) from the path, certified over continuous time (zero for a joint-space task).
        """
    @property
    def end_acceleration_step(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) max |q''| at t = 0 and T [rad/s^2]: a step from rest (unbounded jerk; nonzero for degree 3, whose spline clamps only the velocity).
        """
    @property
    def max_joint_deviation(self) -> float:
        """
        A joint-space task: the certified max distance in joint space of q(t) from the polyline of its waypoints [rad] (0 for a Cartesian task).
        """
    @property
    def max_orientation_deviation(self) -> float:
        """
        Max rotation angle of the executed tool from the path's orientation [rad].
        """
    @property
    def max_position_deviation(self) -> float:
        """
        Max distance of the executed tool position from the path [m] (0 for a joint-space task: it has no path).
        """
    @property
    def position_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (n, 2) the position limits checked [rad] (Task.position_limits).
        """
    @property
    def position_range(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (n, 2) certified lowest and highest position per joint over [0, T] [rad].
        """
    @property
    def process(self) -> list[ProcessCertificate]:
        """
        One ProcessCertificate per process segment (path order; empty without them): the tool speed range certified over continuous time and its ripple.
        """
    @property
    def rate_hz(self) -> float:
        """
        Sampling rate [Hz].
        """
    @property
    def sampled_max_acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) max |q''| over the samples [rad/s^2].
        """
    @property
    def sampled_max_jerk(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) max |q'''| over the samples [rad/s^3].
        """
    @property
    def sampled_max_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) max |q'| over the samples [rad/s].
        """
    @property
    def tool_acceleration(self) -> ToolAccelerationBound:
        """
        With a robot: the certified peak tool acceleration (ToolAccelerationBound: certified [m/s^2], attained, time [s]); part of within_limits with a tool_acceleration_max.
        """
    @property
    def tool_speed(self) -> ToolSpeedBound:
        """
        With a robot: the certified peak tool speed (ToolSpeedBound: certified [m/s], attained, time [s]); part of within_limits with a tool_speed_max.
        """
    @property
    def torque_bound(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) certified bound of |tau| / torque_max over continuous time (empty without torque limits): interval recursive Newton-Euler over the spline's certified state ranges, refined to 1e-3 of torque_ratio; within_limits needs every entry <= 1.
        """
    @property
    def torque_peak(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) the torque at that peak, signed [N m] (empty without torque limits).
        """
    @property
    def torque_ratio(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) largest attained |tau| / torque_max (empty without torque limits): over the samples at `rate_hz` and the certified bound's own evaluations.
        """
    @property
    def torque_time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) time of each joint's torque peak [s] (empty without torque limits).
        """
    @property
    def within_limits(self) -> bool:
        """
        Every limit of the task holds: the certified maxima (hence every sample) within vmax, amax (and jmax), position_range within position_limits and, with a jmax, end_acceleration_step is 0 (a step is an unbounded jerk).
        """
    @property
    def within_path_tolerance(self) -> bool:
        """
        Whether max_joint_deviation is within the task's path_tolerance (up to 1e-9 rad of rounding); True when the task has none. Not part of within_limits.
        """
    @property
    def within_position_limits(self) -> bool:
        """
        position_range lies within position_limits (part of within_limits).
        """
    @property
    def within_process(self) -> bool:
        """
        Every certified process ripple <= 0.01 (True without process segments; part of within_limits).
        """
    @property
    def within_tolerance(self) -> bool:
        """
        certified_deviation within the task's tolerance and orientation_tolerance (True without them; part of within_limits).
        """
    @property
    def worst_time(self) -> float:
        """
        Time of the largest position deviation [s].
        """
class Trajectory:
    """
    The joint trajectory of a planned task: the JointSpline through its waypoints at the interval
    lengths dt, with the task's degree.
    """
    def __init__(self, task: Task, dt: numpy.typing.ArrayLike) -> None:
        """
        The trajectory of `task` at dt (N,) [s].
        """
    def __repr__(self) -> str:
        ...
    def check(self, rate_hz: typing.SupportsFloat | typing.SupportsIndex = 1000.0) -> TrajectoryCheck:
        """
        Dense sampling at rate_hz [Hz] and the certified maxima against the task's limits, and the
        deviation of the executed tool path FK(q(t)) from the task's Cartesian path between waypoints.
        """
    def sample(self, rate_hz: typing.SupportsFloat | typing.SupportsIndex = 500.0) -> TrajectorySamples:
        """
        Samples at t = 0, 1/rate_hz, 2/rate_hz, ... and at the duration itself (so the last sample is the
        end at rest): t (m,) [s], q, qd, qdd, qddd (m, n) [rad, rad/s, rad/s^2, rad/s^3].
        """
    @property
    def degree(self) -> int:
        """
        Spline degree.
        """
    @property
    def dt(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) interval lengths [s].
        """
    @property
    def duration(self) -> float:
        """
        Total time T [s].
        """
    @property
    def spline(self) -> JointSpline:
        """
        The JointSpline.
        """
    @property
    def task(self) -> Task:
        """
        The task.
        """
    @property
    def times(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N+1,) waypoint times [s].
        """
    @property
    def waypoints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N+1, n) joint waypoints [rad].
        """
class PlanOptions:
    """
    Options of timejerk.optimize, set by name: PlanOptions(method=Method.pso, box_hi=3.0, swarm=SwarmOptions(seed=2)). The defaults are the struct's.
    """
    def __init__(self, **kwargs) -> None:
        """
        PlanOptions(**fields): the defaults with the given fields set by name.
        """
    def __repr__(self) -> str:
        ...
    def validate(self) -> None:
        """
        The checks optimize() makes first: the box, the method and, for a swarm method, the swarm options with that method (subgroups <= particles, ...); ValueError (timejerk.ArgumentError) naming the option.
        """
    @property
    def box_hi(self) -> float:
        """
        Upper bound of every dt_i, in uniform intervals [-], > box_lo (checked by optimize).
        """
    @box_hi.setter
    def box_hi(self, arg1: typing.SupportsFloat) -> None:
        ...
    @property
    def box_lo(self) -> float:
        """
        Lower bound of every dt_i, in uniform intervals [-], > 0 (checked by optimize).
        """
    @box_lo.setter
    def box_lo(self, arg1: typing.SupportsFloat) -> None:
        ...
    @property
    def method(self) -> Method:
        """
        Method: uniform, pso, hpso (default), sqp or hpso_sqp.
        """
    @method.setter
    def method(self, arg0: Method) -> None:
        ...
    @property
    def sqp(self) -> SqpOptions:
        """
        SqpOptions of the SQP (sqp, hpso_sqp); its reference_interval is set to the baseline's longest interval (a Cartesian task's uniform interval).
        """
    @sqp.setter
    def sqp(self, arg0: SqpOptions) -> None:
        ...
    @property
    def start(self) -> typing.Any:
        """
        Start of the SQP for method sqp: (N,) [s], or None for the uniform dt.
        """
    @start.setter
    def start(self, arg1: typing.Any) -> None:
        ...
    @property
    def swarm(self) -> SwarmOptions:
        """
        SwarmOptions of the search (its method is set from `method`).
        """
    @swarm.setter
    def swarm(self, arg0: SwarmOptions) -> None:
        ...
class Result:
    """
    The outcome of timejerk.optimize.
    """
    def __repr__(self) -> str:
        ...
    @property
    def deviation(self) -> CartesianDeviation:
        """
        With a tolerance: the certified CartesianDeviation of the trajectory (zero otherwise).
        """
    @property
    def dt(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) the planned interval lengths [s] (the trajectory's, for every method).
        """
    @property
    def evaluation(self) -> Evaluation:
        """
        The Evaluation of dt.
        """
    @property
    def evaluations(self) -> int:
        """
        swarm.evaluations: objective evaluations.
        """
    @property
    def feasible(self) -> bool:
        """
        Within every limit over continuous time.
        """
    @property
    def fitness(self) -> float:
        """
        a T + b J.
        """
    @property
    def history(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        swarm.history: (iterations,) best fitness after each iteration.
        """
    @property
    def interval_search(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        With a tolerance that chose N: (k, 3) per plan N, certified position [m] and orientation [rad] deviation; empty otherwise.
        """
    @property
    def iterations(self) -> int:
        """
        swarm.iterations: iterations run (0 for uniform).
        """
    @property
    def jerk(self) -> float:
        """
        J [rad/s^3].
        """
    @property
    def mean_history(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        swarm.mean_history: (iterations,) mean fitness of the swarm in each iteration.
        """
    @property
    def method(self) -> Method:
        """
        The Method that ran.
        """
    @property
    def seed(self) -> int:
        """
        swarm.seed: the seed of the run.
        """
    @property
    def sqp(self) -> SqpResult:
        """
        The SQP run (SqpResult: status, message, history per evaluation, evaluations) for sqp and hpso_sqp.
        """
    @property
    def status(self) -> typing.Any:
        """
        Why the search stopped: SwarmStatus, or SqpStatus for sqp and hpso_sqp.
        """
    @property
    def swarm(self) -> SwarmResult:
        """
        The search's SwarmResult: x = dt, status, iterations, evaluations, history, seed (uniform: x = the uniform dt, 1 evaluation).
        """
    @property
    def total_time(self) -> float:
        """
        T = sum(dt) [s].
        """
    @property
    def trajectory(self) -> Trajectory:
        """
        The Trajectory at dt.
        """
    @property
    def wall_time(self) -> float:
        """
        Wall time of the whole plan (search, evaluation, trajectory) [s].
        """
class PathDeviation:
    """
    What path_deviation found (distances in joint space [rad]).
    """
    def __repr__(self) -> str:
        ...
    @property
    def attained(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (M-1,) the largest distance at an evaluated point [rad] (a lower bound).
        """
    @property
    def max_deviation(self) -> float:
        """
        Certified max distance from the polyline [rad].
        """
    @property
    def per_segment(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (M-1,) certified max per waypoint segment [rad].
        """
    @property
    def worst_time(self) -> float:
        """
        Time of the largest attained distance [s].
        """
class FreeMotionOptions:
    """
    Options of free_motion().
    """
    def __init__(self, smoothing: typing.SupportsFloat | typing.SupportsIndex = 0.003, margin: typing.SupportsFloat | typing.SupportsIndex = 0.9999) -> None:
        ...
    @property
    def margin(self) -> float:
        """
        Fraction of each limit the profiles use [1], in (0, 1].
        """
    @margin.setter
    def margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def smoothing(self) -> float:
        """
        Kernel width / the slowest joint's profile duration [1], in (0, 0.5).
        """
    @smoothing.setter
    def smoothing(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FreeMotion:
    """
    A free motion (free_motion): the knots of a spline from a moving state to one target at rest.
    """
    def __repr__(self) -> str:
        ...
    @property
    def duration(self) -> float:
        """
        times[N] [s].
        """
    @property
    def joint_durations(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n,) each joint's time-optimal duration from the state, before smoothing, at margin x the limits [s].
        """
    @property
    def kernel_width(self) -> float:
        """
        Width of the smoothing kernel [s] (the smoothed motion is this longer).
        """
    @property
    def knots(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N + 1, n) knot positions [rad], the start position to the target.
        """
    @property
    def times(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N + 1,) knot times from 0 [s].
        """
def bernstein_value(pieces: numpy.typing.ArrayLike, s: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    p(s) of Bernstein pieces (count, degree + 1) at s (count,) in [0, 1], one point per piece (de Casteljau): (count,) in the unit of p.
    """
def cartesian_deviation(task: Task, spline: JointSpline, relative_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.25, orientation: bool = True) -> CartesianDeviation:
    """
    Certified deviation of the executed tool path FK(q(t)) of `spline` (the Cartesian task's
    waypoints at some dt) from the task's path: position [m] and orientation [rad], never below the
    true maxima and at most relative_tolerance above the largest value at an evaluated point. The
    bound is a second-order Taylor bound per sub-interval (|p''| from the spline's certified
    derivative hulls and the arm's link lengths), refined by halving (see the README).
    """
def certified_max_abs(pieces: numpy.typing.ArrayLike, groups: typing.Any = None, group_count: typing.Any = None) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    Certified max |p| over [0, 1] of Bernstein pieces (count, degree + 1), degree 0..7, per group:
    groups (count,) integers (None: each piece its own group), group_count (default max + 1).
    Returns (bound, lower), each (group_count,) in the unit of p: bound is never below the true
    maximum, lower is attained, bound <= lower (1 + CERTIFIED_RELATIVE_TOLERANCE) + 1e-15 (a
    floor for rounding noise). Empty groups: 0.
    """
def certified_range(pieces: numpy.typing.ArrayLike, groups: typing.Any = None, group_count: typing.Any = None) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    Certified range of Bernstein pieces (count, degree + 1), degree 0..7, per group (as
    certified_max_abs): (lowest, highest), each (group_count,) in the unit of p, with every piece of
    the group within [lowest, highest] over [0, 1], each end within CERTIFIED_RELATIVE_TOLERANCE of
    the group's coefficient span of a value attained. Empty groups: (inf, -inf).
    """
def distinct_waypoints(waypoints: numpy.typing.ArrayLike, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> list[int]:
    """
    The rows of waypoints (M, n) [rad] kept when consecutive duplicates are merged: row 0, then every
    row with some joint more than tolerance [rad] (>= 0; default DUPLICATE_TOLERANCE) from the last
    row kept. The one rule of Task.from_joint_path and timejerk.io.joint_path.clean_joint_path.
    Returns the kept row indices, increasing (empty for M = 0).
    """
def free_motion(state: numpy.typing.ArrayLike, target: numpy.typing.ArrayLike, vmax: numpy.typing.ArrayLike, amax: numpy.typing.ArrayLike, jmax: typing.Any = None, degree: typing.SupportsInt | typing.SupportsIndex = 7, options: FreeMotionOptions = ...) -> FreeMotion:
    """
    The time-optimal free motion from state (4..7, n) (rows q [rad], q' [rad/s], q'' [rad/s^2],
    q''' [rad/s^3], then optionally q^(4..6) [rad/s^r], 0 when not given) to target (n,) [rad] at rest, nothing but vmax [rad/s], amax [rad/s^2] and
    jmax [rad/s^3] (scalars or (n,); jmax None: no jerk limit) constraining it, as the knots of a
    spline of `degree` (3, 5, 7): per joint the jerk-limited time-optimal profile (a faster joint
    arrives early and rests), smoothed by a B-spline kernel of degree - 3 boxes, which keeps every
    limit and makes it a spline of that degree through its values at the returned knots, starting
    at the state's derivatives exactly (every row given, up to the spline's degree - 1). Error when no profile exists from the state.
    """
def hermite_bernstein(h: numpy.typing.ArrayLike, start: numpy.typing.ArrayLike, end: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Bernstein coefficients (count, 2m+2) on [0, 1] of the degree-(2m+1) polynomials matching the
    value and time derivatives 0..m at both ends of intervals of length h (count,) [s]: start, end
    (count, m+1) [unit/s^r], m in 0..3 (the quintic of a position, velocity, acceleration: m = 2).
    """
def line_limits(direction: numpy.typing.ArrayLike, vmax: typing.Any, amax: typing.Any, jmax: typing.Any = None) -> tuple[float, float, typing.Any]:
    """
    Limits of the line parameter s of q = w + direction s, s in [0, 1]: (v, a, j or None) [1/s,
    1/s^2, 1/s^3], the largest with |direction_j| s^(r) within every joint's limit (min over the
    moving joints of limit_j / |direction_j|). ValueError for a zero direction.
    """
def optimal_duration(distance: typing.SupportsFloat | typing.SupportsIndex, v: typing.SupportsFloat | typing.SupportsIndex, a: typing.SupportsFloat | typing.SupportsIndex, j: typing.SupportsFloat | typing.SupportsIndex | None = None) -> float:
    """
    The minimum rest-to-rest duration [s] of a 1-DoF move over distance under v, a and j (None:
    bang-bang in the acceleration, the limit of the S-curve as j grows).
    """
def optimize(task: Task, options: PlanOptions, callback: typing.Any = None) -> Result:
    """
    The engine behind timejerk.optimize: minimise task's time-jerk objective over dt in
    [box_lo, box_hi] x the uniform interval with options.swarm (its method set from options.method),
    or return the uniform baseline. callback(iteration, best, mean) runs once per iteration with the
    GIL; a falsy return cancels; Ctrl-C raises KeyboardInterrupt within one iteration.
    A joint-space task with knots "auto" whose corners are not chosen yet (Task.corner_choice is
    None) gets its corners chosen, whatever the method (corner rounds: at path_tolerance > 0
    corners are passed without stopping where the certified deviation stays within it; "uniform"
    times each round's layout by its baseline); the result's task records the choice
    (Task.flowing_corners), and a task whose corners are chosen is planned as it is.
    Time alone (b = 0) of a joint-space task by method sqp with the automatic algorithm and no
    start: from LAGRANGIAN_BESIDE_INTERVALS intervals the lagrangian engine alone (with torque
    limits from LAGRANGIAN_MIN_INTERVALS, from LAGRANGIAN_BESIDE_INTERVALS the better of it and
    SLSQP), below the better of AUGLAG+LBFGS and SLSQP (each from the baseline; no engine wins
    everywhere on short joint paths).
    """
def path_deviation(spline: JointSpline, waypoint_indices: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-06, atol: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> PathDeviation:
    """
    Certified deviation of the JointSpline from the polyline through its knots waypoint_indices (M,)
    (strictly increasing, 0 .. N): between waypoints i and i+1 the Euclidean distance in joint
    space [rad] from q(t) to the segment [w_i, w_{i+1}], bounded over continuous time by the convex
    hulls of the Bernstein pieces with de Casteljau halving (never below the true maximum, at most
    rtol relative plus atol [rad] above it).
    """
def reach_bounds(robot: Robot) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    (n,) the constants C_j [m] of the certified Cartesian deviation: |dp/dq_j| <= C_j and
    |d2p/dq_j dq_k| <= C_max(j,k) for the flange position p in every configuration (revolute: the
    summed link offsets beyond joint j and the travel of prismatic joints beyond it; prismatic: 1).
    """
def rest_layout(waypoints: numpy.typing.ArrayLike, vmax: typing.Any, amax: typing.Any, jmax: typing.Any = None, degree: typing.SupportsInt | typing.SupportsIndex = 7) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], list[int], list[int]]:
    """
    The knot layout of the polyline waypoints (M, n) [rad] (no consecutive duplicates) with a rest
    knot at every corner, each straight stretch timed alone (its knots on its smoothed S-curve, ~200
    per stretch, the times scaled onto the 1-DoF spline's certified limits): (knots (K+1, n) [rad],
    times (K+1,) [s] within vmax, amax, jmax (n,), rest (K+1,) flags, waypoint_indices (M,)). The
    layout of Task.from_joint_path(knots="auto"); timejerk.knots.rest_layout presents it.
    """
def sqp_minimize(objective: TimeJerkObjective, start: numpy.typing.ArrayLike, options: SqpOptions = ...) -> SqpResult:
    """
    Minimises objective's fitness over dt from `start` (N,) [s] with NLopt and the exact
    adjoint gradients: variables log dt in [box_lo, box_hi] x reference_interval, one constraint per
    segment and limited quantity (peak/limit - 1 + margin <= 0). The result is the best certified-
    feasible iterate (never worse than a feasible start). Deterministic; releases the GIL.
    """
def straight_stretches(waypoints: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.f_contiguous"]) -> list[tuple[int, int]]:
    """
    (first, last) waypoint indices of the maximal straight runs of segments of waypoints (M, n)
    [rad] that keep their direction (a corner or a reversal ends a run; turning below 1e-9 rad).
    """
def stretch_layout(waypoints: numpy.typing.ArrayLike, vmax: typing.Any, amax: typing.Any, jmax: typing.Any = None, knots_per_stretch: typing.SupportsInt | typing.SupportsIndex = 24, flowing: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = [], corner_offset: typing.Any = None) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], list[int], list[int]]:
    """
    The knot layout of the polyline waypoints (M, n) [rad] (no consecutive duplicates) that the
    optimiser times: each group of straight stretches between rest knots shares knots_per_stretch
    intervals (KNOTS_PER_STRETCH), placed evenly in time along each stretch's time-optimal profile,
    the waypoints among them; corners rest except the waypoint indices in flowing, around which
    knots at corner_offset (M,) [rad] (0: none) confine the curve. Returns (knots (K+1, n) [rad],
    times (K+1,) [s] (the profiles' baseline), rest (K+1,) flags, waypoint_indices (M,)).
    timejerk.knots.layout presents it; Task.from_joint_path(knots="auto") uses it when b > 0 or
    with torque limits.
    """
def time_optimal_duration(p0: typing.SupportsFloat | typing.SupportsIndex, v0: typing.SupportsFloat | typing.SupportsIndex, a0: typing.SupportsFloat | typing.SupportsIndex, p1: typing.SupportsFloat | typing.SupportsIndex, vmax: typing.SupportsFloat | typing.SupportsIndex, amax: typing.SupportsFloat | typing.SupportsIndex, jmax: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    One joint's jerk-limited time-optimal duration [s] from position p0 [rad], velocity v0 [rad/s]
    and acceleration a0 [rad/s^2] to p1 [rad] at rest under vmax, amax, jmax (the profile that
    free_motion smooths).
    """
def tool_acceleration(jacobian: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], qdd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    (3,) the flange acceleration p'' [m/s^2] (base frame) from the geometric Jacobian (6, n)
    (Robot.jacobian at q), the joint rates qd (n,) [rad/s] and accelerations qdd (n,) [rad/s^2]:
    J_v qdd + sum_ab (J_w,min(a,b) x J_v,max(a,b)) qd_a qd_b, exact.
    """
def tool_acceleration_bound(robot: Robot, spline: JointSpline, relative_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.001) -> ToolAccelerationBound:
    """
    The certified peak tool (flange) acceleration |p''(t)| [m/s^2] of the JointSpline on `robot`:
    |p''(c)| + r |p'''|max per sub-interval (|p'''|max from the Bernstein hulls and reach_bounds),
    halved until within relative_tolerance of the largest value found.
    """
def tool_speed_bound(robot: Robot, spline: JointSpline, relative_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.001) -> ToolSpeedBound:
    """
    The certified peak tool (flange) speed |J_v(q(t)) q'(t)| [m/s] of the JointSpline on `robot`:
    a first-order bound |v(c)| + r |p''|max per sub-interval (|p''|max from the Bernstein hulls of
    q', q'' and reach_bounds), halved until within relative_tolerance of the largest speed found.
    """
def tool_speed_range(robot: Robot, spline: JointSpline, t0: typing.SupportsFloat | typing.SupportsIndex, t1: typing.SupportsFloat | typing.SupportsIndex, tolerance: typing.SupportsFloat | typing.SupportsIndex) -> ToolSpeedRange:
    """
    The certified lowest and highest tool (flange) speed |J_v(q(t)) q'(t)| [m/s] of the JointSpline
    on `robot` over the window [t0, t1] [s] (0 <= t0 <= t1 <= T): a second-order enclosure from
    both sides per sub-interval (the velocity and the exact acceleration at its centre, a jerk bound
    from the Bernstein hulls of q', q'', q''' and reach_bounds), halved until within `tolerance`
    [m/s] (> 0) of the extremes found at evaluated points.
    """
CERTIFIED_RELATIVE_TOLERANCE: float = 1e-06
CORNER_ROUNDS: int = 6
DEFAULT_PATH_TOLERANCE: float = 0.01
DUPLICATE_TOLERANCE: float = 1e-12
END_STEP_TOLERANCE: float = 1e-09
JOINT_PATH_MAX_JOINT_STEP: float = 1.5707963267948966
KNOTS_PER_STRETCH: int = 24
LAGRANGIAN_BESIDE_INTERVALS: int = 48
LAGRANGIAN_MIN_INTERVALS: int = 120
LAGRANGIAN_TIME_ALONE_INTERVALS: int = 48
PATH_TOLERANCE_ROUNDING: float = 1e-09
PROCESS_RIPPLE: float = 0.01
REST_LAYOUT_CORNERS: int = 20
__version__: str
