// Internal: one run's state of the augmented-Lagrangian engine (lagrangian.cpp's header
// comment): its tracked evaluations, the uniform scale onto the limits, and the time-alone
// tightening (lagrangian_tighten.cpp), apart from the polish that lagrangian.cpp drives.
#pragma once

#include "timejerk/common/interrupt.hpp"
#include "timejerk/optimize/sqp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace timejerk::lagrangian_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Uniform scales land this far inside the limits: the certified bounds are at most 1e-6
// relative above the true maxima, so 3e-6 keeps the scaled point certified feasible.
constexpr double kScalePad = 3e-6;
// Scales more onto the limits from a moving end's start (Run::scaled).
constexpr int kMovingRescales = 4;
// Excess (as a time scale) within which Run::scaled retries at 1 + 1e-5 steps.
constexpr double kRoundOff = 1e-4;
// A rescale further than this is not tried (the excess is not one a uniform scale removes).
constexpr double kMovingRescaleAbove = 2.0;

struct Budget {};  // thrown when max_evaluations or max_time is reached

struct Run {
  const TimeJerkObjective& objective;
  const SqpOptions& options;
  SqpResult& result;
  const TorqueConstraint* torque = nullptr;
  Eigen::VectorXd torque_rows;  // (N,) |tau| / torque_max - 1 at the last evaluation
  PenalizedTorque pt;
  TorqueSkipCache torque_cache;  // the torque rows' skip decisions, shared between evaluations
  // Tool rows without process bands (ToolSpeedConstraint: N speed rows, then N acceleration
  // rows with a tool_acceleration_max), penalised like the torque rows.
  const ToolSpeedConstraint* tool = nullptr;
  Eigen::VectorXd tool_rows;
  PenalizedTorque ptool;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  double best = kInf, least_violation = kInf;
  int coarse_evaluations = 0;  // spent on coarser levels (coarse_start), not in the history
  bool out_of_budget = false;
  Evaluation e;
  PenalizedLimits pl;

  void check_budget() {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (result.evaluations + coarse_evaluations >= options.max_evaluations ||
        (options.max_time > 0.0 && elapsed >= options.max_time)) {
      out_of_budget = true;
      throw Budget{};
    }
    poll_interrupt();
  }

  // One evaluation of the certified objective and the penalized limits at dt (and the torque
  // rows, penalised by `torque_penalty`), tracked.
  void evaluate(const Eigen::VectorXd& dt, double fraction, const LimitPenalty& penalty,
                const LimitPenalty& torque_penalty = LimitPenalty(),
                const LimitPenalty& tool_penalty = LimitPenalty(),
                const Eigen::VectorXd* flat_below = nullptr) {
    check_budget();
    objective.penalized_limits(dt, fraction, penalty, e, pl, flat_below);
    static const LimitPenalty zero = [](const Eigen::VectorXd& c, Eigen::VectorXd& w) {
      w.setZero(c.size());
      return 0.0;
    };
    if (tool) {
      tool->penalize(objective, dt, fraction, tool_penalty ? tool_penalty : zero, tool_rows,
                     ptool);
      absorb(ptool, tool_rows);
    }
    if (torque) {
      torque->penalize(objective, dt, fraction, torque_penalty ? torque_penalty : zero,
                       torque_rows, pt, &torque_cache);
      absorb(pt, torque_rows);
    }
    ++result.evaluations;
    if (e.feasible && e.fitness < best) {
      best = e.fitness;
      keep(dt);
    } else if (!std::isfinite(best) && e.violation < least_violation) {
      least_violation = e.violation;
      keep(dt);
    }
    result.history.push_back({result.evaluations, e.fitness, e.violation, best});
  }

  // Extra rows (tool or torque), penalised as `p`, added to the evaluation: their penalty and
  // gradient to the Lagrangian, their excess over the limits (`rows` > 0) to the violation.
  void absorb(const PenalizedTorque& p, const Eigen::VectorXd& rows) {
    pl.value += p.penalty;
    pl.penalty += p.penalty;
    if (p.with_gradient) pl.gradient += p.gradient;
    const double excess = rows.cwiseMax(0.0).sum();
    e.violation += excess;
    e.feasible = e.feasible && excess == 0.0;
  }

  void keep(const Eigen::VectorXd& dt) {
    result.dt = dt;
    result.evaluation = e;
    result.feasible = e.feasible;
  }

