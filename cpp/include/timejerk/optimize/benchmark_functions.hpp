// Standard unconstrained benchmark functions for optimisers (sphere, Rosenbrock, Rastrigin,
// Ackley), with their usual search boxes and known minima, and an optional artificial cost per
// evaluation (a busy wait, so it loads a core like a real objective) for parallel benchmarks.
#pragma once

#include "timejerk/optimize/swarm.hpp"

#include <Eigen/Core>

#include <string>

namespace timejerk {

/// Which standard function.
enum class BenchmarkFunctionKind {
  sphere,      ///< sum x_j^2; box [-5.12, 5.12]^D; minimum 0 at 0.
  rosenbrock,  ///< sum 100 (x_{j+1} - x_j^2)^2 + (1 - x_j)^2; box [-5, 10]^D; 0 at (1, ..., 1).
  rastrigin,   ///< 10 D + sum x_j^2 - 10 cos(2 pi x_j); box [-5.12, 5.12]^D; 0 at 0.
  ackley,      ///< -20 exp(-0.2 sqrt(mean x^2)) - exp(mean cos(2 pi x)) + 20 + e;
               ///< box [-32.768, 32.768]^D; 0 at 0.
};

std::string to_string(BenchmarkFunctionKind value);

/// A standard test function of a given dimension. Thread-safe (no state).
class BenchmarkFunction {
 public:
  /// dimension >= 1 (>= 2 for Rosenbrock); cost [s] finite, >= 0 and <= 1 (ValueError otherwise).
  BenchmarkFunction(BenchmarkFunctionKind kind, int dimension, double cost = 0.0);

  BenchmarkFunctionKind kind() const { return kind_; }
  int dimension() const { return dimension_; }
  double cost() const { return cost_; }  ///< [s] busy wait added to each evaluation
  Eigen::VectorXd lo() const;            ///< the usual search box
  Eigen::VectorXd hi() const;
  Eigen::VectorXd minimizer() const;     ///< the known global minimiser
  double minimum() const { return 0.0; }  ///< the known global minimum (0 for all four)

  /// The value at x (D,) (ValueError on a size mismatch), after busy-waiting `cost`.
  double operator()(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  /// As a SwarmObjective (copies this object; feasible everywhere).
  SwarmObjective objective() const;

 private:
  BenchmarkFunctionKind kind_;
  int dimension_;
  double cost_;
};

}  // namespace timejerk
