// timejerk.Payload, timejerk.Dynamics and Robot.inverse_dynamics / Robot.mass_matrix (the
// dynamics domain). The C++ work runs without the GIL.
#include "bind_dynamics.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"
#include "timejerk/dynamics/dynamics.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace timejerk::bindings {
Payload to_payload(const py::handle& obj) {
  if (obj.is_none()) return Payload{};
  if (py::isinstance<Payload>(obj)) return obj.cast<Payload>();
  if (!py::isinstance<py::dict>(obj))
    argument_error("payload", "", "must be a Payload, a dict {mass, center_of_mass} or None, "
                   "got ", short_repr(obj));
  Payload p;
  for (const auto& [key, value] : obj.cast<py::dict>()) {
    const std::string k = py::str(key);
    if (k == "mass") {
      p.mass = to_double(value, "payload.mass");
    } else if (k == "center_of_mass") {
      p.center_of_mass = to_vector(value, "payload.center_of_mass", 3);
    } else if (k == "inertia") {
      p.inertia = to_matrix(value, "payload.inertia", 3, 3);
    } else {
      argument_error("payload", "", "has unknown key '", k,
                     "' (expected mass, center_of_mass, inertia)");
    }
  }
  if (!(std::isfinite(p.mass) && p.mass >= 0.0))
    argument_error("payload.mass", "", "must be finite and >= 0 [kg], got ", p.mass);
  return p;
}

py::dict payload_dict(const Payload& p) {
  py::dict d;
  d["mass"] = p.mass;
  d["center_of_mass"] = py::cast(Eigen::Vector3d(p.center_of_mass));
  d["inertia"] = py::cast(Eigen::Matrix3d(p.inertia));
  return d;
}

namespace {

using Array = py::array_t<double, py::array::c_style>;

DynamicsSettings to_settings(const py::handle& gravity, const py::handle& payload,
                             const py::handle& viscous, const py::handle& coulomb) {
  DynamicsSettings s;
  if (!gravity.is_none()) s.gravity = to_vector(gravity, "gravity", 3);
  s.payload = to_payload(payload);
  if (!viscous.is_none()) s.viscous = to_vector(viscous, "viscous");
  if (!coulomb.is_none()) s.coulomb = to_vector(coulomb, "coulomb");
  return s;
}

// (n,) or (k, n) rows of q, qd, qdd -> tau of the same shape.
Array inverse_dynamics(const Dynamics& d, const py::handle& q_obj, const py::handle& qd_obj,
                       const py::handle& qdd_obj) {
  const int n = d.dof();
  const auto q_arr = as_array(q_obj, "q");
  const bool batch = q_arr.ndim() == 2;
  if (q_arr.ndim() != 1 && !batch)
    argument_message("q", "q must be a vector of ", n, " joint values or a (k, ", n,
                     ") batch, got an array of shape ", short_repr(py::tuple(q_arr.attr("shape"))));
  const Eigen::MatrixXd Q = batch ? to_matrix(q_arr, "q", -1, n)
                                  : Eigen::MatrixXd(to_vector(q_arr, "q", n).transpose());
  const Eigen::Index k = Q.rows();
  const Eigen::MatrixXd QD = batch ? to_matrix(qd_obj, "qd", k, n)
                                   : Eigen::MatrixXd(to_vector(qd_obj, "qd", n).transpose());
  const Eigen::MatrixXd QDD = batch ? to_matrix(qdd_obj, "qdd", k, n)
                                    : Eigen::MatrixXd(to_vector(qdd_obj, "qdd", n).transpose());
  Array out = batch ? Array({static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(n)})
                    : Array({static_cast<py::ssize_t>(n)});
  double* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (Eigen::Index i = 0; i < k; ++i)
      Eigen::Map<Eigen::VectorXd>(data + i * n, n) = d.inverse_dynamics(
          Q.row(i).transpose(), QD.row(i).transpose(), QDD.row(i).transpose());
  }
  return out;
}

Array mass_matrix(const Dynamics& d, const py::handle& q_obj) {
  const int n = d.dof();
  const Eigen::VectorXd q = to_vector(q_obj, "q", n);
  Eigen::MatrixXd M;
  {
    py::gil_scoped_release release;
    M = d.mass_matrix(q);
  }
  Array out({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(n)});
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      out.mutable_data(), n, n) = M;
  return out;
}

}  // namespace