  // The uniform factor s that puts the certified maxima of e on their limits (s < 1 shrinks).
  double limit_scale() const {
    double s = 0.0;
    const int n = objective.dof();
    for (int p = 0; p < n; ++p) {
      s = std::max(s, e.max_velocity[p] / objective.vmax()[p]);
      s = std::max(s, std::sqrt(e.max_acceleration[p] / objective.amax()[p]));
      if (objective.jmax()) s = std::max(s, std::cbrt(e.max_jerk[p] / (*objective.jmax())[p]));
    }
    // the inertial torques scale like the accelerations (gravity does not: scaled() iterates)
    if (torque) s = std::max(s, std::sqrt(std::max(1.0 + torque_rows.maxCoeff(), 0.0)));
    if (tool) s = std::max(s, tool_ratio());
    return s * (1.0 + kScalePad);
  }

  // The largest time-scale ratio of the tool rows (speed: 1 + c, acceleration: sqrt(1 + c)),
  // of interval j only when j >= 0.
  double tool_ratio(int j = -1) const {
    const Eigen::Index N = objective.dimension();
    double r = 0.0;
    for (Eigen::Index m = 0; m < tool_rows.size(); ++m) {
      if (j >= 0 && m % N != j) continue;
      const double c = std::max(1.0 + tool_rows[m], 0.0);
      r = std::max(r, m < N ? c : std::sqrt(c));
    }
    return r;
  }

  // The time-scale ratio of interval j at the last evaluation: the largest (peak / limit)^(1/d)
  // over its joints and limited quantities (d = 1, 2, 3 for velocity, acceleration, jerk; the
  // torque rows count like an acceleration, the tool rows by tool_ratio).
  // With `c` (PenalizedLimits::constraints of an earlier evaluation) for the joint rows.
  double interval_ratio(int j) const { return interval_ratio(j, pl.constraints); }
  double interval_ratio(int j, const Eigen::VectorXd& c) const {
    const int N = objective.dimension(), n = objective.dof(), Q = objective.limited_quantities();
    double r = 0.0;
    for (int q = 0; q < Q; ++q)
      for (int p = 0; p < n; ++p) {
        const double ratio =
            std::max(1.0 + c[(static_cast<Eigen::Index>(q) * N + j) * n + p], 0.0);
        r = std::max(r, q == 0 ? ratio : q == 1 ? std::sqrt(ratio) : std::cbrt(ratio));
      }
    if (torque) r = std::max(r, std::sqrt(std::max(1.0 + torque_rows[j], 0.0)));
    if (tool) r = std::max(r, tool_ratio(j));
    return r;
  }

  // dt (evaluated last, e holds its maxima) scaled onto the limits and evaluated; for b > 0 the
  // scale only grows (shrinking trades J for T, which the polish decides).
  Eigen::VectorXd scaled(const Eigen::VectorXd& dt, double fraction, const LimitPenalty& none) {
    double s = limit_scale();
    if (objective.b() > 0.0 && e.feasible) s = std::max(s, 1.0);
    if (!(s > 0.0) || !std::isfinite(s)) return dt;
    Eigen::VectorXd out = dt * s;
    evaluate(out, fraction, none);
    // A moving end does not scale exactly (its state is held while the intervals grow): the
    // scale again from the new maxima while the violation falls (bench_splice.py's
    // 200-waypoint splices: the forward-backward start 0.39 over its limits after one scale,
    // certified after two or three).
    // (Not once a certified point evaluated is better: scaling up lengthens it further.)
    for (int retry = 0; retry < kMovingRescales && !e.feasible && !objective.boundary().rest() &&
                        !(e.fitness > best);
         ++retry) {
      const double violation = e.violation, again = limit_scale();
      if (!(again > 1.0) || !(again < kMovingRescaleAbove)) break;
      const Eigen::VectorXd before = out;
      out *= again;
      evaluate(out, fraction, none);
      if (!(e.violation < violation)) {
        out = before;  // scaling up makes it worse (a long first piece of a full start state)
        evaluate(out, fraction, none);
        break;
      }
    }
    // round-off at the limit (not an excess a moving end left: the retries do not reach it)
    for (int retry = 0; retry < 3 && !e.feasible && limit_scale() < 1.0 + kRoundOff; ++retry) {
      out *= 1.0 + 1e-5;
      evaluate(out, fraction, none);
    }
    // Torques over their limit after the scale (gravity does not scale): slow down further.
    for (int retry = 0; torque && retry < 20 && !e.feasible && torque_rows.maxCoeff() > 0.0;
         ++retry) {
      out *= std::sqrt(1.0 + torque_rows.maxCoeff()) * (1.0 + 1e-4);
      evaluate(out, fraction, none);
    }
    return out;
  }
};

