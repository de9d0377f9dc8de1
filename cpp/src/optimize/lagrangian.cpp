// The augmented-Lagrangian engine (SqpAlgorithm::lagrangian): every iteration costs O(N) time
// and memory in the number of intervals N.
//
//   1. Start. The given start, scaled uniformly onto the limits (a uniform time scale s scales
//      the spline exactly: |q'| by 1/s, |q''| by 1/s^2, |q'''| by 1/s^3, and the fitness knows
//      T and J in closed form), and for time alone (b = 0) also a forward-backward pass over
//      the knots (TOPP on the knot polyline), scaled the same way; the better is kept. Time
//      alone above kCoarseAbove intervals (without torque rows) also starts from a coarse
//      level: the same problem on every kCoarseStride-th knot, solved by this engine
//      (recursively), its lengths spread back smoothly and lengthened locally where they
//      exceed the limits (starts.cpp), scaled; when that
//      start wins, the tightening is skipped and the polish stops once it stalls. With jerk in
//      the fitness (b > 0) from a moving end state: also the forward-backward pass, from the
//      end states' speeds along the path.
//   2. Time alone only: tightening. Each interval is scaled by its own largest peak ratio
//      (peak / limit)^(1/d) over its joints and limited quantities (a Jacobi fixed point of
//      "every interval touches a limit", which the time-optimal timing satisfies), damped, then
//      the whole dt is scaled back onto the certified limits; a step is kept only if the
//      certified duration drops.
//   3. Polish: the PHR augmented Lagrangian of the per-(quantity, segment, joint) constraints
//      c + margin <= 0, c = peak / limit - 1, minimised by NLopt's L-BFGS (bound constrained,
//      in z = log(dt / reference)) with the gradient of the whole Lagrangian from one adjoint
//      solve (TimeJerkObjective::penalized_limits); multipliers updated, the penalty raised
//      when the violation does not fall. Each subproblem's end point is scaled onto the limits
//      and certified. It ends when the multipliers settled (ftol_rel), or with
//      SqpOptions::gap_rel once a settled subproblem's end certifies within gap_rel of itself.
//      After a subproblem with no row active (zero multipliers) the next one is the same
//      function, so it runs longer (kLongestSubproblem) rather than restarting L-BFGS.
// With a jerk limit (time alone at rest ends, no torque or tool rows) the coarse start and each
// subproblem's end are also lengthened locally where their rows exceed the limits, then scaled
// (stretched(), lagrangian_tighten.cpp): the uniform scale pays for a local excess everywhere.
// Acceptance is by the certified bounds only, as in the NLopt engines: the result is the best
// certified-feasible point evaluated, whatever phase produced it.
// With torque limits their N rows (TorqueConstraint, at its samples) join every phase: the
// uniform scale onto the limits grows until they hold (a time scale s divides the inertial
// torques by s^2 but not gravity, so it is iterated), the tightening counts their ratio like an
// acceleration's, and the polish penalises them with their own multipliers, their gradient from
// one more adjoint solve with n columns (TorqueConstraint::penalize).
#include "lagrangian.hpp"
#include "lagrangian_run.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/interrupt.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

