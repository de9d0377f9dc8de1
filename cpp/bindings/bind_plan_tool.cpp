// The plan domain, continued: the certified bounds on the flange's motion (tool_bounds.hpp:
// ToolSpeedBound, ToolSpeedRange, ToolAccelerationBound and their functions), the process-speed
// certificate of a check (ProcessCertificate) and the exact flange acceleration from the
// Jacobian (tool_acceleration.hpp).
#include "bind_common.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/kinematics/tool_acceleration.hpp"
#include "timejerk/plan/check.hpp"
#include "timejerk/plan/tool_bounds.hpp"

namespace timejerk::bindings {

void bind_tool_bounds(py::module_& m) {
  py::class_<ToolSpeedBound>(m, "ToolSpeedBound",
                             "The certified peak tool (flange) speed of a trajectory.")
      .def_readonly("certified", &ToolSpeedBound::certified,
                    "Certified max of |J_v(q) q'| over [0, T] [m/s].")
      .def_readonly("attained", &ToolSpeedBound::attained,
                    "The largest speed at an evaluated point [m/s] (a lower bound).")
      .def_readonly("time", &ToolSpeedBound::time, "Time of `attained` [s].")
      .def_readonly("evaluations", &ToolSpeedBound::evaluations, "Jacobian evaluations.")
      .def("__repr__", [](const ToolSpeedBound& b) {
        return concat("ToolSpeedBound(certified=", b.certified, ", time=", b.time, ")");
      });
  m.def(
      "tool_speed_bound",
      [](const Robot& robot, const JointSpline& spline, double relative_tolerance) {
        py::gil_scoped_release release;
        return tool_speed_bound(robot, spline, relative_tolerance);
      },
      py::arg("robot"), py::arg("spline"), py::arg("relative_tolerance") = 1e-3, R"doc(
The certified peak tool (flange) speed |J_v(q(t)) q'(t)| [m/s] of the JointSpline on `robot`:
a first-order bound |v(c)| + r |p''|max per sub-interval (|p''|max from the Bernstein hulls of
q', q'' and reach_bounds), halved until within relative_tolerance of the largest speed found.
)doc");

  py::class_<ToolSpeedRange>(m, "ToolSpeedRange",
                             "The certified lowest and highest tool speed over a time window.")
      .def_readonly("minimum", &ToolSpeedRange::minimum,
                    "Certified lowest tool speed over the window [m/s].")
      .def_readonly("maximum", &ToolSpeedRange::maximum,
                    "Certified highest tool speed over the window [m/s].")
      .def_readonly("attained_minimum", &ToolSpeedRange::attained_minimum,
                    "The lowest speed at an evaluated point [m/s] (>= minimum).")
      .def_readonly("attained_maximum", &ToolSpeedRange::attained_maximum,
                    "The highest speed at an evaluated point [m/s] (<= maximum).")
      .def_readonly("minimum_time", &ToolSpeedRange::minimum_time,
                    "Time of attained_minimum [s].")
      .def_readonly("maximum_time", &ToolSpeedRange::maximum_time,
                    "Time of attained_maximum [s].")
      .def_readonly("evaluations", &ToolSpeedRange::evaluations, "Jacobian evaluations.")
      .def("__repr__", [](const ToolSpeedRange& r) {
        return concat("ToolSpeedRange(minimum=", r.minimum, ", maximum=", r.maximum, ")");
      });
  m.def(
      "tool_speed_range",
      [](const Robot& robot, const JointSpline& spline, double t0, double t1, double tolerance) {
        py::gil_scoped_release release;
        return tool_speed_range(robot, spline, t0, t1, tolerance);
      },
      py::arg("robot"), py::arg("spline"), py::arg("t0"), py::arg("t1"), py::arg("tolerance"),
      R"doc(
The certified lowest and highest tool (flange) speed |J_v(q(t)) q'(t)| [m/s] of the JointSpline
on `robot` over the window [t0, t1] [s] (0 <= t0 <= t1 <= T): a second-order enclosure from
both sides per sub-interval (the velocity and the exact acceleration at its centre, a jerk bound
from the Bernstein hulls of q', q'', q''' and reach_bounds), halved until within `tolerance`
[m/s] (> 0) of the extremes found at evaluated points.
)doc");

  py::class_<ToolAccelerationBound>(m, "ToolAccelerationBound",
                                    "The certified peak tool (flange) acceleration of a "
                                    "trajectory.")
      .def_readonly("certified", &ToolAccelerationBound::certified,
                    "Certified max of |p''(t)| over [0, T] [m/s^2].")
      .def_readonly("attained", &ToolAccelerationBound::attained,
                    "The largest acceleration at an evaluated point [m/s^2] (a lower bound).")
      .def_readonly("time", &ToolAccelerationBound::time, "Time of `attained` [s].")
      .def_readonly("evaluations", &ToolAccelerationBound::evaluations, "Jacobian evaluations.")
      .def("__repr__", [](const ToolAccelerationBound& b) {
        return concat("ToolAccelerationBound(certified=", b.certified, ", time=", b.time, ")");
      });
  m.def(
      "tool_acceleration_bound",
      [](const Robot& robot, const JointSpline& spline, double relative_tolerance) {
        py::gil_scoped_release release;
        return tool_acceleration_bound(robot, spline, relative_tolerance);
      },
      py::arg("robot"), py::arg("spline"), py::arg("relative_tolerance") = 1e-3, R"doc(
The certified peak tool (flange) acceleration |p''(t)| [m/s^2] of the JointSpline on `robot`:
|p''(c)| + r |p'''|max per sub-interval (|p'''|max from the Bernstein hulls and reach_bounds),
halved until within relative_tolerance of the largest value found.
)doc");
  m.def(
      "tool_acceleration",
      [](const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
        if (jacobian.rows() != 6 || qd.size() != jacobian.cols() || qdd.size() != jacobian.cols())
          argument_error("jacobian", "", "must be (6, n) with qd and qdd (n,), got (",
                         jacobian.rows(), ", ", jacobian.cols(), "), ", qd.size(), " and ",
                         qdd.size());
        return Eigen::Vector3d(tool_acceleration(jacobian, qd, qdd));
      },
      py::arg("jacobian"), py::arg("qd"), py::arg("qdd"), R"doc(
(3,) the flange acceleration p'' [m/s^2] (base frame) from the geometric Jacobian (6, n)
(Robot.jacobian at q), the joint rates qd (n,) [rad/s] and accelerations qdd (n,) [rad/s^2]:
J_v qdd + sum_ab (J_w,min(a,b) x J_v,max(a,b)) qd_a qd_b, exact.
)doc");

  py::class_<ProcessCertificate>(m, "ProcessCertificate",
                                 "The tool speed on one process segment, certified over "
                                 "continuous time on the window of its speed band.")
      .def_readonly("segment", &ProcessCertificate::segment, "0-based path segment.")
      .def_readonly("speed", &ProcessCertificate::speed, "Process speed [m/s].")
      .def_readonly("minimum", &ProcessCertificate::minimum,
                    "Certified lowest tool speed in the window [m/s].")
      .def_readonly("maximum", &ProcessCertificate::maximum,
                    "Certified highest tool speed in the window [m/s].")
      .def_readonly("ripple", &ProcessCertificate::ripple,
                    "Certified max |v / speed - 1| over the window [-] (part of within_limits: "
                    "<= 0.01).")
      .def_readonly("spread", &ProcessCertificate::spread,
                    "(maximum - minimum) / speed [-].")
      .def_readonly("attained_minimum", &ProcessCertificate::attained_minimum,
                    "The lowest speed at an evaluated point [m/s].")
      .def_readonly("attained_maximum", &ProcessCertificate::attained_maximum,
                    "The highest speed at an evaluated point [m/s].")
      .def_readonly("start_time", &ProcessCertificate::start_time, "Window start [s].")
      .def_readonly("end_time", &ProcessCertificate::end_time, "Window end [s].")
      .def_readonly("evaluations", &ProcessCertificate::evaluations, "Jacobian evaluations.")
      .def("__repr__", [](const ProcessCertificate& c) {
        return concat("ProcessCertificate(segment=", c.segment, ", ripple=", c.ripple, ")");
      });
}

}  // namespace timejerk::bindings
