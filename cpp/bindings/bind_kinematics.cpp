// The kinematics domain: timejerk.Robot and timejerk.JointType. Array arguments go through
// bind_common's converters (ValueError naming the argument); the C++ work runs without the GIL.
#include "bind_common.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/kinematics/robot.hpp"

#include <pybind11/native_enum.h>

#include <Eigen/LU>

#include <optional>
#include <string>

namespace timejerk::bindings {
namespace {

// The source argument of from_urdf: any object (checked by to_source), shown as
// `str | os.PathLike[str]` in signatures.
struct StrPath : py::object {
  using py::object::object;
  static bool check_(py::handle h) { return h.ptr() != nullptr; }
};

std::string to_source(const py::handle& source) {
  if (py::isinstance<py::str>(source)) return source.cast<std::string>();
  if (py::hasattr(source, "__fspath__")) {
    const py::object path = py::module_::import("os").attr("fspath")(source);
    if (py::isinstance<py::str>(path)) return path.cast<std::string>();
  }
  argument_error("source", "",
                 "must be a URDF file path or URDF XML text (str or os.PathLike), got ",
                 short_repr(source));
}

using Array = py::array_t<double, py::array::c_style>;

// fk of one configuration (n,) -> (4, 4), or of a batch (m, n) -> (m, 4, 4).
Array fk(const Robot& robot, const py::handle& q_obj) {
  const auto arr = as_array(q_obj, "q");
  if (arr.ndim() == 2) {
    const Eigen::MatrixXd Q = to_matrix(arr, "q", -1, robot.dof());
    Array out({static_cast<py::ssize_t>(Q.rows()), py::ssize_t{4}, py::ssize_t{4}});
    double* data = out.mutable_data();
    {
      py::gil_scoped_release release;
      for (Eigen::Index i = 0; i < Q.rows(); ++i) {
        Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(data + 16 * i) =
            robot.fk(Q.row(i).transpose());
      }
    }
    return out;
  }
  if (arr.ndim() != 1)
    argument_error("q", "", "must be a vector of ", robot.dof(), " joint values or an (m, ",
                   robot.dof(), ") batch, got an array of shape ",
                   short_repr(py::tuple(arr.attr("shape"))));
  const Eigen::VectorXd q = to_vector(arr, "q", robot.dof());
  Array out({py::ssize_t{4}, py::ssize_t{4}});
  double* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> T(data);
    T = robot.fk(q);
  }
  return out;
}

}  // namespace
}  // namespace timejerk::bindings

namespace pybind11::detail {
template <>
struct handle_type_name<timejerk::bindings::StrPath> {
  static constexpr auto name = const_name("str | os.PathLike[str]");
};
}  // namespace pybind11::detail

