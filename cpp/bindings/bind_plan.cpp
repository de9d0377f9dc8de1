// The plan domain: timejerk.Trajectory with its samples (TrajectorySamples) and check
// (TrajectoryCheck), the planner behind timejerk.optimize (PlanOptions, Result, _core.optimize)
// the joint-space path deviation (PathDeviation, _core.path_deviation) and the certified
// Cartesian deviation (CartesianDeviation, _core.cartesian_deviation).
#include "bind_common.hpp"
#include "bind_optimize.hpp"
#include "bind_optimize_options.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/plan/cartesian_deviation.hpp"
#include "timejerk/plan/check.hpp"
#include "timejerk/plan/corner_rounding.hpp"
#include "timejerk/plan/free_motion.hpp"
#include "timejerk/plan/path_deviation.hpp"
#include "timejerk/plan/planner.hpp"
#include "timejerk/task/task.hpp"

#include <string>
#include <vector>

namespace timejerk::bindings {

void bind_tool_bounds(py::module_& m);  // bind_plan_tool.cpp

namespace {

py::array_t<double> vector_array(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

void bind_trajectory(py::module_& m) {
  py::class_<CartesianDeviation>(m, "CartesianDeviation",
                                 "What cartesian_deviation found: the executed tool path "
                                 "FK(q(t)) against the task's path, certified over continuous "
                                 "time.")
      .def_readonly("position", &CartesianDeviation::position,
                    "Certified max distance of FK(q(t)) from the path [m].")
      .def_readonly("position_attained", &CartesianDeviation::position_attained,
                    "The largest distance at an evaluated point [m] (a lower bound).")
      .def_readonly("position_time", &CartesianDeviation::position_time,
                    "Time of position_attained [s].")
      .def_readonly("orientation", &CartesianDeviation::orientation,
                    "Certified max rotation angle from the path's orientation [rad].")
      .def_readonly("orientation_attained", &CartesianDeviation::orientation_attained,
                    "The largest orientation deviation at an evaluated point [rad].")
      .def_readonly("orientation_time", &CartesianDeviation::orientation_time,
                    "Time of orientation_attained [s].")
      .def_readonly("evaluations", &CartesianDeviation::evaluations,
                    "Forward-kinematics evaluations made.")
      .def("__repr__", [](const CartesianDeviation& d) {
        return concat("CartesianDeviation(position=", d.position, ", orientation=",
                      d.orientation, ")");
      });
  m.attr("END_STEP_TOLERANCE") = kEndStepTolerance;
  m.attr("PATH_TOLERANCE_ROUNDING") = kPathToleranceRounding;  // [rad]
  py::class_<TrajectorySamples>(m, "TrajectorySamples",
                                "A trajectory sampled at a fixed rate (Trajectory.sample).")
      .def_readonly("t", &TrajectorySamples::t, "(m,) sample times [s].")
      .def_readonly("q", &TrajectorySamples::q, "(m, n) joint positions [rad].")
      .def_readonly("qd", &TrajectorySamples::qd, "(m, n) joint velocities [rad/s].")
      .def_readonly("qdd", &TrajectorySamples::qdd, "(m, n) joint accelerations [rad/s^2].")
      .def_readonly("qddd", &TrajectorySamples::qddd, "(m, n) joint jerks [rad/s^3].")
      .def("__len__", [](const TrajectorySamples& s) { return s.t.size(); });

  py::class_<TrajectoryCheck>(m, "TrajectoryCheck",
                                  "What Trajectory.check found (the check made before every export).")
      .def_readonly("rate_hz", &TrajectoryCheck::rate_hz, "Sampling rate [Hz].")
      .def_readonly("sampled_max_velocity", &TrajectoryCheck::sampled_max_velocity,
                    "(n,) max |q'| over the samples [rad/s].")
      .def_readonly("sampled_max_acceleration", &TrajectoryCheck::sampled_max_acceleration,
                    "(n,) max |q''| over the samples [rad/s^2].")
      .def_readonly("sampled_max_jerk", &TrajectoryCheck::sampled_max_jerk,
                    "(n,) max |q'''| over the samples [rad/s^3].")
      .def_readonly("certified", &TrajectoryCheck::certified,
                    "The Evaluation at dt: maxima certified over continuous time.")
      .def_readonly("end_acceleration_step", &TrajectoryCheck::end_acceleration_step,
                    "(n,) max |q''| at t = 0 and T [rad/s^2]: a step from rest (unbounded jerk; "
                    "nonzero for degree 3, whose spline clamps only the velocity).")
      .def_readonly("position_range", &TrajectoryCheck::position_range,
                    "(n, 2) certified lowest and highest position per joint over [0, T] [rad].")
      .def_readonly("position_limits", &TrajectoryCheck::position_limits,
                    "(n, 2) the position limits checked [rad] (Task.position_limits).")
      .def_readonly("within_position_limits", &TrajectoryCheck::within_position_limits,
                    "position_range lies within position_limits (part of within_limits).")
      .def_readonly("within_limits", &TrajectoryCheck::within_limits,
                    "Every limit of the task holds: the certified maxima (hence every sample) "
                    "within vmax, amax (and jmax), position_range within position_limits and, "
                    "with a jmax, end_acceleration_step is 0 (a step is an unbounded jerk).")
      .def_readonly("certified_deviation", &TrajectoryCheck::certified_deviation,
                    "A Cartesian task: the CartesianDeviation of FK(q(t)) from the path, "
                    "certified over continuous time (zero for a joint-space task).")
      .def_readonly("within_tolerance", &TrajectoryCheck::within_tolerance,
                    "certified_deviation within the task's tolerance and orientation_tolerance "
                    "(True without them; part of within_limits).")
      .def_readonly("tool_speed", &TrajectoryCheck::tool_speed,
                    "With a robot: the certified peak tool speed (ToolSpeedBound: certified "
                    "[m/s], attained, time [s]); part of within_limits with a tool_speed_max.")
      .def_readonly("tool_acceleration", &TrajectoryCheck::tool_acceleration,
                    "With a robot: the certified peak tool acceleration (ToolAccelerationBound: "
                    "certified [m/s^2], attained, time [s]); part of within_limits with a "
                    "tool_acceleration_max.")
      .def_readonly("process", &TrajectoryCheck::process,
                    "One ProcessCertificate per process segment (path order; empty without "
                    "them): the tool speed range certified over continuous time and its ripple.")
      .def_readonly("within_process", &TrajectoryCheck::within_process,
                    "Every certified process ripple <= 0.01 (True without process segments; "
                    "part of within_limits).")
      .def_readonly("max_position_deviation", &TrajectoryCheck::max_position_deviation,
                    "Max distance of the executed tool position from the path [m] (0 for a "
                    "joint-space task: it has no path).")
      .def_readonly("max_orientation_deviation", &TrajectoryCheck::max_orientation_deviation,
                    "Max rotation angle of the executed tool from the path's orientation [rad].")
      .def_readonly("worst_time", &TrajectoryCheck::worst_time,
                    "Time of the largest position deviation [s].")
      .def_readonly("torque_ratio", &TrajectoryCheck::torque_ratio,
                    "(n,) largest attained |tau| / torque_max (empty without torque limits): "
                    "over the samples at `rate_hz` and the certified bound's own evaluations.")
      .def_readonly("torque_bound", &TrajectoryCheck::torque_bound,
                    "(n,) certified bound of |tau| / torque_max over continuous time (empty "
                    "without torque limits): interval recursive Newton-Euler over the spline's "
                    "certified state ranges, refined to 1e-3 of torque_ratio; within_limits "
                    "needs every entry <= 1.")
      .def_readonly("torque_time", &TrajectoryCheck::torque_time,
                    "(n,) time of each joint's torque peak [s] (empty without torque limits).")
      .def_readonly("torque_peak", &TrajectoryCheck::torque_peak,
                    "(n,) the torque at that peak, signed [N m] (empty without torque limits).")
      .def_readonly("max_joint_deviation", &TrajectoryCheck::max_joint_deviation,
                    "A joint-space task: the certified max distance in joint space of q(t) from "
                    "the polyline of its waypoints [rad] (0 for a Cartesian task).")
      .def_readonly("within_path_tolerance", &TrajectoryCheck::within_path_tolerance,
                    "Whether max_joint_deviation is within the task's path_tolerance (up to "
                    "1e-9 rad of rounding); True when the task has none. Not part of "
                    "within_limits.");

  py::class_<Trajectory>(m, "Trajectory", R"doc(
The joint trajectory of a planned task: the JointSpline through its waypoints at the interval
lengths dt, with the task's degree.
)doc")
      .def(py::init([](const Task& task, const ArrayLike& dt) {
             Eigen::VectorXd d = to_vector(dt, "dt", task.settings().intervals);
             py::gil_scoped_release release;
             return Trajectory(task, d);
           }),
           py::arg("task"), py::arg("dt"), "The trajectory of `task` at dt (N,) [s].")
      .def_property_readonly("task", &Trajectory::task, "The task.")
      .def_property_readonly("spline", &Trajectory::spline, "The JointSpline.")
      .def_property_readonly("dt", &Trajectory::dt, "(N,) interval lengths [s].")
      .def_property_readonly("times", &Trajectory::times, "(N+1,) waypoint times [s].")
      .def_property_readonly("waypoints",
                             [](const Trajectory& t) { return t.task().waypoints(); },
                             "(N+1, n) joint waypoints [rad].")
      .def_property_readonly("duration", &Trajectory::duration, "Total time T [s].")
      .def_property_readonly("degree", &Trajectory::degree, "Spline degree.")
      .def(
          "sample",
          [](const Trajectory& t, double rate_hz) {
            py::gil_scoped_release release;
            return t.sample(rate_hz);
          },
          py::arg("rate_hz") = 500.0, R"doc(
Samples at t = 0, 1/rate_hz, 2/rate_hz, ... and at the duration itself (so the last sample is the
end at rest): t (m,) [s], q, qd, qdd, qddd (m, n) [rad, rad/s, rad/s^2, rad/s^3].
)doc")
      .def(
          "check",
          [](const Trajectory& t, double rate_hz) {
            py::gil_scoped_release release;
            return check_trajectory(t, rate_hz);
          },
          py::arg("rate_hz") = 1000.0, R"doc(
Dense sampling at rate_hz [Hz] and the certified maxima against the task's limits, and the
deviation of the executed tool path FK(q(t)) from the task's Cartesian path between waypoints.
)doc")
      .def("__repr__", [](const Trajectory& t) {
        return concat("Trajectory(duration=", t.duration(), ", intervals=", t.dt().size(),
                      ", degree=", t.degree(), ")");
      });
}

void bind_planner(py::module_& m) {
  py::class_<PlanOptions>(m, "PlanOptions",
                          "Options of timejerk.optimize, set by name: PlanOptions(method=Method.pso, "
                          "box_hi=3.0, swarm=SwarmOptions(seed=2)). The defaults are the struct's.")
      .def(py::init([](const py::kwargs& fields) {
             PlanOptions o;
             py::object self = py::cast(o);
             for (const auto& [key, value] : fields) {
               const std::string name = py::str(key);
               if (name != "method" && name != "swarm" && name != "box_lo" && name != "box_hi" &&
                   name != "sqp" && name != "start")
                 throw ArgumentError(concat("unknown plan option '", name, "'"),
                                     ArgumentError("", name, "", "is not a plan option"));
               self.attr(name.c_str()) = value;
             }
             return self.cast<PlanOptions>();
           }),
           "PlanOptions(**fields): the defaults with the given fields set by name.")
      .def_readwrite("method", &PlanOptions::method,
                     "Method: uniform, pso, hpso (default), sqp or hpso_sqp.")
      .def_readwrite("sqp", &PlanOptions::sqp,
                     "SqpOptions of the SQP (sqp, hpso_sqp); its reference_interval is set to "
                     "the baseline's longest interval (a Cartesian task's uniform interval).")
      .def_property(
          "start",
          [](const PlanOptions& o) -> py::object {
            if (o.start.size() == 0) return py::none();
            return py::cast(o.start);
          },
          [](PlanOptions& o, const py::object& v) {
            o.start = v.is_none() ? Eigen::VectorXd() : to_vector(v, "start", -1, true);
          },
          "Start of the SQP for method sqp: (N,) [s], or None for the uniform dt.")
      .def_readwrite("swarm", &PlanOptions::swarm,
                     "SwarmOptions of the search (its method is set from `method`).")
      .def_property(
          "box_lo", [](const PlanOptions& o) { return o.box_lo; },
          [](PlanOptions& o, const FloatLike& v) { o.box_lo = to_double(v, "box_lo"); },
          "Lower bound of every dt_i, in uniform intervals [-], > 0 (checked by optimize).")
      .def_property(
          "box_hi", [](const PlanOptions& o) { return o.box_hi; },
          [](PlanOptions& o, const FloatLike& v) { o.box_hi = to_double(v, "box_hi"); },
          "Upper bound of every dt_i, in uniform intervals [-], > box_lo (checked by optimize).")
      .def("validate", [](const PlanOptions& o) { validate(o); },
           "The checks optimize() makes first: the box, the method and, for a swarm method, the "
           "swarm options with that method (subgroups <= particles, ...); ValueError "
           "(timejerk.ArgumentError) naming the option.")
      .def("__repr__", [](const PlanOptions& o) {
        return concat("PlanOptions(method=Method.", to_string(o.method), ", swarm=",
                      options_repr(o.swarm), ", box_lo=", float_repr(o.box_lo),
                      ", box_hi=", float_repr(o.box_hi), ")");
      });

  py::class_<Result>(m, "Result", "The outcome of timejerk.optimize.")
      .def_readonly("method", &Result::method, "The Method that ran.")
      .def_readonly("swarm", &Result::swarm,
                    "The search's SwarmResult: x = dt, status, iterations, evaluations, "
                    "history, seed (uniform: x = the uniform dt, 1 evaluation).")
      .def_property_readonly("dt", &Result::dt,
                             "(N,) the planned interval lengths [s] (the trajectory's, for every "
                             "method).")
      .def_readonly("evaluation", &Result::evaluation, "The Evaluation of dt.")
      .def_property_readonly("total_time", [](const Result& r) { return r.evaluation.total_time; },
                             "T = sum(dt) [s].")
      .def_property_readonly("jerk", [](const Result& r) { return r.evaluation.jerk; },
                             "J [rad/s^3].")
      .def_property_readonly("fitness", [](const Result& r) { return r.evaluation.fitness; },
                             "a T + b J.")
      .def_property_readonly("feasible", [](const Result& r) { return r.evaluation.feasible; },
                             "Within every limit over continuous time.")
      .def_property_readonly(
          "status",
          [](const Result& r) -> py::object {
            if (is_sqp_method(r.method)) return py::cast(r.sqp.status);
            return py::cast(r.swarm.status);
          },
          "Why the search stopped: SwarmStatus, or SqpStatus for sqp and hpso_sqp.")
      .def_readonly("sqp", &Result::sqp,
                    "The SQP run (SqpResult: status, message, history per evaluation, "
                    "evaluations) for sqp and hpso_sqp.")
      .def_property_readonly("iterations", [](const Result& r) { return r.swarm.iterations; },
                             "swarm.iterations: iterations run (0 for uniform).")
      .def_property_readonly("evaluations", [](const Result& r) { return r.swarm.evaluations; },
                             "swarm.evaluations: objective evaluations.")
      .def_property_readonly("seed", [](const Result& r) { return r.swarm.seed; },
                             "swarm.seed: the seed of the run.")
      .def_property_readonly(
          "history", [](const Result& r) { return vector_array(r.swarm.history); },
          "swarm.history: (iterations,) best fitness after each iteration.")
      .def_property_readonly(
          "mean_history", [](const Result& r) { return vector_array(r.swarm.mean_history); },
          "swarm.mean_history: (iterations,) mean fitness of the swarm in each iteration.")
      .def_readonly("wall_time", &Result::wall_time,
                    "Wall time of the whole plan (search, evaluation, trajectory) [s].")
      .def_readonly("trajectory", &Result::trajectory, "The Trajectory at dt.")
      .def_readonly("deviation", &Result::deviation,
                    "With a tolerance: the certified CartesianDeviation of the trajectory "
                    "(zero otherwise).")
      .def_readonly("interval_search", &Result::interval_search,
                    "With a tolerance that chose N: (k, 3) per plan N, certified position [m] "
                    "and orientation [rad] deviation; empty otherwise.")
      .def("__repr__", [](const Result& r) {
        return concat("Result(method=", to_string(r.method), ", total_time=",
                      r.evaluation.total_time, ", jerk=", r.evaluation.jerk, ", fitness=",
                      r.evaluation.fitness, ", feasible=", r.evaluation.feasible ? "True" : "False",
                      ", evaluations=", r.swarm.evaluations, ", seed=", r.swarm.seed, ")");
      });

  m.def(
      "optimize",
      [](const Task& task, const PlanOptions& options, const py::object& callback) {
        const IterationCallback cb = python_callback(callback);
        py::gil_scoped_release release;
        return optimize(task, options, cb);
      },
      py::arg("task"), py::arg("options"), py::arg("callback") = py::none(),
      R"doc(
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
)doc");

  m.attr("CORNER_ROUNDS") = kCornerRounds;
  m.attr("LAGRANGIAN_MIN_INTERVALS") = kLagrangianMinIntervals;
  m.attr("LAGRANGIAN_BESIDE_INTERVALS") = kLagrangianBesideIntervals;

  py::class_<PathDeviation>(m, "PathDeviation",
                            "What path_deviation found (distances in joint space [rad]).")
      .def_readonly("max_deviation", &PathDeviation::max_deviation,
                    "Certified max distance from the polyline [rad].")
      .def_readonly("per_segment", &PathDeviation::per_segment,
                    "(M-1,) certified max per waypoint segment [rad].")
      .def_readonly("attained", &PathDeviation::attained,
                    "(M-1,) the largest distance at an evaluated point [rad] (a lower bound).")
      .def_readonly("worst_time", &PathDeviation::worst_time,
                    "Time of the largest attained distance [s].")
      .def("__repr__", [](const PathDeviation& d) {
        return concat("PathDeviation(max_deviation=", d.max_deviation, ")");
      });
  m.def("reach_bounds", &reach_bounds, py::arg("robot"), R"doc(
(n,) the constants C_j [m] of the certified Cartesian deviation: |dp/dq_j| <= C_j and
|d2p/dq_j dq_k| <= C_max(j,k) for the flange position p in every configuration (revolute: the
summed link offsets beyond joint j and the travel of prismatic joints beyond it; prismatic: 1).
)doc");
  m.def(
      "cartesian_deviation",
      [](const Task& task, const JointSpline& spline, double relative_tolerance,
         bool orientation) {
        DeviationOptions options;
        options.relative_tolerance = relative_tolerance;
        options.orientation = orientation;
        py::gil_scoped_release release;
        return cartesian_deviation(task, spline, options);
      },
      py::arg("task"), py::arg("spline"), py::arg("relative_tolerance") = 0.25,
      py::arg("orientation") = true, R"doc(
Certified deviation of the executed tool path FK(q(t)) of `spline` (the Cartesian task's
waypoints at some dt) from the task's path: position [m] and orientation [rad], never below the
true maxima and at most relative_tolerance above the largest value at an evaluated point. The
bound is a second-order Taylor bound per sub-interval (|p''| from the spline's certified
derivative hulls and the arm's link lengths), refined by halving (see the README).
)doc");
  m.def(
      "path_deviation",
      [](const JointSpline& spline, const std::vector<int>& waypoint_indices, double rtol,
         double atol) {
        py::gil_scoped_release release;
        return path_deviation(spline, waypoint_indices, rtol, atol);
      },
      py::arg("spline"), py::arg("waypoint_indices"), py::arg("rtol") = 1e-6,
      py::arg("atol") = 1e-12, R"doc(
Certified deviation of the JointSpline from the polyline through its knots waypoint_indices (M,)
(strictly increasing, 0 .. N): between waypoints i and i+1 the Euclidean distance in joint
space [rad] from q(t) to the segment [w_i, w_{i+1}], bounded over continuous time by the convex
hulls of the Bernstein pieces with de Casteljau halving (never below the true maximum, at most
rtol relative plus atol [rad] above it).
)doc");
}


void bind_free_motion(py::module_& m) {
  py::class_<FreeMotionOptions>(m, "FreeMotionOptions", "Options of free_motion().")
      .def(py::init([](double smoothing, double margin) {
             FreeMotionOptions o;
             o.smoothing = smoothing;
             o.margin = margin;
             return o;
           }),
           py::arg("smoothing") = FreeMotionOptions{}.smoothing,
           py::arg("margin") = FreeMotionOptions{}.margin)
      .def_readwrite("smoothing", &FreeMotionOptions::smoothing,
                     "Kernel width / the slowest joint's profile duration [1], in (0, 0.5).")
      .def_readwrite("margin", &FreeMotionOptions::margin,
                     "Fraction of each limit the profiles use [1], in (0, 1].");
  py::class_<FreeMotion>(m, "FreeMotion",
                         "A free motion (free_motion): the knots of a spline from a moving "
                         "state to one target at rest.")
      .def_readonly("times", &FreeMotion::times, "(N + 1,) knot times from 0 [s].")
      .def_readonly("knots", &FreeMotion::knots,
                    "(N + 1, n) knot positions [rad], the start position to the target.")
      .def_readonly("joint_durations", &FreeMotion::joint_durations,
                    "(n,) each joint's time-optimal duration from the state, before smoothing, "
                    "at margin x the limits [s].")
      .def_readonly("kernel_width", &FreeMotion::kernel_width,
                    "Width of the smoothing kernel [s] (the smoothed motion is this longer).")
      .def_readonly("duration", &FreeMotion::duration, "times[N] [s].")
      .def("__repr__", [](const FreeMotion& f) {
        return concat("FreeMotion(duration=", f.duration, ", knots=", f.times.size(), ")");
      });
  m.def(
      "free_motion",
      [](const ArrayLike& state, const ArrayLike& target, const ArrayLike& vmax,
         const ArrayLike& amax, const py::object& jmax, int degree,
         const FreeMotionOptions& options) {
        const Eigen::VectorXd q1 = to_vector(target, "target");
        const Eigen::Index n = q1.size();
        const Eigen::MatrixXd x = to_matrix(state, "state", -1, n);
        const Eigen::VectorXd v = to_broadcast(vmax, "vmax", n);
        const Eigen::VectorXd a = to_broadcast(amax, "amax", n);
        const Eigen::VectorXd j =
            jmax.is_none() ? Eigen::VectorXd() : to_broadcast(jmax, "jmax", n);
        py::gil_scoped_release release;
        return free_motion(x, q1, v, a, j, degree, options);
      },
      py::arg("state"), py::arg("target"), py::arg("vmax"), py::arg("amax"),
      py::arg("jmax") = py::none(), py::arg("degree") = 7,
      py::arg("options") = FreeMotionOptions{}, R"doc(
The time-optimal free motion from state (4..7, n) (rows q [rad], q' [rad/s], q'' [rad/s^2],
q''' [rad/s^3], then optionally q^(4..6) [rad/s^r], 0 when not given) to target (n,) [rad] at rest, nothing but vmax [rad/s], amax [rad/s^2] and
jmax [rad/s^3] (scalars or (n,); jmax None: no jerk limit) constraining it, as the knots of a
spline of `degree` (3, 5, 7): per joint the jerk-limited time-optimal profile (a faster joint
arrives early and rests), smoothed by a B-spline kernel of degree - 3 boxes, which keeps every
limit and makes it a spline of that degree through its values at the returned knots, starting
at the state's derivatives exactly (every row given, up to the spline's degree - 1). Error when no profile exists from the state.
)doc");
  m.def("time_optimal_duration", &time_optimal_duration, py::arg("p0"), py::arg("v0"),
        py::arg("a0"), py::arg("p1"), py::arg("vmax"), py::arg("amax"), py::arg("jmax"), R"doc(
One joint's jerk-limited time-optimal duration [s] from position p0 [rad], velocity v0 [rad/s]
and acceleration a0 [rad/s^2] to p1 [rad] at rest under vmax, amax, jmax (the profile that
free_motion smooths).
)doc");
}

}  // namespace

// After bind_task (a Trajectory is built from a Task) and bind_optimize (PlanOptions holds
// SwarmOptions and SqpOptions, Result their results).
void bind_plan(py::module_& m) {
  bind_tool_bounds(m);  // before the check that holds its results
  bind_trajectory(m);
  bind_planner(m);
  bind_free_motion(m);
}

}  // namespace timejerk::bindings
