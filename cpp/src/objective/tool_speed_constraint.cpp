#include "timejerk/objective/tool_speed_constraint.hpp"

#include "objective_workspace.hpp"
#include "timejerk/common/errors.hpp"

#include <algorithm>
#include <cmath>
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

void ToolSpeedConstraint::evaluate(const TimeJerkObjective& objective,
                                   const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                                   LimitConstraints& out) const {
  const int N = objective.dimension(), n = objective.dof();
  if (n != robot_.dof())
    argument_error("objective", "", "has ", n, " joints, the robot ", robot_.dof());
  if (!(fraction >= 0.0 && fraction <= 1.0))
    argument_error("fraction", "", "must be in [0, 1], got ", fraction);
  objective.evaluate(dt);  // validates dt; leaves its spline in this thread's workspace
  ObjectiveWorkspace& ws = objective_workspace(objective.degree());
  const Eigen::MatrixXd& W = objective.waypoints();
  const RowMatrixXd increments = W.bottomRows(N) - W.topRows(N);
  ws.adjoint.prepare(ws.system, increments, ws.derivatives);
  const double limit = (1.0 - kToolSpeedMargin) * tool_speed_max_;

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
  std::vector<double> ratio(N, 0.0), where(N, 0.0), sampled(samples_);
  const double step = 1.0 / (samples_ - 1);
  for (int j = 0; j < N; ++j) {
    int best = 0;
    for (int l = 0; l < samples_; ++l) {
      sampled[l] = speed_at(j, l * step);
      if (sampled[l] > sampled[best]) best = l;
    }
    ratio[j] = sampled[best] / limit, where[j] = best * step;
    if (best > 0 && best < samples_ - 1) {  // the parabola's vertex between the neighbours
      const double a = sampled[best - 1], b = sampled[best], c = sampled[best + 1];
      const double curvature = a - 2.0 * b + c;
      if (curvature < 0.0) {
        const double s = (best + std::clamp(0.5 * (a - c) / curvature, -1.0, 1.0)) * step;
        const double v = speed_at(j, s);
        if (v / limit > ratio[j]) ratio[j] = v / limit, where[j] = s;
      }
    }
    // A row that gets a gradient: its peak polished to the local maximum in s (Newton steps
    // on central differences), where the fixed-s gradient is exact (envelope theorem).
    if (ratio[j] >= fraction && where[j] > 0.0 && where[j] < 1.0) {
      const double lo = std::max(0.0, where[j] - step), hi = std::min(1.0, where[j] + step);
      constexpr double delta = 1e-4;
      double at = where[j];
      for (int it = 0; it < 4; ++it) {
        const double f0 = speed_at(j, at), fp = speed_at(j, std::min(at + delta, 1.0)),
                     fm = speed_at(j, std::max(at - delta, 0.0));
        const double g = (fp - fm) / (2.0 * delta), H = (fp - 2.0 * f0 + fm) / (delta * delta);
        if (!(H < 0.0)) break;
        const double next = std::clamp(at - g / H, lo, hi);
        const bool done = std::abs(next - at) < 1e-12;
        at = next;
        if (done) break;
      }
      const double v = speed_at(j, at);
      if (v / limit >= ratio[j]) ratio[j] = v / limit, where[j] = at;
    }
  }
  out.value.resize(N);
  std::vector<int> active, columns;
  for (int j = 0; j < N; ++j) {
    out.value[j] = ratio[j] - 1.0;
    if (ratio[j] >= fraction) {
      active.push_back(j);
      for (int k = 0; k < n; ++k) columns.push_back(k);
    }
  }
  out.jacobian.setZero(N, N);
  out.with_gradient = static_cast<int>(active.size());
  if (active.empty()) return;
  ws.adjoint.begin(columns);
  constexpr double kStep = 1e-6;  // [rad], central differences of J_v q' in q
  for (std::size_t a = 0; a < active.size(); ++a) {
    const int j = active[a];
    const double s = where[j];
    state(j, s);
    const Eigen::MatrixXd Jv = robot_.jacobian(q).topRows(3);
    const Eigen::Vector3d v = Jv * qd;
    const double norm = v.norm();
    if (!(norm > 0.0)) continue;
    const Eigen::Vector3d u = v / (norm * limit);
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
    out.jacobian.row(active[a]) =
        ws.gradients.middleRows(static_cast<Eigen::Index>(a) * n, n).colwise().sum();
}

}  // namespace timejerk
