// Shared by the GoogleTest files of constraint rows beyond the objective's (torque, tool speed):
// a smooth 6-joint path and the check of a row Jacobian against finite differences.
#pragma once

#include "timejerk/objective/objective.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>

namespace timejerk::testing {

/// A smooth 6-joint path [rad], N intervals (within a UR arm's reach and joint ranges).
inline Eigen::MatrixXd smooth_joint_path(int N) {
  Eigen::MatrixXd W(N + 1, 6);
  for (int i = 0; i <= N; ++i) {
    const double s = static_cast<double>(i) / N;
    for (int k = 0; k < 6; ++k)
      W(i, k) = 0.8 * std::sin(1.0 + k + 2.5 * s * (1 + 0.3 * k)) - 0.4 * k * s;
  }
  return W;
}

/// Compares c.jacobian (the rows of `rows` at dt) with central differences of the whole
/// constraint at steps 1e-6 dt_i, to `tolerance` (1 + |fd|). Rows with value `skip_value` (no
/// limit there) and rows whose one-sided differences disagree by more than 1e-4 (1 + |fd|) (a
/// kink: the row's extreme switches sample or joint within +-h) are passed over. Returns how
/// many entries were compared.
template <typename Rows>
int expect_rows_match_finite_differences(const Rows& rows, const TimeJerkObjective& objective,
                                         const Eigen::VectorXd& dt, const LimitConstraints& c,
                                         double tolerance, double skip_value = NAN) {
  int compared = 0;
  for (Eigen::Index i = 0; i < dt.size(); ++i) {
    const double h = 1e-6 * dt[i];
    Eigen::VectorXd a = dt, b = dt;
    a[i] += h, b[i] -= h;
    LimitConstraints ca, cb;
    rows.evaluate(objective, a, 0.0, ca);
    rows.evaluate(objective, b, 0.0, cb);
    for (Eigen::Index r = 0; r < c.value.size(); ++r) {
      if (c.value[r] == skip_value) continue;
      const double fd = (ca.value[r] - cb.value[r]) / (2 * h);
      const double one = (ca.value[r] - c.value[r]) / h, other = (c.value[r] - cb.value[r]) / h;
      if (std::abs(one - other) > 1e-4 * (1.0 + std::abs(fd))) continue;
      EXPECT_NEAR(c.jacobian(r, i), fd, tolerance * (1.0 + std::abs(fd)))
          << "row " << r << " dt " << i;
      ++compared;
    }
  }
  return compared;
}

}  // namespace timejerk::testing
