// The paper's time-jerk objective (eq. 2-4) over the interval lengths dt, with joint limits
// certified over continuous time.
//
//   T = sum_i dt_i,   J = sum_j sqrt(int_0^T (q_j'''(t))^2 dt / T),   fitness = a T + b J,
// where q is the JointSpline of the waypoints at t_i = sum(dt[:i]); the jerk integral is exact
// (closed form per segment). The maxima are certified upper bounds, never below the true
// maximum over continuous time and at most 1e-6 relative above it (SplineSystem::maxima: the
// branch and bound of certified_max_abs); feasible iff every bound is <= its limit, and
//   violation = sum over joints j and limited quantities x in {v, a, (jerk)} of
//               max(0, max_x_j / limit_x_j - 1),
// a scale-free sum of relative excesses, 0 iff feasible. Where a bound straddles its limit the
// segment is refined until decided; at the work cap (MaxAbsOptions::max_splits) the bound is kept,
// so an undecided case can only come out infeasible (conservative).
#pragma once

#include "timejerk/spline/spline_system.hpp"

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <vector>

namespace timejerk {

/// The objective's value and the certified joint maxima for one dt.
struct Evaluation {
  double total_time = 0.0;           ///< T [s]
  double jerk = 0.0;                 ///< J [rad/s^3]
  double fitness = 0.0;              ///< a T + b J
  Eigen::VectorXd max_velocity;      ///< (n,) certified max |q'| [rad/s]
  Eigen::VectorXd max_acceleration;  ///< (n,) certified max |q''| [rad/s^2]
  Eigen::VectorXd max_jerk;          ///< (n,) certified max |q'''| [rad/s^3]
  bool feasible = false;             ///< every certified max within its limit
  double violation = 0.0;            ///< sum of relative excesses (>= 0, 0 iff feasible)

  // Filled by evaluate(dt, true) only (empty otherwise). Exact derivatives with respect to
  // every dt_i (adjoint of the spline system). A maximum is differentiated at its argmax (the
  // located peak, whose value is within the certification tolerance of the bound): a
  // subgradient where two peaks tie. dT/ddt_i = 1.
  Eigen::VectorXd fitness_gradient;           ///< (N,) d fitness / d dt_i [1/s]
  Eigen::VectorXd jerk_gradient;              ///< (N,) d J / d dt_i [rad/s^4]
  Eigen::MatrixXd max_velocity_gradient;      ///< (n, N) d max|q_p'| / d dt_i [rad/s^2]
  Eigen::MatrixXd max_acceleration_gradient;  ///< (n, N) d max|q_p''| / d dt_i [rad/s^3]
  Eigen::MatrixXd max_jerk_gradient;          ///< (n, N) d max|q_p'''| / d dt_i [rad/s^4]
};

/// The smooth constraint model of the limits for gradient solvers (TimeJerkObjective::
/// limit_constraints). One constraint per limited quantity x in {v, a, (jerk if jmax)} and
/// segment j (and joint p when `per_joint`):
///   c = max over the joints p (or for joint p) of max_{t in segment j} |q_p^(x)(t)| / limit_p - 1,
/// <= 0 when the segment is within its limits. Each segment maximum is a located local peak
/// (not the certified bound: smooth in dt); rows are ordered (x, j) or (x, j, p). The gradient
/// row of a constraint is computed only when its peak ratio is >= `fraction` (else zero: a
/// constraint that far from active does not shape the local model).
struct LimitConstraints {
  Eigen::VectorXd value;  ///< (count,) c [-]
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian;  ///< (count, N) [1/s]
  int with_gradient = 0;  ///< rows whose gradient was computed
};

struct LimitConstraintOptions {
  double fraction = 0.5;   ///< rows with peak / limit >= fraction get their gradient, in [0, 1]
  bool per_joint = false;  ///< one row per (x, j, p) instead of per (x, j)
};

/// A penalty of the limit constraints for TimeJerkObjective::penalized_limits: given the
/// constraint values c (count,) [-] it returns P(c) and writes weights = dP/dc (count,). The
/// augmented Lagrangian's PHR term, a log barrier or a plain multiplier sum w . c all fit.
using LimitPenalty = std::function<double(const Eigen::VectorXd& c, Eigen::VectorXd& weights)>;

/// The value and gradient of L(dt) = fitness(dt) + P(c(dt)) (TimeJerkObjective::
/// penalized_limits); O(N) memory: no Jacobian is formed.
struct PenalizedLimits {
  double value = 0.0;           ///< fitness + P(c)
  double penalty = 0.0;         ///< P(c)
  Eigen::VectorXd gradient;     ///< (N,) dL/ddt_i [1/s]
  /// (count,) c per (quantity x, segment j, joint p), row (x * N + j) * n + p: the located peak
  /// of |q_p^(x)| on segment j over its limit, minus 1 (as LimitConstraints with per_joint).
  /// Rows whose hull ratio is below the fraction hold the hull ratio - 1 (an upper bound) and
  /// carry no gradient: their weight is ignored.
  Eigen::VectorXd constraints;
  Eigen::VectorXd weights;      ///< (count,) dP/dc as the penalty returned it
  int located = 0;              ///< rows whose peak was located
};

/// evaluate() for M rows of dt at once: row r of every array belongs to X.row(r).
struct EvaluationBatch {
  Eigen::VectorXd total_time, jerk, fitness, violation;                 ///< (M,)
  Eigen::Array<bool, Eigen::Dynamic, 1> feasible;                       ///< (M,)
  Eigen::MatrixXd max_velocity, max_acceleration, max_jerk;             ///< (M, n)
};

class TimeJerkObjective {
 public:
  /// `waypoints` (N+1, n) [rad]; `vmax` [rad/s], `amax` [rad/s^2] and the optional `jmax`
  /// [rad/s^3]: (n,) or one entry broadcast, finite and > 0; weights `a` [1/s], `b` [s^3/rad]
  /// finite and >= 0; `degree` in {3, 5, 7}; `rest` (N+1,) rest-knot flags (nonzero: the
  /// spline stops at that knot, see SplineSystem::assemble) or empty for none; `boundary`: the
  /// joint states at both ends (SplineBoundary; empty: rest). Throws ArgumentError naming the
  /// argument.
  TimeJerkObjective(Eigen::MatrixXd waypoints, Eigen::VectorXd vmax, Eigen::VectorXd amax,
                    std::optional<Eigen::VectorXd> jmax = std::nullopt, double a = 0.9,
                    double b = 0.1, int degree = 7, std::vector<unsigned char> rest = {},
                    SplineBoundary boundary = {});

