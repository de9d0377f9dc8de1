// Joint torque limits as constraints of the gradient planner over the interval lengths dt: the
// inverse dynamics (Dynamics, KDL's recursive Newton-Euler) of the objective's joint spline
//   tau(t) = ID(q(t), q'(t), q''(t)),   |tau_p(t)| <= torque_max_p.
//
// The rows are checked at samples: each interval j is sampled at
// `samples` equally spaced segment coordinates s = 0, 1/(S-1), ..., 1 (ends included), and
// row j of the constraint is
//   c_j = max over the joints p and the samples of interval j of |tau_p| / torque_max_p - 1,
// where each joint's largest interior sample (at or above half its limit) is refined to the
// vertex of the parabola through it and its neighbours (one more RNE per joint), and the row's
// peak is then polished to the local maximum in s (Newton steps on central differences, a few
// RNE more): the constraint follows |tau| between samples to O(step^3) and better, and its
// fixed-s gradient is exact there (envelope theorem). The rows are what the planners hold to
// their limits; the certified bound over continuous time of a planned trajectory is
// certify_torque's (torque_bound.hpp), which check() uses.
// Intervals whose torques are proven below `fraction` - 0.1 of their limits (the Newton-Euler in
// interval arithmetic over the Bernstein ranges of q, q', q'' on blocks of max(8, N / 32)
// intervals, halved where a block's enclosure is not low enough) are sampled at their knots only:
// those rows carry no gradient and cannot be violated, so no peak that matters is missed. A
// planner run passes a TorqueSkipCache: a block's decisions are then proven again only once one
// of its intervals or their neighbours has moved by more than 2 % since their proof (on the
// M = 1000 UR5e plan of benchmarks/bench_torque.py 2.4 % of the blocks are proven again per
// evaluation), a reused interval whose knot torques reach the skip level being sampled densely.
// The other intervals are sampled at every third sample of the grid first (s = 0, 1/5, ..., 1
// at 16 samples); one whose samples and their parabolas' vertices stay below the skip level keeps
// its largest such sample as its row (no gradient, no violation; the screening test holds every
// such row's 200-sample peak below 0.85), the others are sampled on the whole grid.
// The samples run the Newton-Euler on doubles (Dynamics::evaluate, equal to KDL's to rounding);
// with a TorqueSkipCache the knots' samples come from per-waypoint quadratic forms
// (Dynamics::quadratic_form, built once per run: q is fixed at the knots), and so does the
// gradient of a row whose peak is at a knot (Dynamics::form_partials; without free knots).
// The gradient is the chain rule through the spline's adjoint at fixed s: dtau/dq'' = M(q),
// dtau/dq' and dtau/dq by dual numbers through the same Newton-Euler (Dynamics::partials), and
// dq^(d)(s)/ddt from the adjoint of the factored spline system (one right-hand side per joint
// and active row; penalize() sums weighted rows into one per joint). Rows below `fraction` of
// their limit get no gradient (zero row).
//
// Plugs into a gradient engine beside TimeJerkObjective::limit_constraints: call it at the same
// dt on the same thread and append its rows. Right after limit_constraints or penalized_limits
// of the same objective at the same dt it shares their spline; else it solves it again.
#pragma once

#include "timejerk/dynamics/dynamics.hpp"
#include "timejerk/objective/objective.hpp"

#include <Eigen/Core>

#include <vector>

