// The task domain's knot layout (knot_layout.hpp): the functions timejerk.knots presents, and
// the Task's members that describe its layout (rest knots, knot placement, corners and the
// chosen flowing corners). The rest of the Task class and Task.from_joint_path(knots=...) are
// bound in bind_task.cpp, which calls bind_task_layout_members on its class.
#include "bind_common.hpp"

#include "timejerk/task/knot_layout.hpp"
#include "timejerk/task/task.hpp"

#include <optional>
#include <tuple>
#include <vector>

namespace timejerk::bindings {

// The knot layout of a joint path (knot_layout.hpp); timejerk.knots presents it.
void bind_knot_layout(py::module_& m) {
  m.attr("KNOTS_PER_STRETCH") = kKnotsPerStretch;
  m.attr("DEFAULT_PATH_TOLERANCE") = kDefaultPathTolerance;  // [rad]
  m.attr("REST_LAYOUT_CORNERS") = kRestLayoutCorners;
  m.def("straight_stretches", &straight_stretches, py::arg("waypoints"), R"doc(
(first, last) waypoint indices of the maximal straight runs of segments of waypoints (M, n)
[rad] that keep their direction (a corner or a reversal ends a run; turning below 1e-9 rad).
)doc");
  m.def(
      "line_limits",
      [](const ArrayLike& direction, const py::object& vmax, const py::object& amax,
         const py::object& jmax) {
        const Eigen::VectorXd d = to_vector(direction, "direction");
        std::optional<Eigen::VectorXd> j;
        if (!jmax.is_none()) j = to_broadcast(jmax, "jmax", d.size());
        const LineLimits lim = line_limits(d, to_broadcast(vmax, "vmax", d.size()),
                                           to_broadcast(amax, "amax", d.size()), j);
        return py::make_tuple(lim.v, lim.a, lim.j ? py::cast(*lim.j) : py::none());
      },
      py::arg("direction"), py::arg("vmax"), py::arg("amax"), py::arg("jmax") = py::none(),
      R"doc(
Limits of the line parameter s of q = w + direction s, s in [0, 1]: (v, a, j or None) [1/s,
1/s^2, 1/s^3], the largest with |direction_j| s^(r) within every joint's limit (min over the
moving joints of limit_j / |direction_j|). ValueError for a zero direction.
)doc");
  m.def(
      "optimal_duration",
      [](double distance, double v, double a, std::optional<double> j) {
        return optimal_duration(distance, {v, a, j});
      },
      py::arg("distance"), py::arg("v"), py::arg("a"), py::arg("j") = py::none(), R"doc(
The minimum rest-to-rest duration [s] of a 1-DoF move over distance under v, a and j (None:
bang-bang in the acceleration, the limit of the S-curve as j grows).
)doc");
  m.def(
      "rest_layout",
      [](const ArrayLike& waypoints, const py::object& vmax, const py::object& amax,
         const py::object& jmax, int degree) {
        const Eigen::MatrixXd W = to_matrix(waypoints, "waypoints");
        std::optional<Eigen::VectorXd> j;
        if (!jmax.is_none()) j = to_broadcast(jmax, "jmax", W.cols());
        const Eigen::VectorXd v = to_broadcast(vmax, "vmax", W.cols());
        const Eigen::VectorXd a = to_broadcast(amax, "amax", W.cols());
        py::gil_scoped_release release;
        KnotLayout lay = rest_layout(W, v, a, j, degree);
        return std::make_tuple(lay.knots, lay.times, lay.rest, lay.waypoint_indices);
      },
      py::arg("waypoints"), py::arg("vmax"), py::arg("amax"), py::arg("jmax") = py::none(),
      py::arg("degree") = 7, R"doc(
The knot layout of the polyline waypoints (M, n) [rad] (no consecutive duplicates) with a rest
knot at every corner, each straight stretch timed alone (its knots on its smoothed S-curve, ~200
per stretch, the times scaled onto the 1-DoF spline's certified limits): (knots (K+1, n) [rad],
times (K+1,) [s] within vmax, amax, jmax (n,), rest (K+1,) flags, waypoint_indices (M,)). The
layout of Task.from_joint_path(knots="auto"); timejerk.knots.rest_layout presents it.
)doc");
  m.def(
      "stretch_layout",
      [](const ArrayLike& waypoints, const py::object& vmax, const py::object& amax,
         const py::object& jmax, int knots_per_stretch, const std::vector<int>& flowing,
         const py::object& corner_offset) {
        const Eigen::MatrixXd W = to_matrix(waypoints, "waypoints");
        std::optional<Eigen::VectorXd> j;
        if (!jmax.is_none()) j = to_broadcast(jmax, "jmax", W.cols());
        const Eigen::VectorXd v = to_broadcast(vmax, "vmax", W.cols());
        const Eigen::VectorXd a = to_broadcast(amax, "amax", W.cols());
        std::vector<double> offset;
        if (!corner_offset.is_none()) {
          const Eigen::VectorXd o = to_vector(corner_offset, "corner_offset", W.rows());
          offset.assign(o.data(), o.data() + o.size());
        }
        py::gil_scoped_release release;
        KnotLayout lay = stretch_layout(W, v, a, j, knots_per_stretch, flowing, offset);
        return std::make_tuple(lay.knots, lay.times, lay.rest, lay.waypoint_indices);
      },
      py::arg("waypoints"), py::arg("vmax"), py::arg("amax"), py::arg("jmax") = py::none(),
      py::arg("knots_per_stretch") = kKnotsPerStretch,
      py::arg("flowing") = std::vector<int>{}, py::arg("corner_offset") = py::none(), R"doc(
The knot layout of the polyline waypoints (M, n) [rad] (no consecutive duplicates) that the
optimiser times: each group of straight stretches between rest knots shares knots_per_stretch
intervals (KNOTS_PER_STRETCH), placed evenly in time along each stretch's time-optimal profile,
the waypoints among them; corners rest except the waypoint indices in flowing, around which
knots at corner_offset (M,) [rad] (0: none) confine the curve. Returns (knots (K+1, n) [rad],
times (K+1,) [s] (the profiles' baseline), rest (K+1,) flags, waypoint_indices (M,)).
timejerk.knots.layout presents it; Task.from_joint_path(knots="auto") uses it when b > 0 or
with torque limits.
)doc");
}

// The Task's knot-layout members, on the class bind_task.cpp creates.
void bind_task_layout_members(py::class_<Task>& task) {
  task.def_property_readonly(
          "rest",
          [](const Task& t) {
            Eigen::Array<bool, Eigen::Dynamic, 1> out(t.waypoints().rows());
            for (Eigen::Index i = 0; i < out.size(); ++i)
              out[i] = i == 0 || i + 1 == out.size() ||
                       (!t.rest().empty() && t.rest()[static_cast<std::size_t>(i)] != 0);
            return out;
          },
          "(N+1,) bools: True at the knots where the trajectory stops (the ends always).")
      .def_property_readonly(
          "knots",
          [](const Task& t) {
            return t.knots() == KnotPlacement::automatic ? "auto" : "waypoints";
          },
          "How the knots were placed: 'auto' (the task's own layout) or 'waypoints'.")
      .def_property_readonly(
          "corners", &Task::corners,
          "Interior indices of joint_path where the direction changes (corners, reversals).")
      .def_property_readonly(
          "joint_path", &Task::joint_path,
          "(M, n) the merged input waypoints [rad] (with knots 'auto' the user's polyline, else "
          "waypoints; a Cartesian task: its waypoints).")
      .def_property_readonly(
          "flowing_corners",
          [](const Task& t) -> py::object {
            if (!t.corner_choice()) return py::none();
            return py::cast(t.corner_choice()->flowing);
          },
          "With knots 'auto': the corners (indices of joint_path) the trajectory passes without "
          "stopping, as chosen by optimize's corner rounds or with_corners ([]: every corner "
          "rests); None: not chosen yet.")
      .def_property_readonly(
          "corner_offsets",
          [](const Task& t) -> py::object {
            if (!t.corner_choice()) return py::none();
            const auto M = static_cast<Eigen::Index>(t.joint_path().rows());
            const std::vector<double>& o = t.corner_choice()->offset;
            Eigen::VectorXd out = Eigen::VectorXd::Zero(M);
            for (Eigen::Index i = 0; i < M && i < static_cast<Eigen::Index>(o.size()); ++i)
              out[i] = o[static_cast<std::size_t>(i)];
            return py::cast(out);
          },
          "With chosen corners: (M,) [rad] the distance of the knots that confine each flowing "
          "corner on its neighbouring segments (0: none); None: not chosen yet.")
      .def(
          "with_corners",
          [](const Task& t, const std::vector<int>& flowing, const py::object& offset) {
            CornerChoice choice{flowing, {}};
            if (!offset.is_none()) {
              const Eigen::VectorXd o = to_vector(offset, "corner_offset");
              choice.offset.assign(o.data(), o.data() + o.size());
            }
            py::gil_scoped_release release;
            return t.with_corners(std::move(choice));
          },
          py::arg("flowing"), py::arg("corner_offset") = py::none(), R"doc(
A copy of a task with knots "auto" laid out with these corners: flowing (indices of joint_path,
strictly increasing, each a corner) are passed without stopping on stretch_layout's knots,
confined by knots at corner_offset[i] [rad] ((M,), 0: none; None: none) from corner i on both
neighbouring segments; every other corner rests (none flowing: the task's own
rest-at-every-corner layout). Its corners are then chosen: optimize plans it as it is, without
corner rounds. ValueError for another task, an index that is no corner, or an offset not
finite and >= 0.
)doc")
      .def_property_readonly(
          "path_tolerance",
          [](const Task& t) -> py::object {
            const auto& tol = t.settings().path_tolerance;
            return tol ? py::cast(*tol) : py::none();
          },
          "The bound on the certified distance from the waypoints' polyline [rad], or None.")
      .def_property_readonly("waypoint_indices", &Task::waypoint_indices,
                             "The knot indices of the user's waypoints (first 0, last N).");
}

}  // namespace timejerk::bindings
