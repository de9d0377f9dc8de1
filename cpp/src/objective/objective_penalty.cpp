// TimeJerkObjective::penalized_limits: the fitness plus a penalty of every per-joint segment
// peak, differentiated through one weighted adjoint solve (no constraint Jacobian).
//
// With alpha_p = b / (2 sqrt(I_p T)) (J = sum_p sqrt(I_p / T), dT/ddt_i = 1):
//   dL/ddt_i = a - sum_p alpha_p I_p / T
//              + d/ddt_i [ sum_p alpha_p I_p + sum_m w_m |peak_m| / limit_m ],
// and the bracket is linear in the seeds of the adjoint, so joint p's column carries its jerk
// integral weighted by alpha_p and its peaks weighted by w_m / limit_m.
#include "objective_workspace.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"
#include "timejerk/objective/objective.hpp"

#include <cmath>

namespace timejerk {

void TimeJerkObjective::penalized_limits(const Eigen::Ref<const Eigen::VectorXd>& dt,
                                         double fraction, const LimitPenalty& penalty,
                                         Evaluation& out, PenalizedLimits& result,
                                         const Eigen::VectorXd* flat_below) const {
  require_intervals(dt, dimension());
  if (!(fraction >= 0.0 && fraction <= 1.0))
    argument_message("fraction", "fraction must be in [0, 1], got ", fraction);
  evaluate_into(dt, out);
  const int N = dimension(), n = dof(), Q = limited_quantities();
  const Eigen::Index count = static_cast<Eigen::Index>(Q) * N * n;
  if (flat_below && flat_below->size() != count)
    argument_message("flat_below", "flat_below must have ", count, " entries, got ",
                     flat_below->size());
  const double* flat = flat_below ? flat_below->data() : nullptr;
  ObjectiveWorkspace& ws = objective_workspace(degree_);
  ws.adjoint.prepare(ws.system, *ws.increments, ws.derivatives, b_ > 0.0);
  ws.prepared = this;
  ws.prepared_waypoints = waypoints_;
  result.constraints.resize(count);
  ws.peaks.resize(static_cast<std::size_t>(count));
  int located = 0;
  for (int q = 0; q < Q; ++q) {
    const int d = q + 1;
    const Eigen::VectorXd& limit = *limits(d);
    for (int j = 0; j < N; ++j) {
      for (int p = 0; p < n; ++p) {
        const std::size_t r = (static_cast<std::size_t>(q) * N + j) * n + p;
        const double hull = ws.hulls[r] / limit[p];  // hulls are ordered (d-1, j, p) too
        SegmentPeak& pk = ws.peaks[r];
        if (hull >= fraction && !(flat && hull - 1.0 < flat[r])) {
          pk = ws.adjoint.segment_peak(d, p, j);
          result.constraints[static_cast<Eigen::Index>(r)] = std::abs(pk.value) / limit[p] - 1.0;
          ++located;
        } else {
          pk.segment = -1;
          result.constraints[static_cast<Eigen::Index>(r)] = hull - 1.0;
        }
      }
    }
  }
  result.located = located;
  result.weights.setZero(count);
  result.penalty = penalty ? penalty(result.constraints, result.weights) : 0.0;
  if (result.weights.size() != count)
    argument_message("penalty", "the penalty must write ", count, " weights, wrote ",
                     result.weights.size());
  result.value = out.fitness + result.penalty;

  const double T = out.total_time;
  std::vector<double> alpha(static_cast<std::size_t>(n), 0.0);
  double direct = a_;
  for (int p = 0; p < n; ++p) {
    const double I = ws.jerk_integrals[p];
    if (b_ > 0.0 && I > 0.0) {
      alpha[p] = b_ / (2.0 * std::sqrt(I * T));
      direct -= alpha[p] * I / T;
    }
  }
  ws.columns.clear();
  for (int p = 0; p < n; ++p) ws.columns.push_back(p);
  ws.adjoint.begin(ws.columns);
  if (b_ > 0.0) ws.adjoint.seed_jerk_integrals(alpha.data());
  for (int q = 0; q < Q; ++q) {
    const Eigen::VectorXd& limit = *limits(q + 1);
    for (int j = 0; j < N; ++j)
      for (int p = 0; p < n; ++p) {
        const std::size_t r = (static_cast<std::size_t>(q) * N + j) * n + p;
        const double w = result.weights[static_cast<Eigen::Index>(r)];
        const SegmentPeak& pk = ws.peaks[r];
        if (w != 0.0 && pk.segment >= 0 && pk.value != 0.0)
          ws.adjoint.seed_peak(p, pk, w / limit[p]);
      }
  }
  ws.gradients.resize(n, N);
  ws.adjoint.finish(ws.gradients.data());
  result.gradient.setConstant(N, direct);
  for (int p = 0; p < n; ++p) result.gradient += ws.gradients.row(p).transpose();
}

}  // namespace timejerk
