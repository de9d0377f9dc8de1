#include "timejerk/common/validate.hpp"

#include "timejerk/common/errors.hpp"

#include <cmath>
#include <utility>

namespace timejerk {
namespace {

// Index text for a message: "[3]" for a vector, "[2, 1]" for a matrix.
std::string index_text(const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Index r,
                       Eigen::Index c) {
  if (x.cols() == 1) return concat("[", r, "]");
  if (x.rows() == 1) return concat("[", c, "]");
  return concat("[", r, ", ", c, "]");
}

}  // namespace

ArgumentError::ArgumentError(std::string context, std::string argument, std::string element,
                             std::string reason, int segment)
    : std::invalid_argument(context + argument + element + " " + reason),
      argument_(std::move(argument)),
      element_(std::move(element)),
      reason_(std::move(reason)),
      segment_(segment) {}

ArgumentError::ArgumentError(const std::string& message, const ArgumentError& parts)
    : std::invalid_argument(message),
      argument_(parts.argument_),
      element_(parts.element_),
      reason_(parts.reason_),
      segment_(parts.segment_) {}

void throw_argument_error(const std::string& name, const std::string& element,
                          const std::string& reason) {
  const std::size_t colon = name.rfind(": ");
  const std::size_t start = colon == std::string::npos ? 0 : colon + 2;
  throw ArgumentError(name.substr(0, start), name.substr(start), element, reason);
}

void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& x, const std::string& name) {
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      if (!std::isfinite(x(r, c)))
        argument_error(name, index_text(x, r, c), "must be finite, got ", x(r, c));
}

void require_positive(const Eigen::Ref<const Eigen::MatrixXd>& x, const std::string& name) {
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      if (!std::isfinite(x(r, c)) || !(x(r, c) > 0.0))
        argument_error(name, index_text(x, r, c), "must be finite and > 0, got ", x(r, c));
}

void require_positive(double x, const std::string& name) {
  if (!std::isfinite(x) || !(x > 0.0)) argument_error(name, "", "must be finite and > 0, got ", x);
}

void require_finite(double x, const std::string& name) {
  if (!std::isfinite(x)) argument_error(name, "", "must be finite, got ", x);
}

void require_nonnegative(double x, const std::string& name) {
  require_finite(x, name);
  if (x < 0.0) argument_error(name, "", "must be >= 0, got ", x);
}

void require_size(const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Index size,
                  const std::string& name) {
  if (x.size() != size)
    argument_error(name, "", "must have ", size, " entries, got ", x.size());
}

Eigen::VectorXd broadcast(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Index size,
                          const std::string& name) {
  if (x.size() == 1) return Eigen::VectorXd::Constant(size, x[0]);
  require_size(x, size, name);
  return x;
}

}  // namespace timejerk
