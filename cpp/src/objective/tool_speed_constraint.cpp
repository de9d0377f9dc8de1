#include "timejerk/objective/tool_speed_constraint.hpp"

#include "objective_workspace.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/kinematics/tool_acceleration.hpp"

#include <algorithm>
#include <array>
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

ToolSpeedConstraint::ToolSpeedConstraint(Robot robot, double tool_speed_max, int samples,
                                         std::vector<ProcessBand> bands,
                                         double tool_acceleration_max)
    : ToolSpeedConstraint(std::move(robot), tool_speed_max, samples, std::move(bands)) {
  if (!(tool_acceleration_max > 0.0))
    argument_error("tool_acceleration_max", "", "must be > 0 [m/s^2], got ",
                   tool_acceleration_max);
  tool_acceleration_max_ = tool_acceleration_max;
}

int ToolSpeedConstraint::rows(int N) const {
  int count = N;
  for (const ProcessBand& b : bands_) count += b.last - b.first + 1;
  if (std::isfinite(tool_acceleration_max_)) count += N;
  return count;
}

void ToolSpeedConstraint::evaluate(const TimeJerkObjective& objective,
                                   const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                                   LimitConstraints& out) const {
  compute(objective, dt, fraction, nullptr, out, nullptr);
}

void ToolSpeedConstraint::penalize(const TimeJerkObjective& objective,
                                   const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                                   const LimitPenalty& penalty, Eigen::VectorXd& rows,
                                   PenalizedTorque& out) const {
  LimitConstraints c;
  compute(objective, dt, fraction, &penalty, c, &out);
  rows = std::move(c.value);
}