namespace timejerk {

/// The sampled peaks of |tau| / torque_max per joint, where they occur.
struct TorquePeaks {
  Eigen::VectorXd ratio;  ///< (n,) max over the samples of |tau_p| / torque_max_p [-]
  Eigen::VectorXd time;   ///< (n,) the time of that sample [s]
  Eigen::VectorXd torque; ///< (n,) tau_p there (signed) [N m]
};

/// What consecutive evaluations of one planner run share (evaluate's and penalize's `reuse`):
/// the skip decisions (intervals proven below `fraction` - 0.1 by the interval Newton-Euler)
/// and the dt they were proven at, per block of max(8, N / 32) intervals: while a block's
/// intervals and their neighbours stay within 2 % of that dt its decisions are reused instead
/// of proven again, and a reused interval whose knot torques reach the skip level is sampled
/// densely all the same. Not a certificate (check()'s certify_torque is):
/// it only chooses which intervals the rows sample. Owned by one run of one objective, on one
/// thread; a run's results depend only on its own sequence of evaluations (deterministic).
struct TorqueSkipCache {
  Eigen::VectorXd dt;         ///< (N,) where the decisions were proven [s]; empty: none yet
  std::vector<double> skip;   ///< (N,) the proven enclosure ratio of a skipped interval, else -1
  double fraction = -1.0;     ///< the fraction they were proven for
  int proofs = 0;             ///< evaluations that proved the decisions of some block
  int reuses = 0;             ///< evaluations that reused those of every block
  int unskipped = 0;          ///< reused intervals sampled densely (their knots reached the level)
  /// The knots' torques from Dynamics::quadratic_form at each waypoint (q is fixed there, only
  /// q' and q'' move with dt): `knots` (N+1, n) the waypoints they are of (empty: none yet),
  /// `forms` their forms, one after the other. Equal to the Newton-Euler to rounding.
  Eigen::MatrixXd knots;
  std::vector<double> forms;
};

/// What TorqueConstraint::penalize returns beside the rows.
struct PenalizedTorque {
  double penalty = 0.0;      ///< P(c) of the rows c
  Eigen::VectorXd gradient;  ///< (N,) d/ddt_i of sum_j w_j c_j, w = dP/dc (fixed) [1/s]
  int with_gradient = 0;     ///< rows that entered it (weight != 0, at or above the fraction)
};

class TorqueConstraint {
 public:
  /// `torque_max` (n,) or one entry broadcast, finite and > 0 [N m]; `samples` per interval
  /// in [2, 1000]. Throws std::invalid_argument naming the argument.
  TorqueConstraint(Dynamics dynamics, Eigen::VectorXd torque_max, int samples = 16);

  int samples() const { return samples_; }
  const Eigen::VectorXd& torque_max() const { return torque_max_; }
  const Dynamics& dynamics() const { return dynamics_; }

  /// The N rows c_j (see the file comment) at `dt` (N,) [s] for `objective`'s waypoints, and
  /// their Jacobian (N, N) [1/s] for the rows at or above `fraction` (in [0, 1]); `peaks`, when
  /// given, receives the per-joint peaks. Thread-safe like TimeJerkObjective::evaluate (the
  /// Dynamics serialises its KDL calls).
  /// `reuse`, when given, carries the skip decisions between the evaluations of one run
  /// (TorqueSkipCache).
  void evaluate(const TimeJerkObjective& objective, const Eigen::Ref<const Eigen::VectorXd>& dt,
                double fraction, LimitConstraints& out, TorquePeaks* peaks = nullptr,
                TorqueSkipCache* reuse = nullptr) const;

  /// The rows c (N,) of evaluate() into `rows`, the penalty P = penalty(c) (which writes the
  /// weights w = dP/dc, (N,)) and the gradient of sum_j w_j c_j at fixed w: one adjoint solve
  /// with n columns (one per joint) carrying every weighted row, O(N) time and memory (no
  /// Jacobian). Rows below `fraction` of their limit, or with w_j = 0, carry no gradient. What
  /// the augmented-Lagrangian engine adds to TimeJerkObjective::penalized_limits.
  void penalize(const TimeJerkObjective& objective, const Eigen::Ref<const Eigen::VectorXd>& dt,
                double fraction, const LimitPenalty& penalty, Eigen::VectorXd& rows,
                PenalizedTorque& out, TorqueSkipCache* reuse = nullptr) const;

 private:
  void compute(const TimeJerkObjective& objective, const Eigen::Ref<const Eigen::VectorXd>& dt,
               double fraction, LimitConstraints& out, TorquePeaks* peaks,
               const LimitPenalty& penalty, PenalizedTorque* penalized,
               TorqueSkipCache* reuse) const;

  Dynamics dynamics_;
  Eigen::VectorXd torque_max_;
  int samples_;
};

}  // namespace timejerk
