#include "timejerk/objective/tool_speed_constraint.hpp"

#include "objective_workspace.hpp"
#include "timejerk/common/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace timejerk {

ToolSpeedConstraint::ToolSpeedConstraint(Robot robot, double tool_speed_max, int samples)
    : robot_(std::move(robot)), tool_speed_max_(tool_speed_max), samples_(samples) {
  if (!(std::isfinite(tool_speed_max) && tool_speed_max > 0.0))
    argument_error("tool_speed_max", "", "must be finite and > 0 [m/s], got ", tool_speed_max);
  if (!(samples >= 2 && samples <= 1000))
    argument_error("tool_samples", "", "must be in [2, 1000], got ", samples);
}

ToolSpeedConstraint::ToolSpeedConstraint(Robot robot, double tool_speed_max, int samples,
                                         std::vector<ProcessBand> bands)
    : robot_(std::move(robot)), tool_speed_max_(tool_speed_max), samples_(samples),
      bands_(std::move(bands)) {
  if (!(tool_speed_max > 0.0))
    argument_error("tool_speed_max", "", "must be > 0 [m/s], got ", tool_speed_max);
  if (!(samples >= 2 && samples <= 1000))
    argument_error("tool_samples", "", "must be in [2, 1000], got ", samples);
  int next = 0;
  for (const ProcessBand& b : bands_) {
    if (!(b.first >= next && b.last >= b.first && std::isfinite(b.speed) && b.speed > 0.0))
      argument_error("bands", "", "must be disjoint, in order, with finite speeds > 0; got "
                     "intervals ", b.first, "..", b.last, " at ", b.speed, " m/s");
    next = b.last + 1;
  }
}

int ToolSpeedConstraint::rows(int N) const {
  int count = N;
  for (const ProcessBand& b : bands_) count += b.last - b.first + 1;
  return count;
}