  /// N, the length of dt.
  int dimension() const { return static_cast<int>(waypoints_.rows()) - 1; }
  int dof() const { return static_cast<int>(waypoints_.cols()); }

  /// The objective at `dt` (N,) [s] (finite, > 0; else std::invalid_argument naming dt).
  /// Throws timejerk::Error when the spline cannot be computed in double precision (interval
  /// ratios beyond ~1e7 make its system singular; huge values overflow).
  /// Thread-safe: concurrent calls share no mutable state (per-thread scratch buffers), and the
  /// result does not depend on the thread.
  Evaluation evaluate(const Eigen::Ref<const Eigen::VectorXd>& dt) const;

  /// As evaluate(dt), and with `gradient` also the exact derivatives (Evaluation's *_gradient
  /// fields): one extra adjoint solve with 4n right-hand sides on the already factored system.
  Evaluation evaluate(const Eigen::Ref<const Eigen::VectorXd>& dt, bool gradient) const;

  /// evaluate(dt, with the gradient of the fitness only) into `out` (its max_*_gradient stay
  /// empty), and the limit constraints with their Jacobian into `constraints`. The SQP's
  /// callback; thread-safe like evaluate().
  void limit_constraints(const Eigen::Ref<const Eigen::VectorXd>& dt,
                         const LimitConstraintOptions& options, Evaluation& out,
                         LimitConstraints& constraints) const;

  /// evaluate(dt) into `out` (certified maxima; no gradient fields) and L = fitness + P(c) with
  /// its exact gradient into `result`, where c are the per-joint segment peaks of the limited
  /// quantities (PenalizedLimits::constraints) and P = penalty(c). The gradient of the whole
  /// sum comes from one adjoint solve with n right-hand sides, each joint's peaks and jerk
  /// integral seeded with their weights: O(N) time and memory per call (3 N n peak rows at most;
  /// rows below `fraction` of their limit are not located). Thread-safe like evaluate().
  /// `flat_below` (count,) or nullptr: neither is a row whose hull bound (hull / limit - 1, an
  /// upper bound of its c) is below flat_below[m]; it holds that bound. For a penalty that is
  /// constant in c_m with zero weight below flat_below[m] (the PHR term of an inactive row)
  /// the value and gradient are those of the located rows, to the bit.
  void penalized_limits(const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                        const LimitPenalty& penalty, Evaluation& out, PenalizedLimits& result,
                        const Eigen::VectorXd* flat_below = nullptr) const;

  /// Number of limited quantities (2, or 3 with jmax) and rows of limit_constraints().
  int limited_quantities() const { return jmax_ ? 3 : 2; }
  int constraint_count(bool per_joint) const {
    return limited_quantities() * dimension() * (per_joint ? dof() : 1);
  }

  /// evaluate() for every row of X (M, N), on `threads` std::threads (1..kMaxThreads = 256;
  /// rows split in contiguous chunks). Bit-identical to row-by-row evaluate() for any thread
  /// count. All rows are validated before any work starts.
  EvaluationBatch evaluate_batch(const Eigen::Ref<const Eigen::MatrixXd>& X, int threads = 1) const;

  const Eigen::MatrixXd& waypoints() const { return waypoints_; }
  const Eigen::VectorXd& vmax() const { return vmax_; }
  const Eigen::VectorXd& amax() const { return amax_; }
  const std::optional<Eigen::VectorXd>& jmax() const { return jmax_; }
  double a() const { return a_; }
  double b() const { return b_; }
  int degree() const { return degree_; }
  /// The rest-knot flags ((N+1,) or empty).
  const std::vector<unsigned char>& rest() const { return rest_; }
  /// The end states (empty matrices: rest).
  const SplineBoundary& boundary() const { return boundary_; }

 private:
  void evaluate_into(const Eigen::Ref<const Eigen::VectorXd>& dt, Evaluation& out) const;
  // The gradient part (objective_gradient.cpp); `maxima`: also the max_*_gradient fields.
  void gradient_into(Evaluation& out, bool maxima) const;
  const Eigen::VectorXd* limits(int derivative) const {
    return derivative == 1 ? &vmax_ : derivative == 2 ? &amax_ : jmax_ ? &*jmax_ : nullptr;
  }

  Eigen::MatrixXd waypoints_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> increments_;  // (N, n)
  Eigen::VectorXd vmax_, amax_;
  std::optional<Eigen::VectorXd> jmax_;
  double a_, b_;
  int degree_;
  std::vector<unsigned char> rest_;
  SplineBoundary boundary_;
};

}  // namespace timejerk
