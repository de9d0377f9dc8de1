#include "timejerk/optimize/benchmark_functions.hpp"

#include "timejerk/common/errors.hpp"

#include <chrono>
#include <cmath>

namespace timejerk {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double e = 2.71828182845904523536;

// The usual box [low, high]^D of each function.
double box_low(BenchmarkFunctionKind kind) {
  switch (kind) {
    case BenchmarkFunctionKind::rosenbrock: return -5.0;
    case BenchmarkFunctionKind::ackley: return -32.768;
    default: return -5.12;
  }
}

double box_high(BenchmarkFunctionKind kind) {
  switch (kind) {
    case BenchmarkFunctionKind::rosenbrock: return 10.0;
    case BenchmarkFunctionKind::ackley: return 32.768;
    default: return 5.12;
  }
}

// Spins (not sleeps) so that the cost occupies a core the way real evaluation work does.
void busy_wait(double seconds) {
  if (seconds <= 0.0) return;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
  }
}

}  // namespace

std::string to_string(BenchmarkFunctionKind value) {
  switch (value) {
    case BenchmarkFunctionKind::sphere: return "sphere";
    case BenchmarkFunctionKind::rosenbrock: return "rosenbrock";
    case BenchmarkFunctionKind::rastrigin: return "rastrigin";
    case BenchmarkFunctionKind::ackley: return "ackley";
  }
  return "invalid";
}

BenchmarkFunction::BenchmarkFunction(BenchmarkFunctionKind kind, int dimension, double cost)
    : kind_(kind), dimension_(dimension), cost_(cost) {
  if (to_string(kind) == "invalid")
    argument_error("kind", "", "is not a valid BenchmarkFunctionKind, got ",
                   static_cast<int>(kind));
  const int min_dimension = kind == BenchmarkFunctionKind::rosenbrock ? 2 : 1;
  if (dimension < min_dimension)
    argument_message("dimension", "dimension of ", to_string(kind), " must be >= ", min_dimension,
                     ", got ", dimension);
  if (!(cost >= 0.0 && cost <= 1.0)) argument_error("cost", "", "must be in [0, 1] s, got ", cost);
}

Eigen::VectorXd BenchmarkFunction::lo() const {
  return Eigen::VectorXd::Constant(dimension_, box_low(kind_));
}

Eigen::VectorXd BenchmarkFunction::hi() const {
  return Eigen::VectorXd::Constant(dimension_, box_high(kind_));
}

Eigen::VectorXd BenchmarkFunction::minimizer() const {
  const double at = kind_ == BenchmarkFunctionKind::rosenbrock ? 1.0 : 0.0;
  return Eigen::VectorXd::Constant(dimension_, at);
}

double BenchmarkFunction::operator()(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != dimension_)
    argument_error("x", "", "must have ", dimension_, " entries, got ", x.size());
  busy_wait(cost_);
  const Eigen::Index n = x.size();
  double f = 0.0;
  switch (kind_) {
    case BenchmarkFunctionKind::sphere:
      for (Eigen::Index j = 0; j < n; ++j) f += x[j] * x[j];
      return f;
    case BenchmarkFunctionKind::rosenbrock:
      for (Eigen::Index j = 0; j + 1 < n; ++j) {
        const double a = x[j + 1] - x[j] * x[j], b = 1.0 - x[j];
        f += 100.0 * a * a + b * b;
      }
      return f;
    case BenchmarkFunctionKind::rastrigin:
      for (Eigen::Index j = 0; j < n; ++j) f += x[j] * x[j] - 10.0 * std::cos(2.0 * pi * x[j]);
      return 10.0 * static_cast<double>(n) + f;
    case BenchmarkFunctionKind::ackley: {
      double squares = 0.0, cosines = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        squares += x[j] * x[j];
        cosines += std::cos(2.0 * pi * x[j]);
      }
      const double dn = static_cast<double>(n);
      return -20.0 * std::exp(-0.2 * std::sqrt(squares / dn)) - std::exp(cosines / dn) + 20.0 + e;
    }
  }
  return f;
}

SwarmObjective BenchmarkFunction::objective() const {
  return [self = *this](const Eigen::Ref<const Eigen::VectorXd>& x) { return PointValue(self(x)); };
}

}  // namespace timejerk