void ToolSpeedConstraint::evaluate(const TimeJerkObjective& objective,
                                   const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                                   LimitConstraints& out) const {
  const int N = objective.dimension(), n = objective.dof();
  if (n != robot_.dof())
    argument_error("objective", "", "has ", n, " joints, the robot ", robot_.dof());
  if (!(fraction >= 0.0 && fraction <= 1.0))
    argument_error("fraction", "", "must be in [0, 1], got ", fraction);
  if (!bands_.empty() && bands_.back().last >= N)
    argument_error("objective", "", "has ", N, " intervals; the process bands reach interval ",
                   bands_.back().last);
  objective.evaluate(dt);  // validates dt; leaves its spline in this thread's workspace
  ObjectiveWorkspace& ws = objective_workspace(objective.degree());
  const Eigen::MatrixXd& W = objective.waypoints();
  const RowMatrixXd increments = W.bottomRows(N) - W.topRows(N);
  ws.adjoint.prepare(ws.system, increments, ws.derivatives);

  // Each row: interval j, sign +1 (upper: peak / limit - 1) or -1 (lower: 1 - min / limit).
  struct Row {
    int j;
    double sign, limit;
  };
  std::vector<Row> rows;
  rows.reserve(static_cast<std::size_t>(this->rows(N)));
  const double free_limit = std::isfinite(tool_speed_max_)
                                ? (1.0 - kToolSpeedMargin) * tool_speed_max_
                                : std::numeric_limits<double>::infinity();
  for (int j = 0; j < N; ++j) rows.push_back({j, 1.0, free_limit});
  for (const ProcessBand& b : bands_)
    for (int j = b.first; j <= b.last; ++j) {
      rows[j].limit = std::min(free_limit, (1.0 + kProcessRipple - kProcessMargin) * b.speed);
      rows.push_back({j, -1.0, (1.0 - kProcessRipple + kProcessMargin) * b.speed});
    }

  Eigen::VectorXd q(n), qd(n);
  const auto state = [&](int j, double s) {
    for (int k = 0; k < n; ++k) {
      q[k] = W(j, k) + ws.adjoint.segment_value(0, k, j, s);
      qd[k] = ws.adjoint.segment_value(1, k, j, s);
    }
  };
  // J_v(q) qd; a built-in arm's closed-form Jacobian without allocations (the hot loop)
  const std::optional<UrParameters> ur = robot_.ur_parameters();
  const auto velocity = [&](const Eigen::VectorXd& at, const Eigen::VectorXd& rate) {
    if (ur) {
      const Vector6d q6 = at, qd6 = rate;
      return Eigen::Vector3d(ur_jacobian(*ur, q6).topRows<3>() * qd6);
    }
    return Eigen::Vector3d(robot_.jacobian(at).topRows(3) * rate);
  };
  const auto speed_at = [&](int j, double s) {
    state(j, s);
    return velocity(q, qd).norm();
  };
  const std::size_t R = rows.size();
  std::vector<double> value(R, 0.0), where(R, 0.0), sampled(samples_);
  const double step = 1.0 / (samples_ - 1);
  for (std::size_t r = 0; r < R; ++r) {
    const auto [j, sign, limit] = rows[r];
    // f = sign * speed, maximised: the peak for an upper row, the minimum for a lower row
    const auto f = [&, j = j, sign = sign](double s) { return sign * speed_at(j, s); };
    int best = 0;
    for (int l = 0; l < samples_; ++l) {
      sampled[l] = f(l * step);
      if (sampled[l] > sampled[best]) best = l;
    }
    double top = sampled[best], at_top = best * step;
    if (best > 0 && best < samples_ - 1) {  // the parabola's vertex between the neighbours
      const double a = sampled[best - 1], b = sampled[best], c = sampled[best + 1];
      const double curvature = a - 2.0 * b + c;
      if (curvature < 0.0) {
        const double s = (best + std::clamp(0.5 * (a - c) / curvature, -1.0, 1.0)) * step;
        const double v = f(s);
        if (v > top) top = v, at_top = s;
      }
    }
    // the row's value: peak / limit - 1 (upper) or 1 - min / limit (lower)
    const auto row_value = [&, sign = sign, limit = limit](double g) {
      return sign > 0.0 ? g / limit - 1.0 : 1.0 + g / limit;
    };
    // A row that gets a gradient: its extreme polished to the local one in s (Newton steps
    // on central differences), where the fixed-s gradient is exact (envelope theorem).
    const bool gradient = sign < 0.0 || row_value(top) >= fraction - 1.0 || limit < free_limit;
    if (gradient && at_top > 0.0 && at_top < 1.0) {
      const double lo = std::max(0.0, at_top - step), hi = std::min(1.0, at_top + step);
      constexpr double delta = 1e-4;
      double at = at_top;
      for (int it = 0; it < 4; ++it) {
        const double f0 = f(at), fp = f(std::min(at + delta, 1.0)), fm = f(std::max(at - delta, 0.0));
        const double g = (fp - fm) / (2.0 * delta), H = (fp - 2.0 * f0 + fm) / (delta * delta);
        if (!(H < 0.0)) break;
        const double next = std::clamp(at - g / H, lo, hi);
        const bool done = std::abs(next - at) < 1e-12;
        at = next;
        if (done) break;
      }
      const double v = f(at);
      if (v >= top) top = v, at_top = at;
    }
    value[r] = std::isfinite(limit) ? row_value(top) : -1.0;
    where[r] = gradient && std::isfinite(limit) ? at_top : -1.0;  // -1: no gradient
  }
  out.value.resize(static_cast<Eigen::Index>(R));
  std::vector<std::size_t> active;
  std::vector<int> columns;
  for (std::size_t r = 0; r < R; ++r) {
    out.value[static_cast<Eigen::Index>(r)] = value[r];
    if (where[r] >= 0.0) {
      active.push_back(r);
      for (int k = 0; k < n; ++k) columns.push_back(k);
    }
  }
  out.jacobian.setZero(static_cast<Eigen::Index>(R), N);
  out.with_gradient = static_cast<int>(active.size());
  if (active.empty()) return;
  ws.adjoint.begin(columns);
  constexpr double kStep = 1e-6;  // [rad], central differences of J_v q' in q
  for (std::size_t a = 0; a < active.size(); ++a) {
    const Row& row = rows[active[a]];
    const int j = row.j;
    const double s = where[active[a]];
    state(j, s);
    const Eigen::MatrixXd Jv = robot_.jacobian(q).topRows(3);
    const Eigen::Vector3d v = Jv * qd;
    const double norm = v.norm();
    if (!(norm > 0.0)) continue;
    // d row / d speed = sign / limit for both kinds of row
    const Eigen::Vector3d u = v * (row.sign / (norm * row.limit));
    const Eigen::VectorXd d_qd = Jv.transpose() * u;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += kStep, qm[k] -= kStep;
      const Eigen::Vector3d dv = (velocity(qp, qd) - velocity(qm, qd)) / (2.0 * kStep);
      const int c = static_cast<int>(a) * n + k;
      ws.adjoint.seed_value(c, 0, k, j, s, u.dot(dv));
      ws.adjoint.seed_value(c, 1, k, j, s, d_qd[k]);
    }
  }
  ws.gradients.resize(static_cast<Eigen::Index>(columns.size()), N);
  ws.adjoint.finish(ws.gradients.data());
  for (std::size_t a = 0; a < active.size(); ++a)
    out.jacobian.row(static_cast<Eigen::Index>(active[a])) =
        ws.gradients.middleRows(static_cast<Eigen::Index>(a) * n, n).colwise().sum();
}

}  // namespace timejerk
