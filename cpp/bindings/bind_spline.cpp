// timejerk.JointSpline: the joint splines through timed waypoints.
#include "bind_common.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/spline/spline.hpp"

namespace timejerk::bindings {

void bind_spline(py::module_& m) {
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
                       const py::object& rest) {
             const int degree = to_int(degree_obj, "degree");
             const Eigen::MatrixXd Q = to_matrix(waypoints, "waypoints");
             const Eigen::VectorXd h = to_vector(dt, "dt", -1, true);
             std::vector<unsigned char> flags = to_flags(rest, "rest", Q.rows());
             py::gil_scoped_release release;
             return JointSpline(Q, h, degree, std::move(flags));
           }),
           py::arg("waypoints"), py::arg("dt"), py::arg("degree") = 7,
           py::arg("rest") = py::none(),
           "waypoints: (N+1, n) [rad], N >= 1; dt: (N,) [s], finite and > 0; degree: 3, 5 or 7; "
           "rest: None or (N+1,) bools, True where the spline stops (derivatives 1..m zero).")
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

}  // namespace timejerk::bindings
