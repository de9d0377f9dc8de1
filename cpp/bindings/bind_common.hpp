// Shared by the bind_<domain>.cpp files: the per-domain entry points and the conversions of
// Python inputs that raise ValueError naming the argument (pybind11's own Eigen casters would
// raise TypeError with a generic message).
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "timejerk/spline/spline_system.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace timejerk::bindings {

namespace py = pybind11;

// One function per domain, each defined in bind_<domain>.cpp (bind_errors in module.cpp) and
// called in this order by module.cpp: later domains use the types of earlier ones in their
// signatures, and the generated stub lists the classes in registration order.
void bind_errors(py::module_& m);
void bind_kinematics(py::module_& m);
void bind_dynamics(py::module_& m);
void bind_path(py::module_& m);
void bind_spline(py::module_& m);
void bind_objective(py::module_& m);
void bind_optimize(py::module_& m);
void bind_task(py::module_& m);
void bind_plan(py::module_& m);

// An argument type annotated `numpy.typing.ArrayLike` in signatures (pybind11's Eigen casters
// would raise TypeError for bad values and annotate a fixed dtype).
/// Any Python object, shown as `numpy.typing.ArrayLike` in signatures; convert it with the
/// bind_common helpers (which raise ValueError naming the argument).
class ArrayLike : public py::object {
 public:
  using py::object::object;
  static bool check_(py::handle h) { return h.ptr() != nullptr; }
};

/// Any Python object, shown as `typing.SupportsIndex` in signatures; convert it with to_int.
class IntLike : public py::object {
 public:
  using py::object::object;
  static bool check_(py::handle h) { return h.ptr() != nullptr; }
};

/// Any Python object, shown as `typing.SupportsFloat` in signatures; convert it with to_double.
class FloatLike : public py::object {
 public:
  using py::object::object;
  static bool check_(py::handle h) { return h.ptr() != nullptr; }
};

/// An int from a Python integer or anything with __index__ (NumPy integers), not a bool;
/// ValueError "`name` must be an integer, got 2.5" or "`name` is out of range, got 10**10".
int to_int(const py::handle& obj, const std::string& name);

/// A double from an int, a float or a NumPy scalar (a number that is not a sequence), not a
/// bool or str; ValueError naming `name` otherwise, also for ints beyond the float range.
double to_double(const py::handle& obj, const std::string& name);

/// A float64 ndarray view of any array-like, or ValueError "`name` must be an array of numbers".
py::array_t<double, py::array::c_style> as_array(const py::handle& obj, const std::string& name);

/// A vector of `size` entries (any size when -1), finite unless `allow_nonfinite`.
/// Accepts a list, tuple or 1-D array; a 0-d value only when `size` is 1 or -1.
Eigen::VectorXd to_vector(const py::handle& obj, const std::string& name, Eigen::Index size = -1,
                          bool allow_nonfinite = false);

/// Flags from None (empty) or a sequence/array of bools of `size` entries (nonzero: set).
inline std::vector<unsigned char> to_flags(const py::handle& obj, const std::string& name,
                                           Eigen::Index size) {
  std::vector<unsigned char> flags;
  if (obj.is_none()) return flags;
  const Eigen::VectorXd v = to_vector(obj, name, size);
  flags.reserve(static_cast<std::size_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) flags.push_back(v[i] != 0.0 ? 1 : 0);
  return flags;
}


/// A (rows, cols) matrix (-1: any), finite unless `allow_nonfinite`.
Eigen::MatrixXd to_matrix(const py::handle& obj, const std::string& name, Eigen::Index rows = -1,
                          Eigen::Index cols = -1, bool allow_nonfinite = false);

/// A SplineBoundary from two (3, n) matrices (velocity, acceleration, jerk rows) or None (rest).
inline SplineBoundary to_boundary(const py::handle& start, const py::handle& end,
                                  Eigen::Index dof, const py::handle& higher = py::none()) {
  SplineBoundary b;
  if (!start.is_none()) b.start = to_matrix(start, "start_state", 3, dof);
  if (!end.is_none()) b.end = to_matrix(end, "end_state", 3, dof);
  if (!higher.is_none()) b.start_higher = to_matrix(higher, "start_higher", -1, dof);
  return b;
}

/// A scalar or per-joint vector, broadcast to `size` entries (scalars repeat).
Eigen::VectorXd to_broadcast(const py::handle& obj, const std::string& name, Eigen::Index size);

/// A (4, 4) homogeneous transform: finite, last row (0, 0, 0, 1), rotation orthonormal to 1e-6.
Eigen::Matrix4d to_pose(const py::handle& obj, const std::string& name);

/// Python's shortest round-trip repr of a float, infinities as float('inf') (so that a repr
/// built from it evaluates back to the same value).
std::string float_repr(double v);

/// repr(obj) shortened for error messages.
std::string short_repr(const py::handle& obj);

}  // namespace timejerk::bindings

namespace pybind11::detail {
template <>
struct handle_type_name<timejerk::bindings::ArrayLike> {
  static constexpr auto name = const_name("numpy.typing.ArrayLike");
};
template <>
struct handle_type_name<timejerk::bindings::IntLike> {
  static constexpr auto name = const_name("typing.SupportsIndex");
};
template <>
struct handle_type_name<timejerk::bindings::FloatLike> {
  static constexpr auto name = const_name("typing.SupportsFloat");
};
}  // namespace pybind11::detail
