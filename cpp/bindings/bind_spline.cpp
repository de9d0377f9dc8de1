// The spline domain: timejerk.JointSpline (the joint splines through timed waypoints) and the
// certified-range kernel of Bernstein pieces (certified_max_abs, certified_range,
// bernstein_value, hermite_bernstein), which the controller certificate calls.
#include "bind_common.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/spline/pieces.hpp"
#include "timejerk/spline/spline.hpp"

#include <cmath>
#include <vector>

namespace timejerk::bindings {
namespace {

// Pieces (count, n_coef) as a C-contiguous float64 array, finite; ValueError naming `pieces`.
py::array_t<double, py::array::c_style> as_pieces(const py::handle& obj) {
  auto arr = as_array(obj, "pieces");
  if (arr.ndim() != 2 || arr.shape(1) < 1 || arr.shape(1) > kBernsteinStride)
    argument_error("pieces", "", "must be (count, degree + 1) with degree in 0..",
                   kMaxBernsteinDegree, ", got shape ", short_repr(py::tuple(arr.attr("shape"))));
  const double* c = arr.data();
  for (py::ssize_t i = 0; i < arr.size(); ++i)
    if (!std::isfinite(c[i])) argument_error("pieces", "", "must be finite, got ", c[i]);
  return arr;
}

// groups (count,) integers, or none: each piece its own group. Sets group_count.
std::vector<int> as_groups(const py::object& obj, py::ssize_t count, const py::object& size,
                           int& group_count) {
  std::vector<int> out;
  if (obj.is_none()) {
    if (!size.is_none()) argument_error("group_count", "", "needs groups");
    group_count = static_cast<int>(count);
    return out;
  }
  const py::array arr = py::array::ensure(obj);
  if (!arr || (arr.dtype().kind() != 'i' && arr.dtype().kind() != 'u') || arr.ndim() != 1 ||
      arr.shape(0) != count)
    argument_error("groups", "", "must be (", count, ",) integers, got ", short_repr(obj));
  const auto g = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(arr);
  out.resize(count);
  long long top = -1;
  for (py::ssize_t k = 0; k < count; ++k) {
    const long long v = g.data()[k];
    if (v < 0 || v > 1'000'000'000) argument_error("groups", concat("[", k, "]"),
                                                   "must be >= 0, got ", v);
    out[k] = static_cast<int>(v);
    top = std::max(top, v);
  }
  group_count = size.is_none() ? static_cast<int>(top + 1) : to_int(size, "group_count");
  return out;
}

// The certified-range kernel (spline/pieces.hpp), one tolerance for every caller.
void bind_pieces(py::module_& m) {
  m.attr("CERTIFIED_RELATIVE_TOLERANCE") = kCertifiedRelativeTolerance;
  m.def(
      "certified_max_abs",
      [](const ArrayLike& pieces, const py::object& groups, const py::object& group_count) {
        const auto arr = as_pieces(pieces);
        int G = 0;
        const std::vector<int> g = as_groups(groups, arr.shape(0), group_count, G);
        std::vector<MaxAbsResult> r;
        {
          py::gil_scoped_release release;
          r = certified_max_abs(arr.data(), static_cast<int>(arr.shape(0)),
                                static_cast<int>(arr.shape(1)), g.empty() ? nullptr : g.data(), G);
        }
        Eigen::VectorXd bound(G), lower(G);
        for (int k = 0; k < G; ++k) bound[k] = r[k].bound, lower[k] = r[k].lower;
        return py::make_tuple(bound, lower);
      },
      py::arg("pieces"), py::arg("groups") = py::none(), py::arg("group_count") = py::none(),
      R"doc(
Certified max |p| over [0, 1] of Bernstein pieces (count, degree + 1), degree 0..7, per group:
groups (count,) integers (None: each piece its own group), group_count (default max + 1).
Returns (bound, lower), each (group_count,) in the unit of p: bound is never below the true
maximum, lower is attained, bound <= lower (1 + CERTIFIED_RELATIVE_TOLERANCE) + 1e-15 (a
floor for rounding noise). Empty groups: 0.
)doc");
  m.def(
      "certified_range",
      [](const ArrayLike& pieces, const py::object& groups, const py::object& group_count) {
        const auto arr = as_pieces(pieces);
        int G = 0;
        const std::vector<int> g = as_groups(groups, arr.shape(0), group_count, G);
        std::vector<RangeResult> r;
        {
          py::gil_scoped_release release;
          r = certified_range(arr.data(), static_cast<int>(arr.shape(0)),
                              static_cast<int>(arr.shape(1)), g.empty() ? nullptr : g.data(), G);
        }
        Eigen::VectorXd lowest(G), highest(G);
        for (int k = 0; k < G; ++k) lowest[k] = r[k].lowest, highest[k] = r[k].highest;
        return py::make_tuple(lowest, highest);
      },
      py::arg("pieces"), py::arg("groups") = py::none(), py::arg("group_count") = py::none(),
      R"doc(
Certified range of Bernstein pieces (count, degree + 1), degree 0..7, per group (as
certified_max_abs): (lowest, highest), each (group_count,) in the unit of p, with every piece of
the group within [lowest, highest] over [0, 1], each end within CERTIFIED_RELATIVE_TOLERANCE of
the group's coefficient span of a value attained. Empty groups: (inf, -inf).
)doc");
  m.def(
      "bernstein_value",
      [](const ArrayLike& pieces, const ArrayLike& s) {
        const auto arr = as_pieces(pieces);
        const Eigen::VectorXd at = to_vector(s, "s", arr.shape(0));
        const int nc = static_cast<int>(arr.shape(1));
        Eigen::VectorXd out(at.size());
        for (Eigen::Index k = 0; k < at.size(); ++k)
          out[k] = bernstein_value(arr.data() + k * nc, nc, at[k]);
        return out;
      },
      py::arg("pieces"), py::arg("s"),
      "p(s) of Bernstein pieces (count, degree + 1) at s (count,) in [0, 1], one point per "
      "piece (de Casteljau): (count,) in the unit of p.");
  m.def(
      "hermite_bernstein",
      [](const ArrayLike& h, const ArrayLike& start, const ArrayLike& end) {
        const Eigen::VectorXd hh = to_vector(h, "h", -1, true);
        const Eigen::MatrixXd a = to_matrix(start, "start"), b = to_matrix(end, "end");
        py::gil_scoped_release release;
        return RowMatrixXd(hermite_bernstein(hh, a, b));
      },
      py::arg("h"), py::arg("start"), py::arg("end"), R"doc(
Bernstein coefficients (count, 2m+2) on [0, 1] of the degree-(2m+1) polynomials matching the
value and time derivatives 0..m at both ends of intervals of length h (count,) [s]: start, end
(count, m+1) [unit/s^r], m in 0..3 (the quintic of a position, velocity, acceleration: m = 2).
)doc");
}

void bind_joint_spline(py::module_& m) {
  py::class_<JointSpline>(m, "JointSpline", R"doc(
For every joint, the interpolating spline of odd degree k in {3, 5, 7} through waypoints at the
times t_i = sum(dt[:i]), with knots at those times and rest boundary conditions.

k = 2m+1 gives a C^(k-1) spline whose derivatives 1..m vanish at both ends: k = 7 (default, the
paper's "seven times spline"): velocity, acceleration and jerk start and end at zero; k = 5:
velocity and acceleration; k = 3: only the velocity (a cubic spline cannot also make the end
accelerations zero, and its jerk jumps at every knot). Maxima are certified over continuous
time (Bernstein convex hulls with branch and bound), not sampled.
)doc")
      .def(py::init([](const ArrayLike& waypoints, const ArrayLike& dt, const IntLike& degree_obj,
                       const py::object& rest, const py::object& start_state,
                       const py::object& end_state, const py::object& start_higher) {
             const int degree = to_int(degree_obj, "degree");
             const Eigen::MatrixXd Q = to_matrix(waypoints, "waypoints");
             const Eigen::VectorXd h = to_vector(dt, "dt", -1, true);
             std::vector<unsigned char> flags = to_flags(rest, "rest", Q.rows());
             SplineBoundary boundary = to_boundary(start_state, end_state, Q.cols(), start_higher);
             py::gil_scoped_release release;
             return JointSpline(Q, h, degree, std::move(flags), std::move(boundary));
           }),
           py::arg("waypoints"), py::arg("dt"), py::arg("degree") = 7,
           py::arg("rest") = py::none(), py::kw_only(), py::arg("start_state") = py::none(),
           py::arg("end_state") = py::none(), py::arg("start_higher") = py::none(),
           "waypoints: (N+1, n) [rad], N >= 1; dt: (N,) [s], finite and > 0; degree: 3, 5 or 7; "
           "rest: None or (N+1,) bools, True where the spline stops (derivatives 1..m zero); "
           "start_state, end_state: None (rest) or (3, n) velocity [rad/s], acceleration "
           "[rad/s^2], jerk [rad/s^3] at t = 0 and t = T (rows beyond m must be 0); start_higher: "
           "None or (m, n) derivatives m+1..2m at t = 0 [rad/s^r] (the full start state, so "
           "that q .. q^(k-1) continue a running motion: knots 1..m are then free knots whose "
           "positions are solved; waypoints returns them).")
      .def_property_readonly("rest", [](const JointSpline& s) {
             Eigen::Array<bool, Eigen::Dynamic, 1> out(s.intervals() + 1);
             for (Eigen::Index i = 0; i < out.size(); ++i)
               out[i] = i == 0 || i + 1 == out.size() ||
                        (!s.rest().empty() && s.rest()[static_cast<std::size_t>(i)] != 0);
             return out;
           }, "(N+1,) bools: True at the knots where the spline stops (the ends always).")
      .def_property_readonly("degree", &JointSpline::degree, "Spline degree k.")
      .def_property_readonly("dof", &JointSpline::dof, "Number of joints n.")
      .def_property_readonly("intervals", &JointSpline::intervals, "Number of intervals N.")
      .def_property_readonly("duration", &JointSpline::duration, "T = sum(dt) [s].")
      .def_property_readonly("times", &JointSpline::times,
                             "Knot times t_0 = 0 ... t_N = T (N+1,) [s].")
      .def_property_readonly("dt", &JointSpline::dt, "Interval lengths (N,) [s].")
      .def_property_readonly("waypoints", &JointSpline::waypoints, "Waypoints (N+1, n) [rad].")
      .def(
          "evaluate",
          [](const JointSpline& s, const ArrayLike& t, const IntLike& derivative_obj) -> py::object {
            const int derivative = to_int(derivative_obj, "derivative");
            const bool scalar = as_array(t, "t").ndim() == 0;
            const Eigen::VectorXd times = to_vector(t, "t", -1, true);
            Eigen::MatrixXd out;
            {
              py::gil_scoped_release release;
              out = s.evaluate(times, derivative);
            }
            if (scalar) return py::cast(Eigen::VectorXd(out.row(0).transpose()));
            return py::cast(out);
          },
          py::arg("t"), py::arg("derivative") = 0,
          "d^derivative q / dt^derivative at t [s] in [0, T]: a scalar t gives (n,), an array "
          "(m,) gives (m, n), in rad/s^derivative; derivative in 0..k.")
      .def("jerk_integral", &JointSpline::jerk_integral, py::call_guard<py::gil_scoped_release>(),
           "Exact integral of jerk^2 over [0, T] per joint (n,) [rad^2/s^5] (closed form).")
      .def("max_abs",
           [](const JointSpline& s, const IntLike& derivative) {
             const int d = to_int(derivative, "derivative");
             py::gil_scoped_release release;
             return s.max_abs(d);
           },
           py::arg("derivative"),
           "Certified max over [0, T] of |d^derivative q / dt^derivative| per joint (n,) "
           "[rad/s^d], derivative in 0..3: never below the true maximum, at most 1e-6 relative "
           "above it.")
      .def("position_range",
           [](const JointSpline& s) {
             py::gil_scoped_release release;
             return s.position_range();
           },
           "(n, 2) certified lowest and highest position per joint over [0, T] [rad] "
           "(certified_range over the spline's pieces).")
      .def("bernstein",
           [](const JointSpline& s, const IntLike& joint, const IntLike& segment,
              const IntLike& derivative) {
             return s.bernstein(to_int(joint, "joint"), to_int(segment, "segment"),
                                to_int(derivative, "derivative"));
           },
           py::arg("joint"), py::arg("segment"), py::arg("derivative"),
           "Bernstein coefficients (k+1-d,) of the d-th derivative of `joint` on `segment` "
           "(d = 0: relative to waypoints[segment, joint]) [rad/s^d].")
      .def("__repr__", [](const JointSpline& s) {
        return concat("JointSpline(degree=", s.degree(), ", dof=", s.dof(), ", intervals=",
                      s.intervals(), ", duration=", s.duration(), ")");
      });
}

}  // namespace

// JointSpline, then the certified-range kernel's functions and tolerance.
void bind_spline(py::module_& m) {
  bind_joint_spline(m);
  bind_pieces(m);
}

}  // namespace timejerk::bindings