void bind_dynamics(py::module_& m) {
  py::class_<Payload>(m, "Payload",
                      "A rigid load fixed to the flange (the tip link frame).")
      .def(py::init([](double mass, const ArrayLike& center_of_mass, const ArrayLike& inertia) {
             Payload p;
             p.mass = mass;
             p.center_of_mass = to_vector(center_of_mass, "payload.center_of_mass", 3);
             if (!inertia.is_none()) p.inertia = to_matrix(inertia, "payload.inertia", 3, 3);
             if (!(std::isfinite(p.mass) && p.mass >= 0.0))
               argument_error("payload.mass", "", "must be finite and >= 0 [kg], got ", p.mass);
             require_finite(p.center_of_mass, "payload.center_of_mass");
             return p;
           }),
           py::arg("mass") = 0.0, py::arg("center_of_mass") = py::make_tuple(0.0, 0.0, 0.0),
           py::arg("inertia") = py::none(),
           "mass [kg] >= 0; center_of_mass (3,) in the flange frame [m]; inertia (3, 3) about "
           "the centre of mass [kg m^2] (None: a point mass).")
      .def_readonly("mass", &Payload::mass, "[kg]")
      .def_readonly("center_of_mass", &Payload::center_of_mass, "(3,) flange frame [m]")
      .def_readonly("inertia", &Payload::inertia, "(3, 3) about the centre of mass [kg m^2]")
      .def("__repr__", [](const Payload& p) {
        return "Payload(mass=" + std::to_string(p.mass) + ")";
      });

  py::class_<Dynamics>(
      m, "Dynamics",
      "Inverse dynamics of a robot (Orocos KDL's recursive Newton-Euler):\n"
      "tau = M(q) qdd + C(q, qd) qd + g(q) + viscous * qd + coulomb * sign(qd) [N m].\n"
      "Gravity in the base frame [m/s^2]; the payload fixed to the flange; viscous [N m s/rad] "
      "and coulomb [N m] friction per joint (one entry or n; None for none).")
      .def(py::init([](const Robot& robot, const ArrayLike& gravity, const py::object& payload,
                       const ArrayLike& viscous, const ArrayLike& coulomb) {
             return Dynamics(robot, to_settings(gravity, payload, viscous, coulomb));
           }),
           py::arg("robot"), py::kw_only(), py::arg("gravity") = py::none(),
           py::arg("payload") = py::none(), py::arg("viscous") = py::none(),
           py::arg("coulomb") = py::none(),
           "The dynamics of `robot`: gravity (3,) in the base frame [m/s^2] (None: (0, 0, -9.81)); "
           "payload a Payload, a dict {mass, center_of_mass[, inertia]} or None (none); viscous "
           "[N m s/rad] and coulomb [N m] friction, one entry or (n,), >= 0 (None: none). "
           "ValueError naming the argument for a malformed, non-finite or negative value.")
      .def_property_readonly("dof", &Dynamics::dof, "n, joints.")
      .def_property_readonly(
          "gravity", [](const Dynamics& d) { return Eigen::Vector3d(d.settings().gravity); },
          "(3,) gravity in the base frame [m/s^2]")
      .def_property_readonly(
          "payload", [](const Dynamics& d) { return d.settings().payload; }, "the Payload")
      .def_property_readonly(
          "viscous", [](const Dynamics& d) { return Eigen::VectorXd(d.settings().viscous); },
          "(n,) viscous friction [N m s/rad] (empty: none)")
      .def_property_readonly(
          "coulomb", [](const Dynamics& d) { return Eigen::VectorXd(d.settings().coulomb); },
          "(n,) Coulomb friction [N m] (empty: none)")
      .def("inverse_dynamics",
           [](const Dynamics& d, const ArrayLike& q, const ArrayLike& qd, const ArrayLike& qdd) {
             return inverse_dynamics(d, q, qd, qdd);
           },
           py::arg("q"), py::arg("qd"), py::arg("qdd"),
           "Joint torques tau [N m] at q [rad], qd [rad/s], qdd [rad/s^2]: each (n,) -> (n,), "
           "or (k, n) -> (k, n).")
      .def("mass_matrix",
           [](const Dynamics& d, const ArrayLike& q) { return mass_matrix(d, q); }, py::arg("q"),
           "The joint-space mass matrix M(q) (n, n) [kg m^2] at q (n,) [rad].");

  auto robot = py::reinterpret_borrow<py::class_<Robot>>(m.attr("Robot"));
  robot.def(
      "inverse_dynamics",
      [](const Robot& r, const ArrayLike& q, const ArrayLike& qd, const ArrayLike& qdd,
         const py::object& payload, const ArrayLike& gravity) {
        return inverse_dynamics(Dynamics(r, to_settings(gravity, payload, py::none(), py::none())),
                                q, qd, qdd);
      },
      py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("payload") = py::none(),
      py::arg("gravity") = py::none(),
      "Joint torques tau [N m] (KDL's recursive Newton-Euler) at q [rad], qd [rad/s], qdd "
      "[rad/s^2]: each (n,) -> (n,), or (k, n) -> (k, n). payload: a Payload or dict {mass [kg], "
      "center_of_mass (3,) [m] in the flange frame} (None: none); gravity (3,) in the base frame "
      "[m/s^2] (None: (0, 0, -9.81)). No friction (see Dynamics).");
  robot.def(
      "mass_matrix",
      [](const Robot& r, const ArrayLike& q, const py::object& payload) {
        return mass_matrix(Dynamics(r, to_settings(py::none(), payload, py::none(), py::none())),
                           q);
      },
      py::arg("q"), py::arg("payload") = py::none(),
      "The joint-space mass matrix M(q) (n, n) [kg m^2] at q (n,) [rad].");
  robot.def_property_readonly("effort_limits", &Robot::effort_limits,
                              "(dof,) published joint torque limits [N m] (or force [N]); inf "
                              "where none is given (URDF <limit effort>, or UR's for the "
                              "built-in arms).");
}

}  // namespace timejerk::bindings
