// The task domain: timejerk.Task (the planning task and its waypoints). Its keyword settings
// are read in bind_task_settings.cpp, its knot-layout members (rest, knots, corners,
// flowing_corners, with_corners, ...) are bound in bind_task_layout.cpp. The plan domain's
// Trajectory, check and planner are bound in bind_plan.cpp. Task files are read and written by
// timejerk.taskfile (load_task, dump_task): the core does not know the layer above it.
#include "bind_common.hpp"
#include "bind_dynamics.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/task/task.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <cstdint>
#include <vector>

namespace timejerk::bindings {

void bind_knot_layout(py::module_& m);  // bind_task_layout.cpp
// The Task's knot-layout members (bind_task_layout.cpp).
void bind_task_layout_members(py::class_<Task>& task);
// Sets the TaskSettings field `name` from a Python value (bind_task_settings.cpp).
void set_setting(TaskSettings& s, const std::string& name, const py::handle& value);

namespace {

// `value` as a T, or ValueError "robot must be a timejerk.Robot, got 5" (a bare cast would
// raise RuntimeError "Unable to cast").
template <typename T>
T cast_or_raise(const py::handle& value, const std::string& name, const char* type) {
  if (!py::isinstance<T>(value))
    argument_error(name, "", "must be a ", type, ", got ", short_repr(value));
  return value.cast<T>();
}

// "auto" or "waypoints" (ValueError naming knots otherwise).
KnotPlacement to_knots(const py::handle& value) {
  if (py::isinstance<py::str>(value)) {
    const auto name = value.cast<std::string>();
    if (name == "auto") return KnotPlacement::automatic;
    if (name == "waypoints") return KnotPlacement::waypoints;
  }
  argument_error("knots", "", "must be 'auto' or 'waypoints', got ", short_repr(value));
}

py::object optional_vector(const std::optional<Eigen::VectorXd>& v) {
  return v ? py::cast(*v) : py::none();
}

Task make_task(const Robot& robot, const Path& path, const py::handle& initial_configuration,
               const py::kwargs& settings) {
  TaskSettings s;
  for (const auto& [key, value] : settings) set_setting(s, key.cast<std::string>(), value);
  Eigen::VectorXd q0 = to_vector(initial_configuration, "initial_configuration", robot.dof());
  py::gil_scoped_release release;
  return Task(robot, path, std::move(q0), std::move(s));
}

// "Task(robot, path, initial_configuration, *, intervals=100, ...)": the defaults read from
// TaskSettings, their only source.
std::string task_signature() {
  const TaskSettings d;
  const auto f = [](double v) { return float_repr(v); };
  return concat("Task(robot, path, initial_configuration, *, intervals=", d.intervals,
                ", duration=", f(d.duration), ", accel_fraction=", f(d.accel_fraction),
                ",\n     jerk_fraction=", f(d.jerk_fraction), ", vmax=", f(d.vmax[0]),
                ", amax=", f(d.amax[0]), ", jmax=None, a=", f(d.a), ", b=", f(d.b),
                ", degree=", d.degree, ",\n     max_joint_step=", f(d.max_joint_step),
                ", position_limits=None)");
}

// Task.from_joint_path: vmax defaults to the robot's URDF velocity limits; amax is required
// (a URDF has no acceleration limits).
Task make_joint_task(const ArrayLike& waypoints, const py::object& robot,
                     const py::object& joint_names, const py::object& duration,
                     const py::object& times, const py::object& rest,
                     const py::object& waypoint_indices, const py::object& knots,
                     const py::kwargs& settings) {
  const KnotPlacement placement = to_knots(knots);
  Eigen::MatrixXd q = to_matrix(waypoints, "waypoints");
  std::vector<unsigned char> flags = to_flags(rest, "rest", q.rows());
  std::vector<int> indices;
  if (!waypoint_indices.is_none()) {
    const Eigen::VectorXd v = to_vector(waypoint_indices, "waypoint_indices");
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (!(v[i] >= 0 && v[i] < static_cast<double>(q.rows())) || v[i] != std::floor(v[i]))
        argument_error("waypoint_indices", concat("[", i, "]"), "must be a row index in [0, ",
                       q.rows(), "), got ", v[i]);
      indices.push_back(static_cast<int>(v[i]));
    }
  }
  std::optional<Robot> r;
  if (!robot.is_none()) r = cast_or_raise<Robot>(robot, "robot", "timejerk.Robot or None");
  std::vector<std::string> names;
  if (!joint_names.is_none()) {
    if (py::isinstance<py::str>(joint_names) || !py::isinstance<py::sequence>(joint_names))
      argument_error("joint_names", "", "must be a list of names or None, got ",
                     short_repr(joint_names));
    for (const auto& name : joint_names) {
      if (!py::isinstance<py::str>(name) || name.cast<std::string>().empty())
        argument_error("joint_names", "", "must be non-empty strings, got ", short_repr(name));
      names.push_back(name.cast<std::string>());
    }
  }
  TaskSettings s;
  s.max_joint_step = std::numeric_limits<double>::infinity();  // a joint path's steps are the user's
  bool has_vmax = false, has_amax = false;
  for (const auto& [key, value] : settings) {
    const auto name = key.cast<std::string>();
    if (name == "intervals")
      argument_error("intervals", "", "is not a setting of a joint-space task (its waypoints "
                     "give N)");
    set_setting(s, name, value);
    has_vmax |= name == "vmax";
    has_amax |= name == "amax";
  }
  if (!has_vmax) {
    if (!r || !r->velocity_limits().allFinite())
      argument_error("vmax", "", "is required [rad/s]: ",
                     r ? concat("robot ", r->name(), " has no velocity limit for every joint")
                       : std::string("no robot given"));
    s.vmax = r->velocity_limits();
  }
  if (!has_amax)
    argument_error("amax", "", "is required for a joint-space task [rad/s^2] (a URDF has no "
                   "acceleration limits)");
  std::optional<double> T;
  if (!duration.is_none()) T = to_double(duration, "duration");
  std::optional<Eigen::VectorXd> t;
  if (!times.is_none()) t = to_vector(times, "times", q.rows());
  py::gil_scoped_release release;
  return Task::from_joint_path(std::move(q), std::move(r), std::move(s), std::move(names), T,
                               std::move(t), std::move(flags), std::move(indices), placement);
}

void bind_task_class(py::module_& m) {
  py::class_<Task> task(m, "Task", R"doc(
An immutable planning task: a robot, a Cartesian path, the S-curve time scale that samples it at
N + 1 uniform times, the joint limits, the fitness weights and the spline degree. Construction
solves the joint waypoints by IK with branch continuity (each waypoint is the solution closest to
the previous one; the first, the one closest to initial_configuration) and caches them.

Raises ValueError for malformed settings and timejerk.UnreachableError when a waypoint cannot be
reached, lies outside the joint position limits, or jumps more than max_joint_step [rad] from its
neighbour (a singularity or a branch change on the way); the message names the waypoint index,
the joint and the jump, and the error's fields waypoint, joint and segment give them 0-based.
)doc");
  task.def(py::init([](const Robot& robot, const Path& path, const ArrayLike& q0,
                       const py::kwargs& settings) {
             return make_task(robot, path, q0, settings);
           }),
           py::arg("robot"), py::arg("path"), py::arg("initial_configuration"),
           (task_signature() + R"doc(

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
)doc")
               .c_str())
      .def_static("from_joint_path", &make_joint_task, py::arg("waypoints"),
                  py::arg("robot") = py::none(), py::arg("joint_names") = py::none(),
                  py::arg("duration") = py::none(), py::arg("times") = py::none(),
                  py::arg("rest") = py::none(), py::arg("waypoint_indices") = py::none(),
                  py::arg("knots") = "waypoints", R"doc(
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
)doc")
      .def_static("paper", [] { py::gil_scoped_release release; return Task::paper(); },
                  R"doc(
The paper's experiment on our own path: UR10, N = 100, T_uniform = 20 s, vmax = 1 rad/s,
amax = 2 rad/s^2 on every joint, a = 0.9, b = 0.1, degree 7. The path is a glue bead laid over a
step on a table (z = 0.10 m in the UR10 base frame): a 0.15 m line along +x from
(0.45, -0.56, 0.10); a horizontal 90 deg left corner of radius 0.25 m; a vertical arc of radius
0.45 m climbing 30 deg; a 0.20 m line up the ramp; a vertical arc levelling out on the step
(z = 0.32 m); a horizontal 90 deg left corner of radius 0.25 m, ending at (0.60, 0.56, 0.32)
heading -x. The nozzle stays normal to the surface and yaws 45 deg through each corner.
Length 1.607 m, cruise speed 0.107 m/s; the uniform trajectory is feasible with its peak joint
acceleration at about two thirds of amax.
)doc")
      .def("replace",
           [](const Task& task, const py::kwargs& changes) {
             std::optional<Robot> robot;
             std::optional<Path> path;
             std::optional<Eigen::VectorXd> q0;
             TaskSettings s = task.settings();
             for (const auto& [key, value] : changes) {
               const auto name = key.cast<std::string>();
               if (name == "robot")
                 robot = cast_or_raise<Robot>(value, name, "timejerk.Robot");
               else if (name == "path")
                 path = cast_or_raise<Path>(value, name, "timejerk.Path");
               else if (name == "initial_configuration") q0 = to_vector(value, name);
               else set_setting(s, name, value);
             }
             py::gil_scoped_release release;
             if ((robot || path || q0) && !task.has_path())
               argument_error(robot ? "robot" : path ? "path" : "initial_configuration", "",
                              "cannot be replaced in a joint-space task: build another with "
                              "Task.from_joint_path");
             if (robot || path || q0)
               return Task(robot ? *robot : task.robot(), path ? *path : task.path(),
                           q0 ? *q0 : task.initial_configuration(), s);
             return task.with_settings(s);
           },
           R"doc(
A copy with the given fields changed (like dataclasses.replace): robot, path,
initial_configuration, or any setting of the constructor. The waypoints are re-solved only when
the geometry or the sampling changed (robot, path, initial_configuration, intervals, duration,
accel_fraction, jerk_fraction, max_joint_step).
)doc")
      .def("with_start_knots", &Task::with_start_knots, py::arg("fractions"),
           "A joint-space task with knots 'waypoints': a copy with knots inserted into its first "
           "interval at `fractions` (increasing in (0, 1)) of it, on the line between its first "
           "two waypoints (and their times), none of the user's waypoints: the free knots of a "
           "full start state (start_higher), whose positions the spline solves. ValueError for "
           "another task or fractions out of order or range.")
      .def_property_readonly(
          "robot", [](const Task& t) { return t.has_robot() ? py::cast(t.robot()) : py::none(); },
          "The robot (None for a joint-space task without one).")
      .def_property_readonly(
          "path", [](const Task& t) { return t.has_path() ? py::cast(t.path()) : py::none(); },
          "The Cartesian path (None for a joint-space task).")
      .def_property_readonly("joint_names", &Task::joint_names,
                             "(n,) joint names (the robot's, or given to from_joint_path).")
      .def_property_readonly("initial_configuration", &Task::initial_configuration,
                             "(n,) the IK seed of the first waypoint [rad] (joint-space: the "
                             "first waypoint).")
      .def_property_readonly("dof", &Task::dof, "n, joints.")
      .def_property_readonly("intervals", [](const Task& t) { return t.settings().intervals; },
                             "N, the number of time intervals (N + 1 waypoints).")
      .def_property_readonly(
          "tolerance",
          [](const Task& t) -> py::object {
            return t.settings().tolerance ? py::cast(*t.settings().tolerance) : py::none();
          },
          "Largest certified distance of FK(q(t)) from the path [m], or None. With one (and "
          "intervals not given) optimize() picks the smallest N that meets it.")
      .def_property_readonly(
          "orientation_tolerance",
          [](const Task& t) -> py::object {
            return t.settings().orientation_tolerance
                       ? py::cast(*t.settings().orientation_tolerance)
                       : py::none();
          },
          "Largest certified orientation deviation from the path [rad], or None.")
      .def_property_readonly(
          "tool_speed_max",
          [](const Task& t) -> py::object {
            return t.settings().tool_speed_max ? py::cast(*t.settings().tool_speed_max)
                                               : py::none();
          },
          "Tool (flange) speed limit [m/s], or None: planner constraint rows at tool_samples "
          "points per interval, certified over continuous time by check().")
      .def_property_readonly(
          "tool_acceleration_max",
          [](const Task& t) -> py::object {
            return t.settings().tool_acceleration_max
                       ? py::cast(*t.settings().tool_acceleration_max)
                       : py::none();
          },
          "Tool (flange) acceleration limit [m/s^2], or None: planner constraint rows at "
          "tool_samples points per interval, certified over continuous time by check().")
      .def_property_readonly(
          "process_bands",
          [](const Task& t) {
            py::list out;
            if (t.tool_speed())
              for (const ProcessBand& b : t.tool_speed()->bands())
                out.append(py::make_tuple(b.segment, b.first, b.last, b.speed));
            return out;
          },
          "The process segments (Line/Arc speed=) as planned: a list of (segment, first, last, "
          "speed), the 0-based segment, the intervals first..last (inclusive) that cover it, "
          "held at speed [m/s] within +-1 %; empty without process segments.")
      .def_property_readonly(
          "tool_samples", [](const Task& t) { return t.settings().tool_samples; },
          "Samples per interval of the tool-speed rows.")
      .def_property_readonly(
          "intervals_fixed", [](const Task& t) { return t.settings().intervals_fixed; },
          "intervals was given: a tolerance is then certified and reported, not used to "
          "choose N.")
      .def_property_readonly("duration", [](const Task& t) { return t.settings().duration; },
                             "T_uniform, the duration of the S-curve time scale [s].")
      .def_property_readonly("accel_fraction",
                             [](const Task& t) { return t.settings().accel_fraction; },
                             "S-curve acceleration phase / duration [-].")
      .def_property_readonly("jerk_fraction",
                             [](const Task& t) { return t.settings().jerk_fraction; },
                             "S-curve jerk phase / acceleration phase [-].")
      .def_property_readonly("start_state", [](const Task& t) {
             const RowMatrixXd& b = t.boundary().start;
             return b.size() ? Eigen::MatrixXd(b) : Eigen::MatrixXd::Zero(3, t.dof());
           }, "(3, n) the joint state at the start: velocity [rad/s], acceleration [rad/s^2], "
              "jerk [rad/s^3] (zero at rest; the start_velocity, start_acceleration and "
              "start_jerk settings).")
      .def_property_readonly("end_state", [](const Task& t) {
             const RowMatrixXd& b = t.boundary().end;
             return b.size() ? Eigen::MatrixXd(b) : Eigen::MatrixXd::Zero(3, t.dof());
           }, "(3, n) the joint state at the end, rows as start_state (the end_velocity, "
              "end_acceleration and end_jerk settings).")
      .def_property_readonly("start_higher", [](const Task& t) -> py::object {
             const RowMatrixXd& h = t.boundary().start_higher;
             if (h.size() == 0) return py::none();
             return py::cast(Eigen::MatrixXd(h));
           }, "(m, n) the start's derivatives m+1..2m [rad/s^r] (degree 2m+1; the start_higher "
              "setting: knots 1..m are then free knots), or None.")
      .def_property_readonly("moving", [](const Task& t) { return !t.boundary().rest(); },
                             "True when a start or end state is not rest.")
      .def_property_readonly("start_path_motion", [](const Task& t) {
             const PathMotion& m = t.start_motion();
             return Eigen::Matrix<double, 5, 1>(m.speed, m.acceleration, m.across,
                                                m.turn_across, m.acceleration_across);
           }, "(5,) a Cartesian task's start state along its path: the tool's speed along the "
              "tangent s' [m/s] (where its time scale starts), acceleration s'' [m/s^2], speed "
              "across the path [m/s], turn away from the path's orientation [rad/s], "
              "acceleration across the path beyond its centripetal s'^2 / r [m/s^2]; zero at "
              "rest and for a joint-space task.")
      .def_property_readonly("end_path_motion", [](const Task& t) {
             const PathMotion& m = t.end_motion();
             return Eigen::Matrix<double, 5, 1>(m.speed, m.acceleration, m.across,
                                                m.turn_across, m.acceleration_across);
           }, "(5,) the same for the end state.")
      .def_property_readonly("vmax", &Task::vmax, "(n,) joint velocity limits [rad/s].")
      .def_property_readonly("amax", &Task::amax, "(n,) joint acceleration limits [rad/s^2].")
      .def_property_readonly("jmax", [](const Task& t) { return optional_vector(t.jmax()); },
                             "(n,) joint jerk limits [rad/s^3], or None.")
      .def_property_readonly("position_limits", &Task::position_limits,
                             "(n, 2) the position limits that apply [rad]: the tighter of the "
                             "robot's and the position_limits setting, +-inf where neither has "
                             "one.")
      .def_property_readonly(
          "torque_max",
          [](const Task& t) -> py::object {
            return t.torque() ? py::cast(t.torque_max()) : py::none();
          },
          "(n,) joint torque limits used [N m] (the robot's effort limits when set to "
          "'robot'), or None without torque limits. Checked by the planners at torque_samples "
          "points per interval, each interval's peak refined between them; not certified.")
      .def_property_readonly(
          "payload", [](const Task& t) { return t.settings().dynamics.payload; },
          "The Payload at the flange of the torque limits.")
      .def_property_readonly(
          "gravity", [](const Task& t) { return Eigen::Vector3d(t.settings().dynamics.gravity); },
          "(3,) gravity in the base frame [m/s^2] of the torque limits.")
      .def_property_readonly(
          "viscous",
          [](const Task& t) {
            if (!t.torque()) return optional_vector(std::nullopt);
            return optional_vector(t.torque()->dynamics().settings().viscous);
          },
          "(n,) viscous friction [N m s/rad] of the torque limits (empty: none), or None.")
      .def_property_readonly(
          "coulomb",
          [](const Task& t) {
            if (!t.torque()) return optional_vector(std::nullopt);
            return optional_vector(t.torque()->dynamics().settings().coulomb);
          },
          "(n,) Coulomb friction [N m] of the torque limits (empty: none), or None.")
      .def_property_readonly(
          "torque_samples", [](const Task& t) { return t.settings().torque_samples; },
          "Samples per interval of the torque constraint.")
      .def_property_readonly("a", [](const Task& t) { return t.settings().a; },
                             "Weight of the total time T in the fitness.")
      .def_property_readonly("b", [](const Task& t) { return t.settings().b; },
                             "Weight of the jerk measure J in the fitness.")
      .def_property_readonly("degree", [](const Task& t) { return t.settings().degree; },
                             "Degree of the joint splines (3, 5 or 7).")
      .def_property_readonly("max_joint_step",
                             [](const Task& t) { return t.settings().max_joint_step; },
                             "Largest joint change between neighbouring waypoints [rad].")
      .def_property_readonly(
          "time_scale",
          [](const Task& t) { return t.has_path() ? py::cast(t.time_scale()) : py::none(); },
          "The paper's S-curve s(t) over the path length and duration (None for a joint-space "
          "task). A Cartesian task with a moving end samples a scale from its path speeds "
          "instead (start_path_motion; arc_lengths holds the samples).")
      .def_property_readonly("uniform_dt", &Task::uniform_dt,
                             "(N,) the baseline dt, summing to duration [s]: all equal to "
                             "duration / N (joint-space: the S-curve over the waypoints).")
      .def_property_readonly("times", &Task::times,
                             "(N+1,) baseline times: cumulative uniform_dt from 0 [s].")
      .def_property_readonly(
          "arc_lengths",
          [](const Task& t) { return t.has_path() ? py::cast(t.arc_lengths()) : py::none(); },
          "(N+1,) arc lengths s(t_i) of the waypoints [m] (None for a joint-space task).")
      .def_property_readonly("waypoints", &Task::waypoints, "(N+1, n) joint waypoints [rad].");
  // The knot layout's members (rest, knots, corners, flowing_corners, ...): bind_task_layout.cpp.
  bind_task_layout_members(task);
  task.def_property_readonly("objective", &Task::objective,
                             "The TimeJerkObjective of these waypoints, limits, weights, degree.")
      .def("__copy__", [](const Task& t) { return t; })
      .def("__deepcopy__", [](const Task& t, const py::dict&) { return t; }, py::arg("memo"))
      .def("__repr__", [](const Task& t) {
        if (!t.has_path())
          return concat("Task(joint path of ", t.waypoints().rows(), " waypoints x ", t.dof(),
                        " joints, robot=", t.has_robot() ? t.robot().name() : "None",
                        ", duration=", t.settings().duration, ", degree=", t.settings().degree,
                        ")");
        return concat("Task(robot=", t.robot().name(), ", path=", t.path().segments().size(),
                      " segments / ", t.path().length(), " m, intervals=", t.settings().intervals,
                      ", duration=", t.settings().duration, ", degree=", t.settings().degree, ")");
      });
}

}  // namespace

