#include "timejerk/optimize/sqp.hpp"

#include "lagrangian.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/interrupt.hpp"
#include "timejerk/common/validate.hpp"
#include "timejerk/spline/spline_system.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

namespace timejerk {
namespace {

// Torque rows below this fraction of their limit get no gradient: each row with one costs n
// adjoint columns (its gradient is its own function of dt), the bulk of a torque-limited
// evaluation. As the lagrangian engine does for its rows, a row far from its limit is a
// constant to the local model.
constexpr double kTorqueFraction = 0.9;

// The shared state of NLopt's callbacks: the objective and the constraints are one evaluation
// (NLopt asks for them separately at the same point), cached by the point.
struct Problem {
  const TimeJerkObjective* objective = nullptr;
  const TorqueConstraint* torque = nullptr;  // optional: N more rows after the objective's
  const ToolSpeedConstraint* tool_speed = nullptr;  // optional: rows(N) more after those
  const SqpOptions* options = nullptr;
  LimitConstraintOptions constraint_options;
  double reference = 1.0, scale = 1.0;
  int N = 0;

  std::vector<double> z;  // the cached point (log dt / reference)
  bool cached = false;
  Eigen::VectorXd dt;
  Evaluation e;
  LimitConstraints c, torque_rows, tool_rows;
  TorqueSkipCache torque_cache;  // the torque rows' skip decisions, shared between evaluations

  SqpResult* result = nullptr;
  double best = std::numeric_limits<double>::infinity();
  double least_violation = std::numeric_limits<double>::infinity();
  bool out_of_evaluations = false;
  std::exception_ptr error;

  void at(const double* x) {
    if (cached && std::equal(z.begin(), z.end(), x)) return;
    if (result->evaluations >= options->max_evaluations) {
      out_of_evaluations = true;
      throw nlopt::forced_stop();
    }
    poll_interrupt();  // Ctrl-C (Python) stops the run within one evaluation
    z.assign(x, x + N);
    cached = false;
    for (int i = 0; i < N; ++i) dt[i] = reference * std::exp(x[i]);
    objective->limit_constraints(dt, constraint_options, e, c);
    if (torque) append_torque();
    if (tool_speed) {
      // as for the torque rows: a row below 0.9 of its limit is not located (no gradient)
      tool_speed->evaluate(*objective, dt, std::max(constraint_options.fraction, kTorqueFraction),
                           tool_rows);
      append(tool_rows);
    }
    cached = true;
    ++result->evaluations;
    // Acceptance by the certified bounds: the best feasible point, else the least violation.
    if (e.feasible && e.fitness < best) {
      best = e.fitness;
      keep();
    } else if (!std::isfinite(best) && e.violation < least_violation) {
      least_violation = e.violation;
      keep();
    }
    result->history.push_back({result->evaluations, e.fitness, e.violation, best});
  }

  // The torque rows after the objective's; they join the acceptance test and the violation.
  void append_torque() {
    torque->evaluate(*objective, dt, std::max(constraint_options.fraction, kTorqueFraction),
                     torque_rows, nullptr, &torque_cache);
    append(torque_rows);
  }

  // Rows of a constraint beyond the objective's: they join the acceptance and the violation.
  void append(const LimitConstraints& more) {
    const Eigen::Index rows = c.value.size(), extra = more.value.size();
    c.value.conservativeResize(rows + extra);
    c.value.tail(extra) = more.value;
    c.jacobian.conservativeResize(rows + extra, N);
    c.jacobian.bottomRows(extra) = more.jacobian;
    c.with_gradient += more.with_gradient;
    const double excess = more.value.cwiseMax(0.0).sum();
    e.violation += excess;
    e.feasible = e.feasible && excess == 0.0;
  }

  void keep() {
    result->dt = dt;
    result->evaluation = e;
    result->evaluation.fitness_gradient.resize(0);
    result->evaluation.jerk_gradient.resize(0);
    result->feasible = e.feasible;
  }