namespace timejerk::bindings {

void bind_kinematics(py::module_& m) {
  py::native_enum<JointType>(m, "JointType", "enum.Enum",
                             "Kind of a movable joint (continuous = revolute without limits).")
      .value("revolute", JointType::revolute, "rotates about its axis [rad], within limits")
      .value("continuous", JointType::continuous, "rotates about its axis [rad], unlimited")
      .value("prismatic", JointType::prismatic, "slides along its axis [m]")
      .finalize();

  py::class_<Robot> robot(m, "Robot", R"doc(
A serial arm's kinematics and joint limits.

Built-in Universal Robots arms (``Robot.ur10()`` etc.) use UR's published DH parameters with
closed-form forward kinematics, Jacobian and all analytic IK solutions; ``Robot.from_urdf``
reads a chain from a URDF and solves IK numerically from a seed (Orocos KDL).

Units: joint values [rad] (prismatic joints [m]), positions [m]. Poses are (4, 4) homogeneous
transforms of the flange in the base frame (UR: DH frames 0 and 6, i.e. ROS ur_description's
``base`` and ``tool0``).

Thread-safety: methods of a built-in arm may run concurrently; a URDF robot serialises calls on
an internal lock, so give each thread its own ``copy.copy(robot)`` for parallel speed.
)doc");

  // Built-in arms (see Robot::ur10 etc.): UR's DH table, joints shoulder_pan_joint ...
  // wrist_3_joint, positions +-2 pi (elbow +-pi), velocity limits from the user manuals.
  robot.def_static("ur3", &Robot::ur3, "The UR3 (CB3; wrist 3 unlimited), from UR's DH table.")
      .def_static("ur5", &Robot::ur5, "The UR5 (CB3), from UR's DH table.")
      .def_static("ur10", &Robot::ur10, "The UR10 (CB3), from UR's DH table.")
      .def_static("ur3e", &Robot::ur3e, "The UR3e, from UR's DH table.")
      .def_static("ur5e", &Robot::ur5e, "The UR5e, from UR's DH table.")
      .def_static("ur10e", &Robot::ur10e, "The UR10e, from UR's DH table.")
      .def_static("ur16e", &Robot::ur16e, "The UR16e, from UR's DH table.")
      .def_static("builtin_names", &Robot::builtin_names,
                  "The names of the built-in arms (list of str): ur3 ... ur16e.")
      .def_static("named", &Robot::named, py::arg("name"),
                  "The built-in arm `name` (one of builtin_names()); ValueError otherwise.");

  robot.def_static(
      "from_urdf",
      [](const StrPath& source, const std::string& base, const std::string& tip) {
        const std::string text = to_source(source);
        py::gil_scoped_release release;
        return Robot::from_urdf(text, base, tip);
      },
      py::arg("source"), py::arg("base"), py::arg("tip"),
      R"doc(The chain from link ``base`` to link ``tip`` of a URDF.

``source`` is a file path, or the XML text itself when it starts with '<'. Revolute, continuous,
prismatic and fixed joints are supported. Limits come from ``<limit>``: positions [rad] or [m]
(continuous joints: -inf, inf), velocities [rad/s] or [m/s] (0 or missing: inf). Raises
ValueError for an unreadable file, malformed XML/URDF (including loops), an unknown link, a tip
not below the base, or a floating, planar or mimic joint; urdfdom prints nothing.)doc");

  robot.def_property_readonly("dof", &Robot::dof, "Number of movable joints.")
      .def_property_readonly("name", &Robot::name, "'ur10' etc., or the URDF's robot name.")
      .def_property_readonly("joint_names", &Robot::joint_names, "Movable joints, base to tip.")
      .def_property_readonly("joint_types", &Robot::joint_types, "JointType per joint.")
      .def_property_readonly("position_limits", &Robot::position_limits,
                             "(dof, 2) lower and upper position limits [rad] or [m].")
      .def_property_readonly("velocity_limits", &Robot::velocity_limits,
                             "(dof,) joint speed limits [rad/s] or [m/s] (inf: unlimited).")
      .def_property_readonly("has_analytic_ik", &Robot::has_analytic_ik,
                             "True for the built-in UR arms (ik(pose) returns all solutions).");

  robot.def(
      "fk", [](const Robot& r, const ArrayLike& q) { return fk(r, q); }, py::arg("q"),
      R"doc(Flange pose in the base frame (homogeneous transform).

q (dof,) [rad] or [m] -> (4, 4); a batch q (m, dof) -> (m, 4, 4).)doc");

  robot.def(
      "jacobian",
      [](const Robot& r, const ArrayLike& q_obj) {
        const Eigen::VectorXd q = to_vector(q_obj, "q", r.dof());
        py::gil_scoped_release release;
        return r.jacobian(q);
      },
      py::arg("q"),
      R"doc(Geometric Jacobian (6, dof) at q (dof,): rows 0-2 flange-origin linear velocity [m/s],
rows 3-5 angular velocity [rad/s], both in the base frame, per unit joint speed.)doc");

  robot.def(
      "manipulability",
      [](const Robot& r, const ArrayLike& q_obj) {
        const Eigen::VectorXd q = to_vector(q_obj, "q", r.dof());
        py::gil_scoped_release release;
        return r.manipulability(q);
      },
      py::arg("q"),
      R"doc(Yoshikawa's manipulability sqrt(det(J J^T)) at q (dof,); for dof < 6 sqrt(det(J^T J)).
0 at singular configurations; [m^3] for a 6R arm.)doc");

  robot.def(
      "ik",
      [](const Robot& r, const ArrayLike& pose_obj,
         const std::optional<ArrayLike>& seed_obj) -> Array {
        const Eigen::Matrix4d pose = to_pose(pose_obj, "pose");
        if (!seed_obj || seed_obj->is_none()) {
          Eigen::MatrixXd all;
          {
            py::gil_scoped_release release;
            all = r.ik(pose);
          }
          return py::cast(all).cast<Array>();
        }
        const Eigen::VectorXd seed = to_vector(*seed_obj, "seed", r.dof());
        Eigen::VectorXd q;
        {
          py::gil_scoped_release release;
          q = r.ik(pose, seed);
        }
        return py::cast(q).cast<Array>();
      },
      py::arg("pose"), py::arg("seed") = py::none(),
      R"doc(Inverse kinematics of a (4, 4) flange pose in the base frame.

Without ``seed`` (built-in arms only): all analytic solutions as (k, 6), 1 <= k <= 8, angles in
(-pi, pi], ordered by shoulder, wrist, elbow branch; at a wrist singularity (q5 = 0 or pi) q6 = 0
(or the nearest value keeping the elbow in reach). A URDF robot raises ValueError: it needs a
seed.

With ``seed`` (dof,): the solution nearest to it, (dof,), within the position limits, revolute
angles shifted by multiples of 2 pi towards the seed (built-in arms: among the analytic
solutions, q6 from the seed at a wrist singularity; URDF robots: KDL's numeric solver from the
seed, accurate to 1e-9 m and rad).

Raises UnreachableError (message with the position) when there is no solution, ValueError for a
malformed pose or seed.)doc");

  robot.def("__repr__", [](const Robot& r) {
    return py::str("Robot(name={!r}, dof={}, analytic_ik={})")
        .format(r.name(), r.dof(), r.has_analytic_ik());
  });
  robot.def("__copy__", [](const Robot& r) { return Robot(r); });
  robot.def(
      "__deepcopy__", [](const Robot& r, const py::dict&) { return Robot(r); }, py::arg("memo"));
}

}  // namespace timejerk::bindings