namespace timejerk {
namespace {

using namespace lagrangian_detail;

// Per augmented-Lagrangian subproblem. On bench_dense.py's M = 1000 path: 20 / 40 / 80 / 120
// evaluations end at 12.04 / 11.85 / 11.78 / 11.75 s (TOPP-RA 11.585) in 707 / 695 / 1292 /
// 1562 evaluations; 80 is the least that meets 1.02x there.
constexpr int kInnerEvaluations = 80;
// Time alone above this many intervals starts from a coarse level of every kCoarseStride-th
// knot (coarse_start).
constexpr int kCoarseAbove = 400;
constexpr int kCoarseStride = 10;
// The polish from a coarse start ends after two subproblems in a row gain less than this
// (relative) on the plan returned, less than kCoarseStall on a coarse level (a start for a
// denser one, whose quality carries over).
constexpr double kStall = 1e-3;
constexpr double kCoarseStall = 3e-4;
// The spread coarse timing's local fit (fit_locally): at most kFitSteps lengthenings, each
// reaching kFitReach neighbours on either side; kept when its uniform scale onto the limits
// ends within kFitLoss of the coarse level's duration. bench_dense.py's 6-joint path: at
// M = 1500 the plain spread needs a uniform 1.029 (its duration 11.945 s, the polish then ends
// at 11.936 s, 1.030x TOPP-RA), the fitted one starts at 11.638 s, 0.43 % above the coarse
// level's 11.588 s (reach 10 / 40: 1.029 / 0.59 %). At M = 1000 the fit lands 1.7 % above the
// coarse level and the polish from it stops earlier (1.021x where the plain spread reaches
// 1.012x): kept only within 0.5 %, and only without jmax (coarse_start).
constexpr int kFitSteps = 6;
constexpr int kFitReach = 20;
constexpr double kFitLoss = 5e-3;
// Time alone from the engine's own starts ends the same way once two subproblems in a row gain
// less than this (from the start of the polish). bench_dense.py's 6-joint path at M = 100
// (max_evaluations 3000, CPU time under load): 11.6276 s (0.994x TOPP-RA) in 533 evaluations,
// 0.09 s, where it ran on to 11.6245 s in 762, 0.11 s (3e-4: 11.6247 s in 697).
constexpr double kTimeAloneStall = 1e-3;
// With SqpOptions::gap_rel: the PHR measure of infeasibility and complementarity below which a
// subproblem's end counts as settled (its multipliers near the optimum's). On 30 + 10 splices
// onto 20 / 200 waypoints (bench_splice.py's cases), with gap_rel 1e-4: 1e-3 ended within
// 2e-5 / 1e-4 of the converged fitness in 27 % / 30 % fewer evaluations; 3e-3 (gap 3e-4) within
// 7e-5 / 3e-4. Subproblems of 25 evaluations instead of kInnerEvaluations met the same test up
// to 1 % above the converged fitness: the test needs the subproblem itself well solved.
constexpr double kGapViolation = 1e-3;
// A run given a rival fitness (lagrangian_run) ends after this many subproblems of the polish
// when its best certified fitness is not below the rival's. bench_dense.py's 6-joint path at
// M = 100 / 150 / 300: the second leg of time alone beats the first only at its end if at all
// (+0.013 % at M = 100, in 523 more evaluations); on Task.paper()'s waypoints it beats the
// first within its second subproblem and goes on to 1.0140x TOPP-RA (1.0225x after the first).
constexpr int kRivalSubproblems = 3;
// A subproblem after one that ended with no row active grows to at most this many times the
// inner evaluations.
constexpr int kLongestSubproblem = 4;

// Phase 3 state: the PHR augmented Lagrangian and NLopt's L-BFGS on it.
struct Polish {
  Run* run = nullptr;
  double reference = 1.0, scale = 1.0, mu = 1.0, margin = 0.0, fraction = 0.5;
  Eigen::VectorXd lambda, torque_lambda, tool_lambda, dt;
  // Per limit row: below this c its PHR term is -lambda^2 / (2 mu) with zero weight, whatever
  // c is (lambda + mu (c + margin) <= 0), so penalized_limits need not locate its peak
  // (flat_rows; the same value and gradient to the bit, ~5x fewer peaks located).
  Eigen::VectorXd flat;

  // flat for the current lambda and mu, 1e-9 inside the kink (rounding in the test).
  void flat_rows() {
    flat.resize(lambda.size());
    for (Eigen::Index m = 0; m < lambda.size(); ++m) flat[m] = -lambda[m] / mu - margin - 1e-9;
  }
  std::exception_ptr error;
  LimitPenalty penalty, torque_penalty, tool_penalty;

