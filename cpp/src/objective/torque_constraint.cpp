#include "timejerk/objective/torque_constraint.hpp"

#include "objective_workspace.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <cmath>
#include <vector>

namespace timejerk {

TorqueConstraint::TorqueConstraint(Dynamics dynamics, Eigen::VectorXd torque_max, int samples)
    : dynamics_(std::move(dynamics)), samples_(samples) {
  const int n = dynamics_.dof();
  if (torque_max.size() == 1) torque_max = Eigen::VectorXd::Constant(n, torque_max[0]);
  if (torque_max.size() != n)
    invalid_argument("torque_max must have 1 or ", n, " entries (one per joint), got ",
                     torque_max.size());
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(std::isfinite(torque_max[i]) && torque_max[i] > 0.0))
      invalid_argument("torque_max must be finite and > 0 [N m], got ", torque_max[i],
                       " at index ", i);
  if (!(samples >= 2 && samples <= 1000))
    invalid_argument("samples must be in [2, 1000], got ", samples);
  torque_max_ = std::move(torque_max);
}

void TorqueConstraint::evaluate(const TimeJerkObjective& objective,
                                const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                                LimitConstraints& out, TorquePeaks* peaks) const {
  const int N = objective.dimension(), n = objective.dof();
  if (n != dynamics_.dof())
    invalid_argument("objective has ", n, " joints, the torque limits ", dynamics_.dof());
  if (!(fraction >= 0.0 && fraction <= 1.0))
    invalid_argument("fraction must be in [0, 1], got ", fraction);
  objective.evaluate(dt);  // validates dt; leaves its spline in this thread's workspace
  ObjectiveWorkspace& ws = objective_workspace(objective.degree());
  const Eigen::MatrixXd& W = objective.waypoints();
  const RowMatrixXd increments = W.bottomRows(N) - W.topRows(N);
  ws.adjoint.prepare(ws.system, increments, ws.derivatives);

  struct Row {
    double ratio = -1.0;
    int joint = 0;
    double s = 0.0;
  };
  std::vector<Row> rows(static_cast<std::size_t>(N));
  if (peaks) {
    peaks->ratio.setConstant(n, -1.0);
    peaks->time.setZero(n);
    peaks->torque.setZero(n);
  }
  Eigen::VectorXd q(n), qd(n), qdd(n);
  double t0 = 0.0;
  for (int j = 0; j < N; ++j) {
    Row& row = rows[static_cast<std::size_t>(j)];
    for (int l = 0; l < samples_; ++l) {
      const double s = static_cast<double>(l) / (samples_ - 1);
      for (int k = 0; k < n; ++k) {
        q[k] = W(j, k) + ws.adjoint.segment_value(0, k, j, s);
        qd[k] = ws.adjoint.segment_value(1, k, j, s);
        qdd[k] = ws.adjoint.segment_value(2, k, j, s);
      }
      const Eigen::VectorXd tau = dynamics_.inverse_dynamics(q, qd, qdd);
      for (int p = 0; p < n; ++p) {
        const double r = std::abs(tau[p]) / torque_max_[p];
        if (r > row.ratio) row = Row{r, p, s};
        if (peaks && r > peaks->ratio[p]) {
          peaks->ratio[p] = r;
          peaks->time[p] = t0 + s * dt[j];
          peaks->torque[p] = tau[p];
        }
      }
    }
    t0 += dt[j];
  }

  out.value.resize(N);
  for (int j = 0; j < N; ++j) out.value[j] = rows[static_cast<std::size_t>(j)].ratio - 1.0;
  std::vector<int> active, columns;
  for (int j = 0; j < N; ++j)
    if (rows[static_cast<std::size_t>(j)].ratio >= fraction) {
      active.push_back(j);
      for (int k = 0; k < n; ++k) columns.push_back(k);
    }
  out.jacobian.setZero(N, N);
  out.with_gradient = static_cast<int>(active.size());
  if (active.empty()) return;
  ws.adjoint.begin(columns);
  Eigen::VectorXd tau;
  Eigen::MatrixXd dq, dqd, mass;
  for (std::size_t a = 0; a < active.size(); ++a) {
    const int j = active[a];
    const Row& row = rows[static_cast<std::size_t>(j)];
    for (int k = 0; k < n; ++k) {
      q[k] = W(j, k) + ws.adjoint.segment_value(0, k, j, row.s);
      qd[k] = ws.adjoint.segment_value(1, k, j, row.s);
      qdd[k] = ws.adjoint.segment_value(2, k, j, row.s);
    }
    dynamics_.partials(q, qd, qdd, tau, dq, dqd, mass);
    const int p = row.joint;
    const double scale = (tau[p] >= 0.0 ? 1.0 : -1.0) / torque_max_[p];
    for (int k = 0; k < n; ++k) {
      const int c = static_cast<int>(a) * n + k;
      ws.adjoint.seed_value(c, 0, k, j, row.s, scale * dq(p, k));
      ws.adjoint.seed_value(c, 1, k, j, row.s, scale * dqd(p, k));
      ws.adjoint.seed_value(c, 2, k, j, row.s, scale * mass(p, k));
    }
  }
  ws.gradients.resize(static_cast<Eigen::Index>(columns.size()), N);
  ws.adjoint.finish(ws.gradients.data());
  for (std::size_t a = 0; a < active.size(); ++a)
    out.jacobian.row(active[a]) =
        ws.gradients.middleRows(static_cast<Eigen::Index>(a) * n, n).colwise().sum();
}

}  // namespace timejerk
