#include "bind_common.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/kinematics/kinematics_util.hpp"
#include "timejerk/common/validate.hpp"

#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace timejerk::bindings {

std::string short_repr(const py::handle& obj) {
  std::string text = py::repr(obj).cast<std::string>();
  if (text.size() > 80) text = text.substr(0, 77) + "...";
  return text;
}

std::string float_repr(double v) {
  if (std::isinf(v)) return v > 0 ? "float('inf')" : "float('-inf')";
  return py::repr(py::float_(v)).cast<std::string>();
}

int to_int(const py::handle& obj, const std::string& name) {
  if (py::isinstance<py::bool_>(obj) || !PyIndex_Check(obj.ptr()))
    argument_error(name, "", "must be an integer, got ", short_repr(obj));
  const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(obj.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow != 0 || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    argument_error(name, "", "is out of range, got ", short_repr(obj));
  return static_cast<int>(v);
}

double to_double(const py::handle& obj, const std::string& name) {
  if (py::isinstance<py::bool_>(obj) || py::isinstance<py::str>(obj) ||
      !PyNumber_Check(obj.ptr()) || PySequence_Check(obj.ptr()))
    argument_error(name, "", "must be a number, got ", short_repr(obj));
  const double v = PyFloat_AsDouble(obj.ptr());
  if (v == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    argument_error(name, "", "must be a number representable as a float, got ", short_repr(obj));
  }
  return v;
}

py::array_t<double, py::array::c_style> as_array(const py::handle& obj, const std::string& name) {
  if (obj.is_none() || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj))
    argument_error(name, "", "must be an array of numbers, got ", short_repr(obj));
  // forcecast alone would drop the imaginary part of a complex array (or list) silently
  const py::array natural = py::array::ensure(obj);
  if (natural && natural.dtype().kind() == 'c')
    argument_error(name, "", "must be an array of real numbers, got a complex array");
  auto arr = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      natural ? py::handle(natural) : obj);
  if (!arr) argument_error(name, "", "must be an array of numbers, got ", short_repr(obj));
  return arr;
}

Eigen::VectorXd to_vector(const py::handle& obj, const std::string& name, Eigen::Index size,
                          bool allow_nonfinite) {
  auto arr = as_array(obj, name);
  const bool scalar_ok = size == 1 || size == -1;
  if (arr.ndim() > 1 || (arr.ndim() == 0 && !scalar_ok))
    argument_error(name, "", "must be a vector", size >= 0 ? concat(" of ", size, " entries") : "",
                     ", got an array of shape ", short_repr(py::tuple(arr.attr("shape"))));
  const Eigen::Index n = arr.ndim() == 0 ? 1 : static_cast<Eigen::Index>(arr.shape(0));
  if (size >= 0 && n != size) argument_error(name, "", "must have ", size, " entries, got ", n);
  Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(arr.data(), n);
  if (!allow_nonfinite) require_finite(out, name);
  return out;
}

Eigen::MatrixXd to_matrix(const py::handle& obj, const std::string& name, Eigen::Index rows,
                          Eigen::Index cols, bool allow_nonfinite) {
  auto arr = as_array(obj, name);
  if (arr.ndim() != 2)
    argument_error(name, "", "must be a 2-D array, got shape ",
                     short_repr(py::tuple(arr.attr("shape"))));
  const auto r = static_cast<Eigen::Index>(arr.shape(0));
  const auto c = static_cast<Eigen::Index>(arr.shape(1));
  if ((rows >= 0 && r != rows) || (cols >= 0 && c != cols))
    argument_error(name, "", "must have shape (", rows >= 0 ? std::to_string(rows) : "any", ", ",
                     cols >= 0 ? std::to_string(cols) : "any", "), got (", r, ", ", c, ")");
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::MatrixXd out = Eigen::Map<const RowMajor>(arr.data(), r, c);
  if (!allow_nonfinite) require_finite(out, name);
  return out;
}

Eigen::VectorXd to_broadcast(const py::handle& obj, const std::string& name, Eigen::Index size) {
  return broadcast(to_vector(obj, name), size, name);
}

Eigen::Matrix4d to_pose(const py::handle& obj, const std::string& name) {
  const Eigen::Matrix4d T = to_matrix(obj, name, 4, 4);
  require_pose(T, name);
  return T;
}

}  // namespace timejerk::bindings