// Phase 2: per-interval tightening for time alone; `x` certified feasible. A damped Jacobi
// iteration y <- y * rho^gamma, rho_j the largest (peak / limit)^(1/d) of interval j over its
// joints and limited quantities, towards "every interval touches a limit" (which the
// time-optimal timing satisfies). Each iterate is judged by its duration after the uniform
// scale onto the certified limits, s T(y) (exact: time scaling is exact), one evaluation per
// iterate; the iteration is not monotone, so the best iterate is kept and certified at the
// end. Stops after `patience` iterates without a gain of 1e-6.
Eigen::VectorXd tighten(Run& run, Eigen::VectorXd x, double fraction, int iterations,
                        double gamma, int patience);

// With a jerk limit (time alone, no torque or tool rows): an evaluated point `y` whose limit
// rows are `constraints` (PenalizedLimits::constraints at y) and whose duration after the
// uniform scale onto the limits is `uniform` [s], lengthened locally instead: each interval j
// by the largest (1 + c)^(1/d) of the rows exceeding their limits around it, spread smoothly
// over the neighbouring intervals, for up to stretch_rounds() evaluations; the round whose
// uniform-scale estimate is least is then scaled onto the limits (Run::scaled) and returned.
// Why: a uniform scale pays for the worst row over the whole motion. On dense knots with a
// binding jerk limit the rows that exceed are local (the spread coarse start's first intervals
// at a rest end, 6.8x the jerk limit; a stretch of velocity rows at each subproblem's end),
// and the uniform scale lost 1.98x / 1.1x of the duration there.
Eigen::VectorXd stretched(Run& run, const Eigen::VectorXd& y, const Eigen::VectorXd& constraints,
                          double uniform, double fraction);

// The evaluations stretched() spends at most (besides Run::scaled's).
constexpr int stretch_rounds() { return 6; }

// How lengthened() spreads an interval's excess onto its neighbours.
struct Lengthening {
  int reach = 0;         // neighbours on each side an interval's factor reaches [intervals]
  bool taper = false;    // the factor falls off by a raised cosine over the reach (else flat)
  int box = 0;           // then three box means of this half-width smooth it (0: none)
  double cap = kInf;     // the largest log factor of an interval per round
  double over = 0.0;     // a round runs while some interval's log ratio exceeds this
  int rounds = 0;        // at most this many rounds, one evaluation each
};

// The one local lengthening of stretched() and fit_locally(): from `dt` (its joint rows `c`, its
// uniform-scale estimate `best` [s]), each round lengthens every interval over its limits by
// its ratio (Run::interval_ratio, as a log factor capped at how.cap), spread as `how` says,
// and evaluates. Returns the round whose uniform-scale estimate is least (`best` updated;
// `dt` itself when none is less), evaluated last when it is not `dt` or `start_evaluated`.
Eigen::VectorXd lengthened(Run& run, const Eigen::VectorXd& dt, Eigen::VectorXd c, double& best,
                           bool start_evaluated, const Lengthening& how, double fraction);

// A start `dt` over its limits in a few places (a coarse level's timing spread onto dense
// knots, starts.cpp) lengthened locally: up to `steps` times, each interval over its limits by
// its ratio (Run::interval_ratio), the factor spread over `reach` neighbours on each side by a
// raised cosine (on dense knots a lone lengthened interval is itself a jump in the lengths,
// which the spline turns into new peaks beside it), never shortened; one evaluation per step.
// Returns the step whose uniform scale onto the limits is the shortest, evaluated last (not
// scaled).
Eigen::VectorXd fit_locally(Run& run, Eigen::VectorXd dt, double fraction, int steps, int reach);

// A splice's subproblem end `dt` (evaluated last: its rows are the run's) repaired interval by
// interval into `y`: every interval next to one over a limit lengthened by the square
// (kRepairGain) of the largest ratio (Run::interval_ratio) of itself and its two neighbours,
// times 1 + kRepairPad; false when no interval is over, or one by more than kRepairAbove.
// Why the neighbours and the square: a peak at a knot depends on both intervals beside it, and
// the spline spreads a lengthened interval's slack onto its neighbours; on a 200-waypoint splice
// the plain ratio left 45-60 % of the excess per step, the square with the neighbours certified
// in one step (two at most) on each of its subproblem ends.
constexpr double kRepairPad = 1e-5;
constexpr int kRepairs = 4;
// Intervals further over than this ratio: no repair (a last step onto the limits, not a search).
constexpr double kRepairAbove = 1.05;
constexpr double kRepairGain = 2.0;
bool repaired(const Run& run, const Eigen::VectorXd& dt, Eigen::VectorXd& y);

}  // namespace timejerk::lagrangian_detail
