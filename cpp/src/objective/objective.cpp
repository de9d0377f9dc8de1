#include "timejerk/objective/objective.hpp"

#include "objective_workspace.hpp"
#include "timejerk/spline/bernstein.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/spline/spline_system.hpp"
#include "common/thread_pool.hpp"
#include "timejerk/common/validate.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace timejerk {
TimeJerkObjective::TimeJerkObjective(Eigen::MatrixXd waypoints, Eigen::VectorXd vmax,
                                     Eigen::VectorXd amax, std::optional<Eigen::VectorXd> jmax,
                                     double a, double b, int degree,
                                     std::vector<unsigned char> rest, SplineBoundary boundary)
    : waypoints_(std::move(waypoints)),
      a_(a),
      b_(b),
      degree_(degree),
      rest_(std::move(rest)),
      boundary_(std::move(boundary)) {
  require_spline_degree(degree);
  require_waypoints(waypoints_);
  const Eigen::Index n = waypoints_.cols();
  vmax_ = broadcast(vmax, n, "vmax");
  require_positive(vmax_, "vmax");
  amax_ = broadcast(amax, n, "amax");
  require_positive(amax_, "amax");
  if (jmax) {
    jmax_ = broadcast(*jmax, n, "jmax");
    require_positive(*jmax_, "jmax");
  }
  require_nonnegative(a, "a");
  require_nonnegative(b, "b");
  // a = b = 0 makes the fitness 0 for every timing: the optimiser would return any start
  if (a == 0.0 && b == 0.0)
    throw ArgumentError("a and b are both 0: the fitness a T + b J is 0 for every timing; give "
                        "a > 0 (time) or b > 0 (jerk)",
                        ArgumentError("", "b", "", "must be > 0 when a = 0, got 0"));
  if (!rest_.empty() && rest_.size() != static_cast<std::size_t>(waypoints_.rows()))
    argument_message("rest", "rest must have ", waypoints_.rows(), " entries (one per waypoint), got ",
                     rest_.size());
  require_boundary(boundary_, degree, static_cast<int>(n));
  if (boundary_.rest()) boundary_ = SplineBoundary{};
  SplineSystem::increments(waypoints_, increments_);
}

Evaluation TimeJerkObjective::evaluate(const Eigen::Ref<const Eigen::VectorXd>& dt) const {
  require_intervals(dt, dimension());
  Evaluation out;
  evaluate_into(dt, out);
  return out;
}

Evaluation TimeJerkObjective::evaluate(const Eigen::Ref<const Eigen::VectorXd>& dt,
                                       bool gradient) const {
  Evaluation out = evaluate(dt);
  if (gradient) gradient_into(out, true);
  return out;
}

void TimeJerkObjective::evaluate_into(const Eigen::Ref<const Eigen::VectorXd>& dt,
                                      Evaluation& out) const {
  const int N = dimension(), n = dof();
  ObjectiveWorkspace& ws = objective_workspace(degree_);
  ws.prepared = nullptr;
  ws.system.assemble(dt, rest_, boundary_);
  if (boundary_.free_knots() == 0) {
    ws.system.solve(increments_, ws.derivatives);
    ws.increments = &increments_;
  } else {
    ws.free_increments = increments_;
    ws.system.solve_free(ws.free_increments, ws.derivatives);
    ws.increments = &ws.free_increments;
  }
  const RowMatrixXd& increments = *ws.increments;
  // No coefficient is stored: the scan gives the jerk integrals and the hull bounds, and the
  // maxima recompute only the segments they refine.
  ws.jerk_integrals.resize(n);
  ws.hulls.resize(static_cast<std::size_t>(3) * N * n);
  ws.lowers.resize(static_cast<std::size_t>(3) * n);
  ws.maxima.resize(n);

  ws.system.scan(increments, ws.derivatives, ws.jerk_integrals.data(), ws.hulls.data(),
                 ws.lowers.data());

  double T = 0.0;
  for (int j = 0; j < N; ++j) T += dt[j];
  double J = 0.0;
  for (int p = 0; p < n; ++p) J += std::sqrt(ws.jerk_integrals[p] / T);
  out.total_time = T;
  out.jerk = J;
  out.fitness = a_ * T + b_ * J;
  out.feasible = true;
  out.violation = 0.0;
  out.max_velocity.resize(n);
  out.max_acceleration.resize(n);
  out.max_jerk.resize(n);
  for (int d = 1; d <= 3; ++d) {
    const Eigen::VectorXd* limits = this->limits(d);
    Eigen::VectorXd& max = d == 1 ? out.max_velocity : d == 2 ? out.max_acceleration : out.max_jerk;
    ws.system.maxima(increments, ws.derivatives, ws.hulls.data(), ws.lowers.data(), d,
                     limits ? limits->data() : nullptr, ws.maxima.data());
    for (int p = 0; p < n; ++p) {
      const double bound = ws.maxima[p].bound;
      max[p] = bound;
      if (limits && bound > (*limits)[p]) {
        out.feasible = false;
        // bound - limit is exact near the limit, so the excess is > 0 whenever bound > limit.
        out.violation += (bound - (*limits)[p]) / (*limits)[p];
      }
    }
  }
}

EvaluationBatch TimeJerkObjective::evaluate_batch(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                                  int threads) const {
  const int N = dimension(), n = dof();
  if (X.cols() != N)
    argument_error("X", "", "must have shape (M, ", N, "), got (", X.rows(), ", ", X.cols(), ")");
  require_positive(X, "X");
  if (threads < 1) argument_error("threads", "", "must be >= 1, got ", threads);
  if (threads > kMaxThreads)
    argument_error("threads", "", "must be <= ", kMaxThreads, ", got ", threads);
  const Eigen::Index M = X.rows();
  EvaluationBatch out;
  out.total_time.resize(M);
  out.jerk.resize(M);
  out.fitness.resize(M);
  out.violation.resize(M);
  out.feasible.resize(M);
  out.max_velocity.resize(M, n);
  out.max_acceleration.resize(M, n);
  out.max_jerk.resize(M, n);

  auto run = [&](Eigen::Index begin, Eigen::Index end) {
    Evaluation e;
    Eigen::VectorXd dt(N);
    for (Eigen::Index r = begin; r < end; ++r) {
      dt = X.row(r).transpose();
      evaluate_into(dt, e);
      out.total_time[r] = e.total_time;
      out.jerk[r] = e.jerk;
      out.fitness[r] = e.fitness;
      out.violation[r] = e.violation;
      out.feasible[r] = e.feasible;
      out.max_velocity.row(r) = e.max_velocity.transpose();
      out.max_acceleration.row(r) = e.max_acceleration.transpose();
      out.max_jerk.row(r) = e.max_jerk.transpose();
    }
  };
  const int workers =
      static_cast<int>(std::min<Eigen::Index>(threads, std::max<Eigen::Index>(M, 1)));
  if (workers <= 1) {
    run(0, M);
    return out;
  }
  // One contiguous chunk of rows per worker. The pool joins what it started if the OS refuses a
  // thread, and rethrows the error of the lowest failed chunk (whose first failing row stops it),
  // so the outcome does not depend on scheduling.
  ThreadPool pool(workers);
  pool.run(static_cast<std::size_t>(workers), [&](std::size_t w, int) {
    const auto k = static_cast<Eigen::Index>(w);
    run(M * k / workers, M * (k + 1) / workers);
  });
  return out;
}

}  // namespace timejerk
