#include "timejerk/plan/corner_rounding.hpp"

#include "plan/optimize_at.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/plan/check.hpp"
#include "timejerk/plan/path_deviation.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace timejerk {

using detail::optimize_at;

bool chooses_corners(const Task& task) {
  return !task.has_path() && task.knots() == KnotPlacement::automatic && !task.corner_choice();
}

namespace {

bool is_default_sqp(const PlanOptions& options) {
  return options.method == Method::sqp && options.sqp.algorithm == SqpAlgorithm::automatic &&
         options.start.size() == 0;
}

// `a` before `b`: feasible first, then the smaller `key`.
template <class Key>
bool better(const Result& a, const Result& b, Key key) {
  if (a.evaluation.feasible != b.evaluation.feasible) return a.evaluation.feasible;
  return key(a) < key(b);
}

double fitness(const Result& r) { return r.evaluation.fitness; }
double total_time(const Result& r) { return r.evaluation.total_time; }

// Per waypoint segment: whether the plan's certified deviation is within `tolerance` [rad].
std::vector<bool> segments_within(const Result& r, double tolerance) {
  const PathDeviation d =
      path_deviation(r.trajectory.spline(), r.trajectory.task().waypoint_indices());
  std::vector<bool> ok(static_cast<std::size_t>(d.per_segment.size()));
  const double bound = std::max(tolerance, kPathToleranceRounding);
  for (Eigen::Index i = 0; i < d.per_segment.size(); ++i)
    ok[static_cast<std::size_t>(i)] = d.per_segment[i] <= bound;
  return ok;
}

bool all(const std::vector<bool>& ok) {
  return std::all_of(ok.begin(), ok.end(), [](bool b) { return b; });
}

// The corners next to a segment outside the tolerance (segment b joins waypoints b and b+1).
std::set<int> next_to(const std::vector<bool>& ok) {
  std::set<int> out;
  for (std::size_t b = 0; b < ok.size(); ++b)
    if (!ok[b]) {
      out.insert(static_cast<int>(b));
      out.insert(static_cast<int>(b) + 1);
    }
  return out;
}

}  // namespace

Result plan_time_alone(const Task& task, const PlanOptions& options,
                       const IterationCallback& callback) {
  if (task.has_path() || !is_default_sqp(options) || task.settings().b != 0.0)
    return optimize_at(task, options, callback);
  const int n = task.settings().intervals;
  PlanOptions other = options;
  other.sqp.algorithm = n >= kLagrangianBesideIntervals ? SqpAlgorithm::lagrangian
                                                        : SqpAlgorithm::auglag_lbfgs;
  Result first = optimize_at(task, other, callback);
  if (n >= kLagrangianMinIntervals || (n >= kLagrangianBesideIntervals && !task.torque()))
    return first;
  Result second = optimize_at(task, options, callback);
  return better(second, first, total_time) ? std::move(second) : std::move(first);
}

bool plans_layout(const Task& task) {
  return !task.has_path() && task.knots() == KnotPlacement::automatic;
}

Result plan_layout(const Task& task, const PlanOptions& options,
                   const IterationCallback& callback) {
  // Every corner rests: time alone's rest_layout is timed by its knots, each straight stretch
  // a 1-DoF move near its optimum (the optimiser would only move it away from there).
  const CornerChoice none;
  const CornerChoice& choice = task.corner_choice() ? *task.corner_choice() : none;
  const bool timed = choice.flowing.empty() && task.settings().b == 0.0 && !task.torque() &&
                     !task.tool_speed() &&
                     static_cast<int>(task.corners().size()) <= kRestLayoutCorners;
  if (timed && is_default_sqp(options)) {
    PlanOptions uniform = options;
    uniform.method = Method::uniform;
    Result r = optimize_at(task, uniform, callback);
    r.method = Method::knots;  // what planned it (not the uniform dt of method uniform)
    if (r.evaluation.feasible) return r;  // (certified by the task's own scale)
  }
  return plan_time_alone(task, options, callback);
}

Result optimize_corners(const Task& task, const PlanOptions& options,
                        const IterationCallback& callback) {
  const auto start = std::chrono::steady_clock::now();
  if (options.start.size() > 0)
    argument_error("start", "", "cannot be given when the planner chooses the corners of a "
                   "joint path with knots 'auto' (its size is the layout's N)");
  const double tolerance = task.settings().path_tolerance.value_or(0.0);
  const std::vector<int> corners = task.corners();
  const auto M = static_cast<std::size_t>(task.joint_path().rows());

  auto plan = [&](const std::set<int>& flowing, const std::vector<double>& offset) {
    CornerChoice choice{std::vector<int>(flowing.begin(), flowing.end()), offset};
    return plan_layout(task.with_corners(std::move(choice)), options, callback);
  };
  std::vector<Result> found;
  if (tolerance > 0.0 && !corners.empty()) {
    std::set<int> flowing(corners.begin(), corners.end());
    std::vector<double> offset(M, 0.0);
    bool done = false;
    for (int round = 0; round < kCornerRounds && !done; ++round) {
      Result r = plan(flowing, offset);
      const std::vector<bool> ok = segments_within(r, tolerance);
      if (r.evaluation.feasible && all(ok)) {
        found.push_back(std::move(r));
        done = true;
        break;
      }
      // a corner next to a segment beyond the tolerance: knots near it, then nearer, then a
      // stop
      for (int i : next_to(ok)) {
        if (!flowing.count(i)) continue;
        double& o = offset[static_cast<std::size_t>(i)];
        if (o == 0.0) {
          o = tolerance;
        } else if (o > tolerance / 3.0) {
          o *= 0.25;
        } else {
          flowing.erase(i);
          o = 0.0;
        }
      }
      if (flowing.empty()) done = true;
    }
    if (!done) {  // the corners still failing stop; the others keep flowing
      const Result r = plan(flowing, offset);
      for (int i : next_to(segments_within(r, tolerance))) {
        flowing.erase(i);
        offset[static_cast<std::size_t>(i)] = 0.0;
      }
      Result kept = plan(flowing, offset);
      if (kept.evaluation.feasible && all(segments_within(kept, tolerance)))
        found.push_back(std::move(kept));
    }
  }
  if (found.empty() || static_cast<int>(corners.size()) <= kRestLayoutCorners)
    found.push_back(plan_layout(task.with_corners({}), options, callback));
  std::size_t best = 0;
  for (std::size_t k = 1; k < found.size(); ++k)
    if (better(found[k], found[best], fitness)) best = k;
  Result out = std::move(found[best]);
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace timejerk
