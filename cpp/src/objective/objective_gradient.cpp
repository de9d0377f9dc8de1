// The derivatives of the time-jerk objective with respect to dt (evaluate(dt, true)) and the
// limit constraints of the gradient planner, both by the adjoint of the spline system: the
// factorisation of the value's evaluation is reused, and one solve with one right-hand side per
// differentiated function gives all N partial derivatives of each.
#include "objective_workspace.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <cmath>

namespace timejerk {
namespace {

// dJ/ddt from the gradients of the jerk integrals I_p (rows 0..n-1 of `g`):
// J = sum_p sqrt(I_p / T), dJ_p = (dI_p - I_p / T) / (2 sqrt(I_p T)) (dT/ddt_i = 1); a joint
// that does not move (I_p = 0) contributes the subgradient 0.
void jerk_gradient(const RowMatrixXd& g, const std::vector<double>& integrals, double T,
                   Eigen::VectorXd& out) {
  const int n = static_cast<int>(integrals.size());
  out.setZero(g.cols());
  for (int p = 0; p < n; ++p) {
    const double I = integrals[p];
    if (!(I > 0.0)) continue;
    out += ((g.row(p).array() - I / T) / (2.0 * std::sqrt(I * T))).matrix().transpose();
  }
}

}  // namespace

void TimeJerkObjective::gradient_into(Evaluation& out, bool maxima) const {
  const int N = dimension(), n = dof();
  ObjectiveWorkspace& ws = objective_workspace(degree_);
  ws.adjoint.prepare(ws.system, *ws.increments, ws.derivatives);
  ws.columns.clear();
  for (int p = 0; p < n; ++p) ws.columns.push_back(p);
  std::vector<SegmentPeak> peaks;
  if (maxima) {
    // The argmax of each certified maximum: among the segments whose hull reaches the bound
    // (within the certification tolerance), the located peak of largest |value|.
    for (int d = 1; d <= 3; ++d) {
      const Eigen::VectorXd& bound =
          d == 1 ? out.max_velocity : d == 2 ? out.max_acceleration : out.max_jerk;
      for (int p = 0; p < n; ++p) {
        SegmentPeak best{d, p, -1, 0.0, 0.0};
        const double threshold = bound[p] / (1.0 + 1e-5);
        for (int j = 0; j < N; ++j) {
          const double hull = ws.hulls[(static_cast<std::size_t>(d - 1) * N + j) * n + p];
          if (hull * (1.0 + 1e-9) < threshold) continue;
          const SegmentPeak pk = ws.adjoint.segment_peak(d, p, j);
          if (best.segment < 0 || std::abs(pk.value) > std::abs(best.value)) best = pk;
        }
        peaks.push_back(best);
        ws.columns.push_back(p);
      }
    }
  }
  ws.adjoint.begin(ws.columns);
  ws.adjoint.seed_jerk_integrals();
  for (std::size_t c = 0; c < peaks.size(); ++c)
    if (peaks[c].segment >= 0 && peaks[c].value != 0.0)
      ws.adjoint.seed_peak(n + static_cast<int>(c), peaks[c]);
  ws.gradients.resize(static_cast<Eigen::Index>(ws.columns.size()), N);
  ws.adjoint.finish(ws.gradients.data());

  jerk_gradient(ws.gradients, ws.jerk_integrals, out.total_time, out.jerk_gradient);
  out.fitness_gradient = (a_ + b_ * out.jerk_gradient.array()).matrix();
  if (maxima) {
    out.max_velocity_gradient = ws.gradients.middleRows(n, n);
    out.max_acceleration_gradient = ws.gradients.middleRows(2 * n, n);
    out.max_jerk_gradient = ws.gradients.middleRows(3 * n, n);
  }
}

void TimeJerkObjective::limit_constraints(const Eigen::Ref<const Eigen::VectorXd>& dt,
                                          const LimitConstraintOptions& options, Evaluation& out,
                                          LimitConstraints& constraints) const {
  require_intervals(dt, dimension());
  if (!(options.fraction >= 0.0 && options.fraction <= 1.0))
    argument_error("fraction", "", "must be in [0, 1], got ", options.fraction);
  evaluate_into(dt, out);
  const int N = dimension(), n = dof(), Q = limited_quantities();
  const int per = options.per_joint ? n : 1;
  ObjectiveWorkspace& ws = objective_workspace(degree_);
  ws.adjoint.prepare(ws.system, *ws.increments, ws.derivatives);
  ws.prepared = this;
  ws.prepared_waypoints = waypoints_;
  constraints.value.resize(static_cast<Eigen::Index>(Q) * N * per);
  ws.columns.clear();
  for (int p = 0; p < n; ++p) ws.columns.push_back(p);
  std::vector<SegmentPeak> peaks;
  std::vector<int> rows;  // the constraint row of each peak column
  std::vector<double> scale;
  for (int q = 0; q < Q; ++q) {
    const int d = q + 1;
    const Eigen::VectorXd& limit = *limits(d);
    for (int j = 0; j < N; ++j) {
      double best = -1.0;
      SegmentPeak best_peak;
      int best_row = -1;
      for (int p = 0; p < n; ++p) {
        const int r = (q * N + j) * per + (options.per_joint ? p : 0);
        // The hull bounds the segment's |q^(d)|: below the fraction, no peak is located and the
        // (conservative) hull ratio stands in for the value.
        const double hull = ws.hulls[(static_cast<std::size_t>(q) * N + j) * n + p] / limit[p];
        double ratio = hull;
        SegmentPeak pk;
        const bool located = hull >= options.fraction;
        if (located) {
          pk = ws.adjoint.segment_peak(d, p, j);
          ratio = std::abs(pk.value) / limit[p];
        }
        if (options.per_joint) {
          constraints.value[r] = ratio - 1.0;
          if (located && ratio >= options.fraction && pk.value != 0.0) {
            peaks.push_back(pk);
            rows.push_back(r);
            scale.push_back(1.0 / limit[p]);
          }
        } else if (ratio > best) {
          best = ratio;
          best_peak = pk;
          best_row = located ? r : -1;
        }
      }
      if (!options.per_joint) {
        const int r = q * N + j;
        constraints.value[r] = best - 1.0;
        if (best_row >= 0 && best >= options.fraction && best_peak.value != 0.0) {
          peaks.push_back(best_peak);
          rows.push_back(r);
          scale.push_back(1.0 / limit[best_peak.joint]);
        }
      }
    }
  }
  for (const SegmentPeak& pk : peaks) ws.columns.push_back(pk.joint);
  ws.adjoint.begin(ws.columns);
  ws.adjoint.seed_jerk_integrals();
  for (std::size_t c = 0; c < peaks.size(); ++c)
    ws.adjoint.seed_peak(n + static_cast<int>(c), peaks[c]);
  ws.gradients.resize(static_cast<Eigen::Index>(ws.columns.size()), N);
  ws.adjoint.finish(ws.gradients.data());

  jerk_gradient(ws.gradients, ws.jerk_integrals, out.total_time, out.jerk_gradient);
  out.fitness_gradient = (a_ + b_ * out.jerk_gradient.array()).matrix();
  constraints.jacobian.setZero(constraints.value.size(), N);
  for (std::size_t c = 0; c < peaks.size(); ++c)
    constraints.jacobian.row(rows[c]) = scale[c] * ws.gradients.row(n + static_cast<int>(c));
  constraints.with_gradient = static_cast<int>(peaks.size());
}

}  // namespace timejerk