  // The PHR term of rows c with multipliers `l`.
  double phr(const Eigen::VectorXd& c, Eigen::VectorXd& w, Eigen::VectorXd& l) const {
    double value = 0.0;
    if (l.size() != c.size()) l.setZero(c.size());
    for (Eigen::Index m = 0; m < c.size(); ++m) {
      const double g = c[m] + margin, t = l[m] + mu * g;
      if (t > 0.0) {
        value += l[m] * g + 0.5 * mu * g * g;
        w[m] = scale * t;
      } else {
        value -= 0.5 * l[m] * l[m] / mu;
      }
    }
    return scale * value;
  }

  Polish() {
    penalty = [this](const Eigen::VectorXd& c, Eigen::VectorXd& w) { return phr(c, w, lambda); };
    torque_penalty = [this](const Eigen::VectorXd& c, Eigen::VectorXd& w) {
      return phr(c, w, torque_lambda);
    };
    tool_penalty = [this](const Eigen::VectorXd& c, Eigen::VectorXd& w) {
      return phr(c, w, tool_lambda);
    };
  }
};

double polish_callback(unsigned n, const double* x, double* grad, void* data) {
  auto& P = *static_cast<Polish*>(data);
  try {
    for (unsigned i = 0; i < n; ++i) P.dt[i] = P.reference * std::exp(x[i]);
    P.run->evaluate(P.dt, P.fraction, P.penalty, P.torque_penalty, P.tool_penalty, &P.flat);
    if (grad)
      for (unsigned i = 0; i < n; ++i) grad[i] = P.run->pl.gradient[i] * P.dt[i] / P.scale;
    return P.run->pl.value / P.scale;
  } catch (...) {
    P.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

// The multigrid start for time alone on dense knots: the same problem on every kCoarseStride-th
// knot (coarse_knots), solved by this engine (recursively coarser while it is still dense) with
// at most half the budget, its lengths spread onto the dense knots (prolong_dt, near the rest
// knots in the forward-backward pass's shape) and fitted locally onto the limits (fit_locally)
// when that loses little; not yet scaled. Its evaluations count against the budget. Empty when
// the coarse level fails.
// On bench_dense.py's 6-joint path at M = 1000 the spread of the M = 100 optimum (11.634 s),
// scaled onto the limits, starts at 12.49 s where the forward-backward start gives 15.6 s.
SqpResult minimize(const TimeJerkObjective& objective, const Eigen::Ref<const Eigen::VectorXd>& start,
                   const SqpOptions& options, const TorqueConstraint* torque, double stall,
                   int& spent, const ToolSpeedConstraint* tool = nullptr,
                   int inner = kInnerEvaluations, double rival = kInf);

Eigen::VectorXd coarse_start(Run& run, const Eigen::VectorXd& start, double reference,
                             double fraction) {
  const TimeJerkObjective& obj = run.objective;
  const std::vector<int> knots = coarse_knots(obj, kCoarseStride);
  const int K = static_cast<int>(knots.size()) - 1;
  if (K < 2 || K * 2 > obj.dimension()) return {};
  Eigen::MatrixXd q(K + 1, obj.dof());
  std::vector<unsigned char> rest;
  for (int k = 0; k <= K; ++k) {
    q.row(k) = obj.waypoints().row(knots[k]);
    if (!obj.rest().empty()) rest.push_back(obj.rest()[static_cast<std::size_t>(knots[k])]);
  }
  SqpOptions options = run.options;
  const int remaining = options.max_evaluations - run.result.evaluations - run.coarse_evaluations;
  options.max_evaluations = remaining / 2;
  if (options.max_evaluations < 1) return {};
  options.reference_interval = reference * obj.dimension() / K;
  if (options.max_time > 0.0) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - run.started).count();
    options.max_time = 0.5 * std::max(options.max_time - elapsed, 1e-3);
  }
  try {
    const TimeJerkObjective coarse(q, obj.vmax(), obj.amax(), obj.jmax(), obj.a(), obj.b(),
                                   obj.degree(), rest, obj.boundary());
    int spent = 0;
    const SqpResult r =
        minimize(coarse, restrict_dt(knots, start), options, nullptr, kCoarseStall, spent);
    run.coarse_evaluations += spent;
    if (!r.feasible) return {};
    // The spread shaped by the forward-backward pass near the rest knots, fitted locally
    // onto the limits; kept when its uniform scale onto the limits stays within kFitLoss of
    // the coarse duration. Else the plain spread, as if the fit had not run: its points do not
    // stay the run's best either (the polish would start from them, without the coarse
    // start's stop).
    // Not with jmax: on bench_dense.py's path at M = 10000 with jmax 20 the fitted spread was
    // kept and the plan ended 1.8 % longer (20.944 s, where the plain spread gives 20.582 s).
    if (obj.jmax()) return prolong_dt(knots, r.dt);
    const double best = run.best, least = run.least_violation;
    const Eigen::VectorXd kept_dt = run.result.dt;
    const Evaluation kept_evaluation = run.result.evaluation;
    const bool kept_feasible = run.result.feasible;
    const Eigen::VectorXd fitted =
        fit_locally(run, prolong_dt(knots, r.dt, rest_shape(obj, knots, kCoarseStride)),
                    fraction, kFitSteps, kFitReach);
    if (run.limit_scale() * run.e.total_time <= (1.0 + kFitLoss) * r.evaluation.total_time)
      return fitted;
    run.best = best;
    run.least_violation = least;
    run.result.dt = kept_dt;
    run.result.evaluation = kept_evaluation;
    run.result.feasible = kept_feasible;
    return prolong_dt(knots, r.dt);
  } catch (const Error&) {  // a coarse spline the double precision cannot hold
    return {};
  } catch (const ArgumentError&) {  // coinciding coarse knots
    return {};
  }
}

}  // namespace

SqpResult lagrangian_run(const TimeJerkObjective& objective,
                         const Eigen::Ref<const Eigen::VectorXd>& start, const SqpOptions& options,
                         const TorqueConstraint* torque, const ToolSpeedConstraint* tool,
                         int inner_evaluations, double rival) {
  int spent = 0;
  return minimize(objective, start, options, torque, kStall, spent, tool,
                  inner_evaluations > 0 ? inner_evaluations : kInnerEvaluations, rival);
}

namespace {

// lagrangian_run; `stall`: the polish's relative gain per subproblem below which it ends
// from a coarse start; `spent`: the evaluations of this level and every coarser one; `inner`:
// the L-BFGS evaluations per subproblem.
SqpResult minimize(const TimeJerkObjective& objective, const Eigen::Ref<const Eigen::VectorXd>& start,
                   const SqpOptions& options, const TorqueConstraint* torque, double stall,
                   int& spent, const ToolSpeedConstraint* tool, int inner, double rival) {
  const int N = objective.dimension();
  SqpResult result;
  result.algorithm = SqpAlgorithm::lagrangian;
  Run run{objective, options, result};
  run.torque = torque;
  run.tool = tool;
  const LimitPenalty none;
  // Rows below 0.9 of their limit are not located (their PHR weight is zero unless their
  // multiplier is large): half the cost per evaluation at M = 1000, the same result.
  const double fraction = std::max(options.gradient_fraction, 0.9);
  const bool time_alone = !(objective.b() > 0.0);
  // Local lengthening besides the uniform scale (stretched(): the coarse start and each
  // subproblem's end) where a jerk limit binds; at rest ends only (where it was measured: a
  // moving end's splice counts its evaluations, and the uniform scale is exact only at rest).
  const bool stretch =
      time_alone && objective.jmax() && !torque && !tool && objective.boundary().rest();
  std::string stop;
  bool converged = false, from_coarse = false;
  try {
    // 1. Starts, scaled onto the limits.
    const double reference0 =
        options.reference_interval > 0.0 ? options.reference_interval : start.mean();
    Eigen::VectorXd x = start;
    free_head(objective, x);
    x = x.cwiseMax(options.box_lo * reference0).cwiseMin(options.box_hi * reference0);
    run.evaluate(x, fraction, none);
    x = run.scaled(x, fraction, none);
    double fx = run.e.feasible ? run.e.fitness : kInf;
    // The forward-backward pass (from the end states' path speeds with `moving_ends`) as a
    // start, scaled; kept when it certifies better.
    const auto forward_backward = [&](bool moving_ends) {
      try {
        Eigen::VectorXd y = forward_backward_start(objective, moving_ends);
        free_head(objective, y);
        run.evaluate(y, fraction, none);
        y = run.scaled(y, fraction, none);
        if (run.e.feasible && run.e.fitness < fx) {
          x = y;
          fx = run.e.fitness;
        }
      } catch (const Error&) {  // a spline the double precision cannot hold: skip this start
      }
    };
    if (time_alone) {
      forward_backward(false);
      if (!torque && !tool && N > kCoarseAbove) {
        Eigen::VectorXd y = coarse_start(run, x, reference0, fraction);
        if (y.size() == N) {
          run.evaluate(y, fraction, none);
          Eigen::VectorXd local;
          if (stretch) {
            const Eigen::VectorXd c = run.pl.constraints;
            local = stretched(run, y, c, run.limit_scale() * run.e.total_time, fraction);
            if (local.size() == 0) run.evaluate(y, fraction, none);
          }
          y = local.size() == N ? local : run.scaled(y, fraction, none);
          if (run.e.feasible && run.e.fitness < fx) {
            x = y;
            fx = run.e.fitness;
            from_coarse = true;
          }
        }
      }
      // 2. Tightening (not from a coarse level's timing: near the optimum already, and its
      // Jacobi step is unstable on dense knots).
      if (std::isfinite(fx) && !from_coarse) x = tighten(run, x, fraction, 400, 1.0, 15);
    } else if (!objective.boundary().rest()) {
      // With jerk in the fitness from a moving end: the forward-backward pass from the end
      // states' path speeds too (the uniform scale of the baseline, which a moving end does not
      // scale exactly, starts 2.5-5.6x above the optimum of a 200-waypoint splice, this 1.2x),
      // no tightening (it gained nothing on those splices).
      forward_backward(true);
    }
    // From a moving end no start may certify (its state does not scale): the least violating
    // point evaluated (Run::keep), not the first start (bench_splice.py's 200-waypoint
    // splices: the forward-backward start scaled to 9e-3 over its limits, where the uniform
    // start stayed 12.5 over at 1.5x the duration).
    if (result.feasible || (!objective.boundary().rest() && result.dt.size() == N)) x = result.dt;
    // 3. Polish.
    Polish P;
    P.run = &run;
    P.reference = x.mean();
    P.scale = std::max(std::abs(run.best < kInf ? run.best : result.evaluation.fitness), 1e-300);
    P.margin = options.margin;
    P.fraction = fraction;
    P.mu = 100.0 / N;  // multipliers ~ 1/N each (dT/dz_i = dt_i)
    P.dt.resize(N);
    P.lambda.setZero(static_cast<Eigen::Index>(objective.limited_quantities()) * N *
                     objective.dof());
    // The box is relative to the given reference interval, else to the scaled start (the
    // given start may be far off the limits), and always holds the start.
    const double box_reference = options.reference_interval > 0.0 ? reference0 : P.reference;
    std::vector<double> z(N);
    for (int i = 0; i < N; ++i) z[i] = std::log(x[i] / P.reference);
    const double lo = std::min(std::log(options.box_lo * box_reference / P.reference),
                               *std::min_element(z.begin(), z.end()));
    const double hi = std::max(std::log(options.box_hi * box_reference / P.reference),
                               *std::max_element(z.begin(), z.end()));
    double previous_violation = kInf, previous_best = run.best;
    int stalled = 0, stalled_alone = 0, length = inner;
    for (int outer = 0; outer < 30; ++outer) {
      nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(N));
      opt.set_lower_bounds(std::vector<double>(N, lo));
      opt.set_upper_bounds(std::vector<double>(N, hi));
      opt.set_min_objective(polish_callback, &P);
      opt.set_ftol_rel(std::max(options.ftol_rel, 1e-12));
      opt.set_xtol_rel(options.xtol_rel);
      // Short subproblems: the multipliers, not the subproblem's last digits, carry the
      // progress (the peaks switch between located maxima: L-BFGS creeps near the end).
      opt.set_maxeval(length);
      P.flat_rows();
      double f = 0.0;
      try {
        opt.optimize(z, f);
      } catch (const nlopt::forced_stop&) {
      } catch (const nlopt::roundoff_limited&) {
      } catch (const std::runtime_error& err) {
        stop = err.what();
      }
      if (P.error) std::rethrow_exception(P.error);
      // The subproblem's end point: its constraints, then scaled onto the limits.
      for (int i = 0; i < N; ++i) P.dt[i] = P.reference * std::exp(z[i]);
      run.evaluate(P.dt, fraction, none);
      const Eigen::VectorXd c = run.pl.constraints, ct = run.torque_rows, cs = run.tool_rows;
      const double end_fitness = run.e.fitness, uniform = run.limit_scale() * run.e.total_time;
      // A fast plan (gap_rel > 0) first repairs the end interval by interval (only the
      // intervals over a limit grow): a uniform scale pays for a local excess over the whole
      // duration, which on 200 waypoints kept the gap test below from passing for several
      // subproblems more (bench_splice.py). Not certified: the uniform scale as before.
      double scaled_fitness = kInf;
      if (options.gap_rel > 0.0 && !run.e.feasible) {
        Eigen::VectorXd y = P.dt;
        for (int k = 0; k < kRepairs && !run.e.feasible && repaired(run, Eigen::VectorXd(y), y);
             ++k) {
          run.evaluate(y, fraction, none);
          if (run.e.feasible) scaled_fitness = run.e.fitness;
        }
      }
      if (!(scaled_fitness < kInf)) {
        run.scaled(P.dt, fraction, none);
        if (run.e.feasible) scaled_fitness = run.e.fitness;
      }
      // the end made certified: certified, and the best so far
      const bool end_certified = scaled_fitness <= run.best;
      // the end lengthened locally, then scaled: another certified candidate
      if (stretch) stretched(run, P.dt, c, uniform, fraction);
      // The PHR measure of infeasibility and complementarity: |max(g, -lambda / mu)|.
      double violation = 0.0;
      for (Eigen::Index m = 0; m < c.size(); ++m) {
        const double g = c[m] + P.margin;
        violation = std::max(violation, std::abs(std::max(g, -P.lambda[m] / P.mu)));
        P.lambda[m] = std::max(0.0, P.lambda[m] + P.mu * g);
      }
      if (torque) {
        if (P.torque_lambda.size() != ct.size()) P.torque_lambda.setZero(ct.size());
        for (Eigen::Index m = 0; m < ct.size(); ++m) {
          const double g = ct[m] + P.margin;
          violation = std::max(violation, std::abs(std::max(g, -P.torque_lambda[m] / P.mu)));
          P.torque_lambda[m] = std::max(0.0, P.torque_lambda[m] + P.mu * g);
        }
      }
      if (tool) {
        if (P.tool_lambda.size() != cs.size()) P.tool_lambda.setZero(cs.size());
        for (Eigen::Index m = 0; m < cs.size(); ++m) {
          const double g = cs[m] + P.margin;
          violation = std::max(violation, std::abs(std::max(g, -P.tool_lambda[m] / P.mu)));
          P.tool_lambda[m] = std::max(0.0, P.tool_lambda[m] + P.mu * g);
        }
      }
      const double gain = previous_best - run.best;
      // A fast plan (gap_rel > 0): this subproblem settled (violation below kGapViolation)
      // and its end, scaled onto the limits, certified within gap_rel of its own fitness.
      // Unlike a stall of the certified best, this cannot end on subproblems that certify
      // nothing while the multipliers still move: it asks the end itself to certify.
      if (options.gap_rel > 0.0 && end_certified && violation < kGapViolation &&
          scaled_fitness <= end_fitness * (1.0 + options.gap_rel)) {
        converged = true;
        break;
      }
      if (violation < 1e-6 && std::isfinite(run.best) &&
          gain <= options.ftol_rel * std::abs(run.best)) {
        converged = true;
        break;
      }
      // From a coarse level's timing the polish only trims: it ends when two subproblems in a
      // row gain less than `stall` of the duration (bench_dense.py: M = 10000 gains
      // nothing on its start, M = 1000 creeps by 1e-5 per subproblem after its first 1.5 %).
      // With tool rows likewise: each subproblem then gains less and less as the located peaks
      // of the N tool rows switch (Task.paper() at 0.15 m/s: +0.08 % on the fitness after ~300
      // evaluations, where the ftol_rel end takes ~850).
      stalled = gain <= stall * std::abs(run.best) ? stalled + 1 : 0;
      // Time alone (without torque rows) from the engine's own starts: the same stop at
      // kTimeAloneStall, on the level returned only (not on a coarse level, whose plan is a
      // denser level's start: M = 10000 ended 0.07 % longer with the stop on its levels too).
      stalled_alone = gain <= kTimeAloneStall * std::abs(run.best) ? stalled_alone + 1 : 0;
      if (time_alone && !torque && !tool && !from_coarse && stall == kStall &&
          stalled_alone * inner >= 2 * kInnerEvaluations &&
          std::isfinite(run.best)) {
        converged = true;
        break;
      }
      if ((from_coarse || tool) && stalled >= 2 && std::isfinite(run.best)) {
        converged = true;
        break;
      }
      // A rival fitness (lagrangian_legs.cpp's second leg): not beaten within
      // kRivalSubproblems subproblems, the run ends.
      if (rival < kInf && outer + 1 >= kRivalSubproblems && !(run.best < rival)) {
        stop = "the rival not beaten";
        break;
      }
      previous_best = run.best;
      // No row active and every multiplier zero: the next subproblem is this one again, so it
      // goes on longer instead of restarting L-BFGS's memory every `inner` evaluations.
      length = violation == 0.0 ? std::min(2 * length, kLongestSubproblem * inner) : inner;
      if (violation > 0.25 * previous_violation) P.mu *= 3.0;
      previous_violation = violation;
    }
    if (!converged && stop.empty()) stop = "outer iterations exhausted";
  } catch (const Budget&) {
  }
  if (!result.feasible) {
    result.status = SqpStatus::infeasible;
    result.message = concat("no certified-feasible point in ", result.evaluations,
                            " evaluations; least violation ", result.evaluation.violation);
  } else if (run.out_of_budget) {
    result.status = SqpStatus::max_evaluations;
    result.message = concat("stopped at ", result.evaluations, " evaluations");
  } else if (converged) {
    result.status = SqpStatus::converged;
    result.message = concat("converged in ", result.evaluations, " evaluations");
  } else {
    result.status = SqpStatus::stalled;
    result.message = concat("the solver stopped early (", stop, ") after ", result.evaluations,
                            " evaluations; best feasible kept");
  }
  if (run.coarse_evaluations > 0)
    result.message += concat(" (and ", run.coarse_evaluations, " on coarser levels of the knots)");
  spent = result.evaluations + run.coarse_evaluations;
  return result;
}

}  // namespace

}  // namespace timejerk