  template <typename F>
  void guarded(F&& f) {
    try {
      f();
    } catch (const nlopt::forced_stop&) {
      throw;
    } catch (...) {
      error = std::current_exception();
      throw nlopt::forced_stop();
    }
  }
};

double objective_callback(unsigned n, const double* x, double* grad, void* data) {
  auto& P = *static_cast<Problem*>(data);
  double f = 0.0;
  P.guarded([&] {
    P.at(x);
    f = P.e.fitness / P.scale;
    if (grad)
      for (unsigned i = 0; i < n; ++i) grad[i] = P.e.fitness_gradient[i] * P.dt[i] / P.scale;
  });
  return f;
}

void constraint_callback(unsigned m, double* out, unsigned n, const double* x, double* grad,
                         void* data) {
  auto& P = *static_cast<Problem*>(data);
  P.guarded([&] {
    P.at(x);
    const double margin = P.options->margin;
    for (unsigned r = 0; r < m; ++r) out[r] = P.c.value[r] + margin;
    if (grad)
      for (unsigned r = 0; r < m; ++r)
        for (unsigned i = 0; i < n; ++i)
          grad[static_cast<std::size_t>(r) * n + i] = P.c.jacobian(r, i) * P.dt[i];
  });
}

// Above this many intervals `automatic` runs the O(N) lagrangian engine: the NLopt engines
// form the dense (rows, N) constraint Jacobian every evaluation (SLSQP also a dense QP).
constexpr int kLagrangianIntervals = 300;

nlopt::algorithm algorithm_of(SqpAlgorithm a) {
  switch (a) {
    case SqpAlgorithm::mma: return nlopt::LD_MMA;
    case SqpAlgorithm::ccsaq: return nlopt::LD_CCSAQ;
    case SqpAlgorithm::auglag_lbfgs: return nlopt::AUGLAG;
    default: return nlopt::LD_SLSQP;
  }
}

}  // namespace

void validate(const SqpOptions& o) {
  if (!(o.box_lo > 0.0) || !std::isfinite(o.box_lo))
    argument_error("box_lo", "", "must be finite and > 0, got ", o.box_lo);
  if (!(o.box_hi > o.box_lo) || !std::isfinite(o.box_hi))
    argument_error("box_hi", "", "must be finite and > box_lo = ", o.box_lo, ", got ", o.box_hi);
  if (!(o.reference_interval >= 0.0) || !std::isfinite(o.reference_interval))
    argument_error("reference_interval", "", "must be finite and >= 0, got ", o.reference_interval);
  // the box [box_lo, box_hi] x reference_interval must stay within the spline's interval range
  if (o.reference_interval > 0.0 &&
      !(o.reference_interval * o.box_lo >= kMinIntervalLength &&
        o.reference_interval * o.box_hi <= kMaxIntervalLength))
    argument_error("reference_interval", "", "x [box_lo, box_hi] must stay within [",
                   kMinIntervalLength, ", ", kMaxIntervalLength, "] s, got ", o.reference_interval);
  if (!(o.ftol_rel >= 0.0)) argument_error("ftol_rel", "", "must be >= 0, got ", o.ftol_rel);
  if (!(o.xtol_rel >= 0.0)) argument_error("xtol_rel", "", "must be >= 0, got ", o.xtol_rel);
  if (!(o.gap_rel >= 0.0 && o.gap_rel < 1.0))
    argument_error("gap_rel", "", "must be in [0, 1), got ", o.gap_rel);
  if (o.max_evaluations < 1)
    argument_error("max_evaluations", "", "must be >= 1, got ", o.max_evaluations);
  if (!(o.max_time >= 0.0)) argument_error("max_time", "", "must be >= 0, got ", o.max_time);
  if (!(o.margin >= 0.0 && o.margin < 0.5))
    argument_error("margin", "", "must be in [0, 0.5), got ", o.margin);
  if (!(o.gradient_fraction >= 0.0 && o.gradient_fraction <= 1.0))
    argument_error("gradient_fraction", "", "must be in [0, 1], got ", o.gradient_fraction);
  switch (o.algorithm) {
    case SqpAlgorithm::slsqp: case SqpAlgorithm::mma: case SqpAlgorithm::ccsaq:
    case SqpAlgorithm::auglag_lbfgs: case SqpAlgorithm::lagrangian:
    case SqpAlgorithm::automatic: break;
    default: argument_error("algorithm", "", "must be an SqpAlgorithm, got ", static_cast<int>(o.algorithm));
  }
}

SqpResult sqp_minimize(const TimeJerkObjective& objective,
                       const Eigen::Ref<const Eigen::VectorXd>& start, const SqpOptions& options,
                       const TorqueConstraint* torque, const ToolSpeedConstraint* tool_speed) {
  validate(options);
  const int N = objective.dimension();
  require_size(start, N, "start");
  require_positive(start, "start");
  SqpAlgorithm algorithm = options.algorithm;
  const bool banded = tool_speed && !tool_speed->bands().empty();
  // Time alone without torque rows from kLagrangianTimeAloneIntervals: the lagrangian engine
  // (its two legs end within 0.2 % of SLSQP's best of 10 starts on Task.paper()'s 101
  // waypoints, within 0.4 % of SLSQP on the paths of 49-121 waypoints of bench_dense.py, in a
  // tenth of SLSQP's time).
  const bool alone = !(objective.b() > 0.0) && !torque && N >= kLagrangianTimeAloneIntervals;
  if (algorithm == SqpAlgorithm::automatic)
    // A process band (two-sided tool-speed rows) goes to SLSQP: AUGLAG's penalty subproblems
    // end just outside the band on Task.paper() (0.2 % off), SLSQP converges inside it. A tool
    // limit without bands goes to the lagrangian engine: its rows enter one weighted adjoint
    // solve per evaluation, where the NLopt engines need their dense Jacobian (n adjoint
    // columns per row).
    algorithm = (N > kLagrangianIntervals || tool_speed || alone) && !banded
                    ? SqpAlgorithm::lagrangian
                : objective.b() > 0.0 && !banded ? SqpAlgorithm::auglag_lbfgs
                                                  : SqpAlgorithm::slsqp;
  if (torque && torque->dynamics().dof() != objective.dof())
    argument_error("torque", "", "has ", torque->dynamics().dof(), " joints, the objective ",
                   objective.dof());
  if (algorithm == SqpAlgorithm::lagrangian) {
    // The lagrangian engine penalises the objective's limit rows, the torque rows and the tool
    // rows; the two-sided process bands are constraints of the NLopt engines only.
    if (banded)
      argument_error("algorithm", "", "lagrangian does not take process speeds; use "
                     "automatic or slsqp");
    return lagrangian_minimize(objective, start, options, torque, tool_speed);
  }
  SqpResult result;
  Problem P;
  P.objective = &objective;
  P.torque = torque;
  P.tool_speed = tool_speed;
  P.options = &options;
  P.constraint_options.fraction = options.gradient_fraction;
  P.constraint_options.per_joint = options.per_joint;
  P.N = N;
  P.reference = options.reference_interval > 0.0 ? options.reference_interval : start.mean();
  P.dt.resize(N);
  P.result = &result;
  const double lo = std::log(options.box_lo), hi = std::log(options.box_hi);
  std::vector<double> x(N);
  for (int i = 0; i < N; ++i) x[i] = std::clamp(std::log(start[i] / P.reference), lo, hi);

  P.at(x.data());  // the start: always evaluated, so a feasible start is the floor
  P.scale = std::max(std::abs(P.e.fitness), 1e-300);
  P.cached = true;

  result.algorithm = algorithm;
  nlopt::opt opt(algorithm_of(algorithm), static_cast<unsigned>(N));
  if (algorithm == SqpAlgorithm::auglag_lbfgs) {
    nlopt::opt local(nlopt::LD_LBFGS, static_cast<unsigned>(N));
    local.set_ftol_rel(options.ftol_rel);
    local.set_xtol_rel(options.xtol_rel);
    opt.set_local_optimizer(local);
  }
  opt.set_lower_bounds(std::vector<double>(N, lo));
  opt.set_upper_bounds(std::vector<double>(N, hi));
  opt.set_min_objective(objective_callback, &P);
  const int rows =
      objective.constraint_count(options.per_joint) + (torque ? N : 0) +
      (tool_speed ? tool_speed->rows(N) : 0);
  opt.add_inequality_mconstraint(constraint_callback, &P, std::vector<double>(rows, 0.0));
  opt.set_ftol_rel(options.ftol_rel);
  opt.set_xtol_rel(options.xtol_rel);
  // Our own count (distinct points) caps the run; NLopt's counts calls, some of them cached.
  opt.set_maxeval(options.max_evaluations + 1);
  if (options.max_time > 0.0) opt.set_maxtime(options.max_time);

  nlopt::result code = nlopt::FAILURE;
  std::string stop;
  try {
    double f = 0.0;
    code = opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    code = nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    code = nlopt::ROUNDOFF_LIMITED;
    stop = "round-off limited";
  } catch (const std::exception& err) {
    code = nlopt::FAILURE;
    stop = err.what();
  }
  if (P.error) std::rethrow_exception(P.error);
  result.nlopt_result = static_cast<int>(code);
  if (!result.feasible) {
    result.status = SqpStatus::infeasible;
    result.message = concat("no certified-feasible point in ", result.evaluations,
                            " evaluations; least violation ", result.evaluation.violation);
  } else if (P.out_of_evaluations || code == nlopt::MAXEVAL_REACHED ||
             code == nlopt::MAXTIME_REACHED) {
    result.status = SqpStatus::max_evaluations;
    result.message = concat("stopped at ", result.evaluations, " evaluations");
  } else if (code == nlopt::SUCCESS || code == nlopt::FTOL_REACHED ||
             code == nlopt::XTOL_REACHED || code == nlopt::STOPVAL_REACHED) {
    result.status = SqpStatus::converged;
    result.message = concat("converged in ", result.evaluations, " evaluations");
  } else {
    result.status = SqpStatus::stalled;
    result.message = concat("the solver stopped early (", stop.empty() ? "nlopt code " : stop,
                            stop.empty() ? concat(static_cast<int>(code)) : std::string(),
                            ") after ", result.evaluations, " evaluations; best feasible kept");
  }
  return result;
}

}  // namespace timejerk
