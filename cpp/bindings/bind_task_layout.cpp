// The task domain's knot layout (knot_layout.hpp): the functions timejerk.knots presents. The
// Task class and Task.from_joint_path(knots=...) are bound in bind_task.cpp.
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


}  // namespace timejerk::bindings