void ToolSpeedConstraint::compute(const TimeJerkObjective& objective,
                                  const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                                  const LimitPenalty* penalty, LimitConstraints& out,
                                  PenalizedTorque* penalized) const {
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
  Eigen::MatrixXd solved;
  const Eigen::MatrixXd& W =
      solved_waypoints(objective.waypoints(), objective.boundary().free_knots(), ws, solved);
  const RowMatrixXd increments = *ws.increments;
  ws.adjoint.prepare(ws.system, increments, ws.derivatives);

  // Each row: interval j, sign +1 (upper: peak / limit - 1) or -1 (lower: 1 - min / limit),
  // of the tool speed or (accel) of the tool acceleration.
  struct Row {
    int j;
    double sign, limit;
    bool accel = false;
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
  const bool accel_rows = std::isfinite(tool_acceleration_max_);
  if (accel_rows)
    for (int j = 0; j < N; ++j)
      rows.push_back({j, 1.0, (1.0 - kToolAccelerationMargin) * tool_acceleration_max_, true});

  Eigen::VectorXd q(n), qd(n), qdd(n);
  // The polynomials in s of q (relative to the interval's first waypoint), q' and q'' of one
  // interval, built once per interval: each value is then one Horner pass (the hot loop).
  constexpr int kMaxCoefficients = 8;  // degree 7
  std::vector<double> poly(static_cast<std::size_t>(3 * n * kMaxCoefficients));
  std::array<int, 3> count{};
  int cached = -1, cached_orders = 0;
  const auto horner = [](const double* c, int m, double s) {
    double v = 0.0;
    for (int l = m - 1; l >= 0; --l) v = v * s + c[l];
    return v;
  };
  const auto state = [&](int j, double s, bool accel) {
    const int orders = accel ? 3 : 2;
    if (j != cached || orders > cached_orders) {
      for (int d = 0; d < orders; ++d)
        for (int k = 0; k < n; ++k)
          count[d] = ws.adjoint.segment_polynomial(
              d, k, j, poly.data() + static_cast<std::size_t>((d * n + k) * kMaxCoefficients));
      cached = j, cached_orders = orders;
    }
    for (int k = 0; k < n; ++k) {
      const double* c = poly.data() + static_cast<std::size_t>(k * kMaxCoefficients);
      q[k] = W(j, k) + horner(c, count[0], s);
      qd[k] = horner(c + n * kMaxCoefficients, count[1], s);
      if (accel) qdd[k] = horner(c + 2 * n * kMaxCoefficients, count[2], s);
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
  // p'' (tool_acceleration.hpp) from the Jacobian at `at`
  const auto acceleration = [&](const Eigen::VectorXd& at, const Eigen::VectorXd& rate,
                                const Eigen::VectorXd& second) {
    if (ur) {
      const Vector6d q6 = at;
      const Matrix6d J = ur_jacobian(*ur, q6);
      return tool_acceleration(J, rate, second);
    }
    return tool_acceleration(robot_.jacobian(at), rate, second);
  };
  const auto value_at = [&](int j, double s, bool accel) {
    state(j, s, accel);
    return accel ? acceleration(q, qd, qdd).norm() : velocity(q, qd).norm();
  };
  const std::size_t R = rows.size();
  std::vector<double> value(R, 0.0), where(R, 0.0), sampled(samples_);
  const double step = 1.0 / (samples_ - 1);
  for (std::size_t r = 0; r < R; ++r) {
    const auto [j, sign, limit, accel] = rows[r];
    if (!std::isfinite(limit)) {  // no limit on this row (only process bands are planned)
      value[r] = -1.0, where[r] = -1.0;
      continue;
    }
    // f = sign * speed (or acceleration), maximised: the peak for an upper row, the minimum
    // for a lower row
    const auto f = [&, j = j, sign = sign, accel = accel](double s) {
      return sign * value_at(j, s, accel);
    };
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
    const bool gradient =
        sign < 0.0 || row_value(top) >= fraction - 1.0 || (!accel && limit < free_limit);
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
    value[r] = row_value(top);
    where[r] = gradient ? at_top : -1.0;  // -1: no gradient
  }
  out.value.resize(static_cast<Eigen::Index>(R));
  for (std::size_t r = 0; r < R; ++r) out.value[static_cast<Eigen::Index>(r)] = value[r];
  // Penalized: the weights w = dP/dc, one column per joint for the whole weighted sum (rows of
  // weight 0 add nothing); else n columns per row with a gradient.
  Eigen::VectorXd weight = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(R));
  if (penalized) {
    weight.setZero();
    penalized->penalty = (*penalty)(out.value, weight);
    penalized->gradient.setZero(N);
    penalized->with_gradient = 0;
  }
  std::vector<std::size_t> active;
  std::vector<int> columns;
  for (std::size_t r = 0; r < R; ++r)
    if (where[r] >= 0.0 && weight[static_cast<Eigen::Index>(r)] != 0.0) {
      active.push_back(r);
      if (!penalized)
        for (int k = 0; k < n; ++k) columns.push_back(k);
    }
  if (penalized) {
    penalized->with_gradient = static_cast<int>(active.size());
    for (int k = 0; k < n; ++k) columns.push_back(k);
  } else {
    out.jacobian.setZero(static_cast<Eigen::Index>(R), N);
    out.with_gradient = static_cast<int>(active.size());
  }
  if (active.empty()) return;
  ws.adjoint.begin(columns);
  constexpr double kStep = 1e-6;  // [rad], central differences of J_v q' in q
  for (std::size_t a = 0; a < active.size(); ++a) {
    const Row& row = rows[active[a]];
    const int j = row.j;
    const double s = where[active[a]];
    const double w = weight[static_cast<Eigen::Index>(active[a])];
    const int base = penalized ? 0 : static_cast<int>(a) * n;  // the row's first column
    state(j, s, row.accel);
    if (row.accel) {
      const Eigen::MatrixXd J = robot_.jacobian(q);
      const Eigen::Vector3d p2 = tool_acceleration(J, qd, qdd);
      const double norm = p2.norm();
      if (!(norm > 0.0)) continue;
      const Eigen::Vector3d u = p2 * (w * row.sign / (norm * row.limit));
      const Eigen::VectorXd d_qdd = J.topRows(3).transpose() * u;
      for (int k = 0; k < n; ++k) {
        Eigen::VectorXd qp = q, qm = q, rp = qd, rm = qd;
        qp[k] += kStep, qm[k] -= kStep;
        rp[k] += 1.0, rm[k] -= 1.0;  // p'' is quadratic in q': central differences are exact
        const double d_q =
            u.dot(acceleration(qp, qd, qdd) - acceleration(qm, qd, qdd)) / (2.0 * kStep);
        const double d_qd = 0.5 * u.dot(acceleration(q, rp, qdd) - acceleration(q, rm, qdd));
        const int c = base + k;
        ws.adjoint.seed_value(c, 0, k, j, s, d_q);
        ws.adjoint.seed_value(c, 1, k, j, s, d_qd);
        ws.adjoint.seed_value(c, 2, k, j, s, d_qdd[k]);
      }
      continue;
    }
    const Eigen::MatrixXd Jv = robot_.jacobian(q).topRows(3);
    const Eigen::Vector3d v = Jv * qd;
    const double norm = v.norm();
    if (!(norm > 0.0)) continue;
    // d row / d speed = sign / limit for both kinds of row
    const Eigen::Vector3d u = v * (w * row.sign / (norm * row.limit));
    const Eigen::VectorXd d_qd = Jv.transpose() * u;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += kStep, qm[k] -= kStep;
      const Eigen::Vector3d dv = (velocity(qp, qd) - velocity(qm, qd)) / (2.0 * kStep);
      const int c = base + k;
      ws.adjoint.seed_value(c, 0, k, j, s, u.dot(dv));
      ws.adjoint.seed_value(c, 1, k, j, s, d_qd[k]);
    }
  }
  ws.gradients.resize(static_cast<Eigen::Index>(columns.size()), N);
  ws.adjoint.finish(ws.gradients.data());
  if (penalized) {
    penalized->gradient = ws.gradients.colwise().sum().transpose();
    return;
  }
  for (std::size_t a = 0; a < active.size(); ++a)
    out.jacobian.row(static_cast<Eigen::Index>(active[a])) =
        ws.gradients.middleRows(static_cast<Eigen::Index>(a) * n, n).colwise().sum();
}

}  // namespace timejerk
