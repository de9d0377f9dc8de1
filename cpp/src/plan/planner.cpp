#include "timejerk/plan/planner.hpp"

#include "plan/optimize_at.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"
#include "timejerk/plan/corner_rounding.hpp"
#include "tool_start.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>
#include <limits>

namespace timejerk {

void validate(const PlanOptions& options) {
  require_positive(options.box_lo, "box_lo");
  require_positive(options.box_hi, "box_hi");
  if (!(options.box_hi > options.box_lo))
    argument_error("box_hi", "", "must be > box_lo, got box_lo = ", options.box_lo,
                   ", box_hi = ", options.box_hi);
  if (static_cast<int>(options.method) < 0 || static_cast<int>(options.method) >= kMethodCount)
    argument_error("method", "", "is not a valid Method, got ", static_cast<int>(options.method));
  if (options.method == Method::knots)
    argument_error("method", "", "knots is what a plan timed by its knots reports, not a method "
                   "to ask for; use uniform (the task's baseline times) or sqp");
  if (is_swarm_method(options.method) || options.method == Method::hpso_sqp) {
    SwarmOptions swarm = options.swarm;
    swarm.method = options.method == Method::hpso_sqp ? Method::hpso : options.method;
    validate(swarm);
  }
  if (is_sqp_method(options.method)) validate(options.sqp);
  if (options.start.size() > 0 && options.method != Method::sqp)
    argument_error("start", "", "is only used by method sqp, got method ",
                   to_string(options.method));
}

namespace {

// The SQP's least margin on a task with process segments [-].
constexpr double kProcessSqpMargin = 1e-4;

// The swarm's search over dt in the box; an interval vector the spline system cannot solve
// (timejerk::Error: dt ratios beyond ~1e7, far outside any sane box) ranks last instead of
// ending the run.
SwarmResult search(const TimeJerkObjective& objective, const TorqueConstraint* torque,
                   const ToolSpeedConstraint* tool_speed, const Eigen::VectorXd& uniform,
                   const PlanOptions& options, const IterationCallback& callback) {
  SwarmOptions swarm = options.swarm;
  swarm.method = options.method == Method::hpso_sqp ? Method::hpso : options.method;
  const ParticleSwarm optimizer(swarm);
  return optimizer.minimize(
      [&objective, torque, tool_speed](const Eigen::Ref<const Eigen::VectorXd>& dt) {
        try {
          const Evaluation e = objective.evaluate(dt);
          double violation = e.violation;
          LimitConstraints rows;  // the torque and tool-speed excesses join the violation
          if (torque) {
            torque->evaluate(objective, dt, 1.0, rows);
            violation += rows.value.cwiseMax(0.0).sum();
          }
          if (tool_speed) {
            tool_speed->evaluate(objective, dt, 1.0, rows);
            violation += rows.value.cwiseMax(0.0).sum();
          }
          return PointValue(e.fitness, violation);
        } catch (const Error&) {
          return PointValue(std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity());
        }
      },
      options.box_lo * uniform, options.box_hi * uniform, uniform, callback);
}

// The process segments' intervals of `dt` set to their arc length over the process speed (the
// SQP's start then holds the speeds roughly; the rest stays as it was).
void process_start(const Task& task, Eigen::VectorXd& dt) {
  if (!task.tool_speed() || !task.has_path()) return;
  const Eigen::VectorXd& S = task.arc_lengths();
  for (const ProcessBand& b : task.tool_speed()->bands())
    for (int j = b.first; j <= b.last; ++j) dt[j] = std::max(S[j + 1] - S[j], 1e-9) / b.speed;
}

// A plan with process segments that is not feasible is an error, never a slower result: it
// names the first process interval whose speed band (or joint limits) fails.
void require_processes(const Task& task, const TimeJerkObjective& objective,
                       const Eigen::VectorXd& dt, double violation, const std::string& search) {
  const ToolSpeedConstraint* tool = task.tool_speed();
  if (!tool || tool->bands().empty()) return;
  LimitConstraints rows;
  tool->evaluate(objective, dt, 1.0, rows);
  const int N = objective.dimension();
  const Path& path = task.path();
  const Eigen::VectorXd& S = task.arc_lengths();
  int lower = N;
  for (const ProcessBand& b : tool->bands()) {
    for (int j = b.first; j <= b.last; ++j, ++lower) {
      const double up = rows.value[j], down = rows.value[lower];
      if (up <= 0.0 && down <= 0.0) continue;
      const double s = std::max(S[j], path.segment_starts()[static_cast<std::size_t>(b.segment)]);
      const Eigen::Vector3d x = path.position(s);
      throw ProcessSpeedError(
          concat("path.segments[", b.segment, "]: no plan within the limits holds the process "
                 "speed ", b.speed, " m/s (+-", 100.0 * kProcessRipple, " %); it fails first on "
                 "interval ", j, " of 0..", N - 1, " from s = ", s, " m, point (", x[0], ", ",
                 x[1], ", ", x[2], ") m, where the tool speed leaves the band by ",
                 100.0 * std::max(up, down), " %; lower the speed or raise the limits",
                 search.empty() ? "" : " (", search, search.empty() ? "" : ")"),
          b.segment, s, -1);
    }
  }
  const ProcessBand& b = tool->bands().front();
  throw ProcessSpeedError(
      concat("path.segments[", b.segment, "]: no plan found holds the process speeds and the "
             "joint limits together (least violation ", violation, "); lower the speed, raise "
             "the limits or add intervals", search.empty() ? "" : " (", search,
             search.empty() ? "" : ")"),
      b.segment, path.segment_starts()[static_cast<std::size_t>(b.segment)], -1);
}

}  // namespace

Result detail::optimize_at(const Task& task, const PlanOptions& options,
                           const IterationCallback& callback) {
  const auto start = std::chrono::steady_clock::now();
  const TimeJerkObjective objective = task.objective();
  const Eigen::VectorXd uniform = task.uniform_dt();

  SwarmResult run;
  SqpResult sqp;
  if (options.method == Method::uniform || options.method == Method::sqp) {
    run.x = uniform;
    run.evaluations = options.method == Method::uniform ? 1 : 0;
    run.seed = options.swarm.seed;
  } else {
    run = search(objective, task.torque(), task.tool_speed(), uniform, options, callback);
  }
  if (is_sqp_method(options.method) && run.status != SwarmStatus::cancelled) {
    SqpOptions sqp_options = options.sqp;
    // The box [box_lo, box_hi] x reference must hold the baseline: a joint-space task's is not
    // uniform (its S-curve shape), and clamping its longest interval into a box around its
    // first one made a feasible start infeasible. For a Cartesian task every entry is equal.
    sqp_options.reference_interval = uniform.maxCoeff();
    // A process band is two-sided: SLSQP ends up to ~2e-5 outside it with the default margin
    // 1e-5 (the dispensing example at 0.05 and 0.06 m/s); 1e-4 ends inside.
    if (task.tool_speed() && !task.tool_speed()->bands().empty())
      sqp_options.margin = std::max(sqp_options.margin, kProcessSqpMargin);
    Eigen::VectorXd from =
        options.method == Method::sqp && options.start.size() > 0 ? options.start : run.x;
    if (options.method == Method::sqp && options.start.size() == 0) {
      process_start(task, from);
      // a tool limit without process bands: a start that already respects it (tool_start.hpp)
      if (task.tool_speed() && task.tool_speed()->bands().empty())
        from = detail::tool_start(objective, *task.tool_speed(), from);
    }
    sqp = sqp_minimize(objective, from, sqp_options, task.torque(), task.tool_speed());
    run.x = sqp.dt;
    run.evaluations += sqp.evaluations;
    for (const SqpIteration& it : sqp.history) run.history.push_back(it.best_fitness);
    run.iterations = static_cast<int>(run.history.size());
  }
  Result result(Trajectory(task, run.x));
  result.sqp = std::move(sqp);
  result.method = options.method;
  result.evaluation = objective.evaluate(run.x);
  if (task.torque()) {  // sampled torque limits join the acceptance (as in the planners)
    LimitConstraints rows;
    task.torque()->evaluate(objective, run.x, 1.0, rows);
    const double excess = rows.value.cwiseMax(0.0).sum();
    result.evaluation.violation += excess;
    result.evaluation.feasible = result.evaluation.feasible && excess == 0.0;
  }
  if (task.tool_speed()) {  // likewise the sampled tool-speed rows
    LimitConstraints rows;
    task.tool_speed()->evaluate(objective, run.x, 1.0, rows);
    const double excess = rows.value.cwiseMax(0.0).sum();
    result.evaluation.violation += excess;
    result.evaluation.feasible = result.evaluation.feasible && excess == 0.0;
  }
  if (options.method != Method::uniform && !result.evaluation.feasible)
    require_processes(task, objective, run.x, result.evaluation.violation,
                      result.sqp.message.empty() ? "" : concat("SQP: ", result.sqp.message));
  run.fitness = result.evaluation.fitness;  // the search saw the same (uniform: no search)
  run.violation = result.evaluation.violation;
  run.feasible = result.evaluation.feasible;
  result.swarm = std::move(run);
  if (task.has_path() && (task.settings().tolerance || task.settings().orientation_tolerance)) {
    DeviationOptions deviation;
    deviation.orientation = task.settings().orientation_tolerance.has_value();
    result.deviation = cartesian_deviation(task, result.trajectory.spline(), deviation);
  }
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace {

using detail::optimize_at;

// The certified deviation of `result` in tolerances (> 1: outside them).
double tolerance_ratio(const TaskSettings& s, const CartesianDeviation& d) {
  double ratio = 0.0;
  if (s.tolerance) ratio = std::max(ratio, d.position / *s.tolerance);
  if (s.orientation_tolerance) ratio = std::max(ratio, d.orientation / *s.orientation_tolerance);
  return ratio;
}

// Throws the error of a moving-state plan outside the tolerance and beyond the limits (see
// optimize_to_tolerance): a BoundaryStateError naming the moving end and the joint limit the
// plan exceeds most (a plain Error when only other rows, torque or tool speed, are exceeded).
[[noreturn]] void throw_unfollowable(const Task& task, int intervals, const Result& planned) {
  const Evaluation& e = planned.evaluation;
  const CartesianDeviation& d = planned.deviation;
  const std::string end = task.boundary().start.size() != 0 ? "start" : "end";
  const std::string head =
      concat("the tolerance cannot be met from the moving ", end, " state: at ", intervals,
             " intervals the certified deviation is ", d.position, " m, ", d.orientation,
             " rad, and the plan exceeds its limits");
  const std::string tail =
      "; more intervals only shorten the first (last) one, which then turns that state faster, "
      "so no plan within the limits follows the path within the tolerance from it";
  int joint = -1;
  double worst = 1.0, value = 0.0, limit = 0.0;
  std::string quantity;
  auto consider = [&](const Eigen::VectorXd& max, const Eigen::VectorXd& lim, const char* name) {
    for (Eigen::Index j = 0; j < max.size(); ++j)
      if (max[j] / lim[j] > worst)
        worst = max[j] / lim[j], joint = static_cast<int>(j), value = max[j], limit = lim[j],
        quantity = name;
  };
  consider(e.max_velocity, task.vmax(), "velocity");
  consider(e.max_acceleration, task.amax(), "acceleration");
  if (task.jmax()) consider(e.max_jerk, *task.jmax(), "jerk");
  if (joint < 0) throw Error(concat(head, " (its torque or tool-speed rows)", tail));
  const char* unit = quantity == "velocity" ? "rad/s" : quantity == "acceleration" ? "rad/s^2"
                                                                                 : "rad/s^3";
  throw BoundaryStateError(
      concat(head, ": joint ", joint + 1, " ", quantity, " ", value, " ", unit, " > ",
             quantity == "velocity" ? "vmax " : quantity == "acceleration" ? "amax " : "jmax ",
             limit, " by ", value - limit, " ", unit, tail),
      end, joint, quantity, value, limit);
}

// The smallest N within the task's tolerances (see optimize()).
Result optimize_to_tolerance(const Task& task, const PlanOptions& options,
                             const IterationCallback& callback) {
  const auto start = std::chrono::steady_clock::now();
  if (options.start.size() > 0)
    argument_error("start", "", "cannot be given when a tolerance chooses N (its size is N)");
  // A full start state needs its free knots and a waypoint after them: N >= m + 1.
  const int fewest = task.boundary().free_knots() + 1;
  int lo = fewest - 1, hi = kMaxIntervals + 1;  // largest N known outside, smallest known within
  std::optional<Result> best;
  std::vector<std::array<double, 3>> rows;
  std::vector<std::pair<int, double>> seen;  // (N, ratio)
  std::optional<ProcessSpeedError> refused;  // the last N that could not hold a process speed
  // Plans at n intervals and records it (a plan within the tolerances is the new best); the
  // ratio of its certified deviation to the tolerances, or nullopt: n cannot hold a process speed.
  auto plan_at = [&](int n) -> std::optional<double> {
    TaskSettings s = task.settings();
    s.intervals = n;
    std::optional<Result> planned;
    try {
      planned.emplace(optimize_at(n == task.settings().intervals ? task : task.with_settings(s),
                                  options, callback));
    } catch (const ProcessSpeedError& e) {
      refused.emplace(e);
      return std::nullopt;
    } catch (const UnreachableError&) {
      // A coarser sampling than one already planned whose waypoints jump more than
      // max_joint_step: too few intervals, outside like a deviation above tolerance.
      if (rows.empty()) throw;
      return std::nullopt;
    }
    const double ratio = tolerance_ratio(task.settings(), planned->deviation);
    // From rest a plan can always slow down; from a moving state more intervals shorten the
    // first (or last) one, which then needs more acceleration to turn that state: outside the
    // tolerance and beyond the limits, larger N only fails slower. The error names the limit
    // the plan exceeds most (joint, quantity, excess) and the moving end.
    if (ratio > 1.0 && !planned->evaluation.feasible && !task.boundary().rest() && !best)
      throw_unfollowable(task, n, *planned);
    rows.push_back({static_cast<double>(n), planned->deviation.position,
                    planned->deviation.orientation});
    seen.emplace_back(n, ratio);
    if (ratio <= 1.0) {
      hi = n;
      best.emplace(std::move(*planned));
    }
    return ratio;
  };
  int N = std::clamp(task.settings().intervals, fewest, kMaxIntervals);
  for (int plan = 0; plan < 16; ++plan) {
    const std::optional<double> planned = plan_at(N);
    if (!planned) {
      // too few intervals to hold a process speed: outside, like a deviation above tolerance
      lo = std::max(lo, N);
      if (hi <= lo + 1 || lo >= kMaxIntervals) break;
      N = hi <= kMaxIntervals ? (lo + hi) / 2 : std::min(2 * lo, kMaxIntervals);
      continue;
    }
    const double ratio = *planned;
    if (ratio > 1.0) lo = N;
    if (hi <= lo + 1 || (hi <= kMaxIntervals && hi - lo <= 0.02 * hi)) break;
    if (lo >= kMaxIntervals) break;
    // deviation ~ N^-e: e from the last two plans (2 for a first guess), aim just within
    double e = 2.0;
    if (seen.size() >= 2) {
      const auto& [n1, r1] = seen[seen.size() - 2];
      const auto& [n2, r2] = seen.back();
      if (n1 != n2 && r1 > 0.0 && r2 > 0.0)
        e = std::clamp(std::log(r1 / r2) / std::log(static_cast<double>(n2) / n1), 1.0, 4.0);
    }
    const double aim = ratio > 0.0 ? N * std::pow(ratio / 0.97, 1.0 / e) : 0.5 * N;
    int next = static_cast<int>(std::ceil(aim));
    const int top = std::min(hi, kMaxIntervals + 1);
    if (next <= lo || next >= top) next = top > kMaxIntervals ? std::min(2 * lo, kMaxIntervals)
                                                             : (lo + top) / 2;
    if (next <= lo || next >= hi) next = (lo + hi) / 2;
    N = std::clamp(next, fewest, kMaxIntervals);
  }
  // The certified deviation of an optimised dt is not monotone in N (each N has its own
  // optimum, within ~15 % of a smooth trend): probe below the bracket, smallest first.
  if (best)
    for (double fraction : {0.82, 0.86, 0.9, 0.94, 0.97}) {
      const int probe = static_cast<int>(std::floor(fraction * hi));
      if (probe < fewest || probe >= hi ||
          std::any_of(seen.begin(), seen.end(), [&](const auto& p) { return p.first == probe; }))
        continue;
      // (a probe that cannot hold a process speed is passed over)
      if (const std::optional<double> ratio = plan_at(probe); ratio && *ratio <= 1.0) break;
    }
  if (!best && refused) throw *refused;
  if (!best)
    throw Error(concat("the tolerance cannot be met with up to ", lo, " intervals (certified ",
                       "deviation ", rows.back()[1], " m, ", rows.back()[2], " rad)"));
  Result out = std::move(*best);
  out.interval_search.resize(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (int c = 0; c < 3; ++c) out.interval_search(static_cast<Eigen::Index>(k), c) = rows[k][c];
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace

Result optimize(const Task& task, const PlanOptions& options, const IterationCallback& callback) {
  validate(options);
  const TaskSettings& s = task.settings();
  if (task.has_path() && (s.tolerance || s.orientation_tolerance) && !s.intervals_fixed)
    return optimize_to_tolerance(task, options, callback);
  if (chooses_corners(task)) return optimize_corners(task, options, callback);
  if (plans_layout(task)) return plan_layout(task, options, callback);
  return plan_time_alone(task, options, callback);
}

}  // namespace timejerk