void bind_task(py::module_& m) {
  m.attr("JOINT_PATH_MAX_JOINT_STEP") = kJointPathMaxJointStep;  // [rad], joint-space default
  m.attr("DUPLICATE_TOLERANCE") = kDuplicateTolerance;  // [rad], held waypoints merged
  m.attr("PROCESS_RIPPLE") = kProcessRipple;  // [-], the process speed band (Line/Arc speed=)
  m.def(
      "distinct_waypoints",
      [](const ArrayLike& waypoints, double tolerance) {
        const Eigen::MatrixXd q = to_matrix(waypoints, "waypoints", -1, -1);
        const std::vector<Eigen::Index> keep = distinct_waypoints(q, tolerance);
        return std::vector<std::int64_t>(keep.begin(), keep.end());
      },
      py::arg("waypoints"), py::arg("tolerance") = kDuplicateTolerance, R"doc(
The rows of waypoints (M, n) [rad] kept when consecutive duplicates are merged: row 0, then every
row with some joint more than tolerance [rad] (>= 0; default DUPLICATE_TOLERANCE) from the last
row kept. The one rule of Task.from_joint_path and timejerk.io.joint_path.clean_joint_path.
Returns the kept row indices, increasing (empty for M = 0).
)doc");
  bind_knot_layout(m);
  bind_task_class(m);
}

}  // namespace timejerk::bindings
