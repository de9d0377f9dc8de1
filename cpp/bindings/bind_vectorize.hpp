// Helpers of bind_path.cpp (Line, Arc, Path and SCurve queries): the evaluation of a scalar
// function over a scalar or an array.
#pragma once

#include "bind_common.hpp"

#include "timejerk/common/errors.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace timejerk::bindings {

/// Text of the multi-index of flat entry `i` of a C-ordered array of `shape`: "[3]", "[1, 2]".
inline std::string index_text(py::ssize_t i, const std::vector<py::ssize_t>& shape) {
  std::vector<py::ssize_t> index(shape.size());
  for (std::size_t k = shape.size(); k-- > 0;) {
    index[k] = i % shape[k];
    i /= shape[k];
  }
  std::string text = "[";
  for (std::size_t k = 0; k < index.size(); ++k)
    text += (k ? ", " : "") + std::to_string(index[k]);
  return text + "]";
}

/// Evaluates `fill(x, out)` for every entry x of the array-like `arg` (a scalar or any shape),
/// writing `block` doubles to `out` per entry, and returns an array of shape
/// arg.shape + `tail` (prod(tail) == block). Runs without the GIL. An std::invalid_argument
/// from `fill` whose message starts with `name` is re-raised naming the entry ("s[3] must ...").
template <typename Fill>
py::array_t<double> vectorize(const py::handle& arg, const std::string& name,
                              const std::vector<py::ssize_t>& tail, Fill&& fill) {
  const auto in = as_array(arg, name);
  std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
  std::vector<py::ssize_t> out_shape = shape;
  out_shape.insert(out_shape.end(), tail.begin(), tail.end());
  py::array_t<double> out(out_shape);
  py::ssize_t block = 1;
  for (const auto n : tail) block *= n;
  const double* x = in.data();
  double* y = out.mutable_data();
  const py::ssize_t count = in.size();
  std::string error, element;
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < count; ++i) {
      try {
        fill(x[i], y + i * block);
      } catch (const std::invalid_argument& e) {
        error = e.what();
        element = index_text(i, shape);
        if (!shape.empty() && error.rfind(name + " ", 0) == 0)
          error = name + element + error.substr(name.size());
        break;
      }
    }
  }
  if (!error.empty()) {  // the element of the batch that failed, in the message and the fields
    const std::string head = name + (shape.empty() ? "" : element) + " ";
    const bool named = error.rfind(head, 0) == 0;
    throw ArgumentError(error, ArgumentError("", name, shape.empty() ? "" : element,
                                             named ? error.substr(head.size()) : error));
  }
  return out;
}

/// Copies a fixed-size Eigen object to `out` in row-major order (NumPy's C order).
template <typename Derived>
void write_row_major(const Eigen::MatrixBase<Derived>& m, double* out) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) *out++ = m(r, c);
}

}  // namespace timejerk::bindings
