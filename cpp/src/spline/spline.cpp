#include "timejerk/spline/spline.hpp"
#include "timejerk/spline/pieces.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/spline/spline_system.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace timejerk {
JointSpline::JointSpline(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
                         const Eigen::Ref<const Eigen::VectorXd>& dt, int degree,
                         std::vector<unsigned char> rest, SplineBoundary boundary)
    : degree_(degree), rest_(std::move(rest)), boundary_(std::move(boundary)) {
  require_spline_degree(degree);
  require_waypoints(waypoints);
  require_boundary(boundary_, degree, static_cast<int>(waypoints.cols()));
  if (boundary_.rest()) boundary_ = SplineBoundary{};
  require_intervals(dt, waypoints.rows() - 1);
  waypoints_ = waypoints;
  dt_ = dt;
  const int N = intervals();
  times_.resize(N + 1);
  times_[0] = 0.0;
  for (int j = 0; j < N; ++j) times_[j + 1] = times_[j] + dt_[j];

  system_ = SplineSystem(degree);
  system_.assemble(dt_, rest_, boundary_);
  SplineSystem::increments(waypoints_, increments_);
  system_.solve_free(increments_, derivatives_);
  // With a full start state the free knots' positions are solved: the waypoints hold them.
  for (int j = 0; j < boundary_.free_knots(); ++j)
    waypoints_.row(j + 1) = waypoints_.row(j) + increments_.row(j);
  coefficients_.assign(pieces_size(N, dof()), 0.0);
  jerk_integral_.resize(dof());
  hulls_.resize(static_cast<std::size_t>(3) * N * dof());
  lowers_.resize(static_cast<std::size_t>(3) * dof());
  system_.pieces(increments_, derivatives_, coefficients_.data(), jerk_integral_.data(),
                 hulls_.data(), lowers_.data());
}

const double* JointSpline::piece(int joint, int derivative, int segment) const {
  // Coefficient i follows at stride dof() (pieces layout: joints innermost).
  return coefficients_.data() +
         ((static_cast<std::size_t>(derivative) * intervals() + segment) * kBernsteinStride) *
             dof() +
         joint;
}

int JointSpline::locate(double t) const {
  const auto it = std::upper_bound(times_.data(), times_.data() + times_.size(), t);
  const int j = static_cast<int>(it - times_.data()) - 1;
  return std::clamp(j, 0, intervals() - 1);
}

Eigen::MatrixXd JointSpline::evaluate(const Eigen::Ref<const Eigen::VectorXd>& t,
                                      int derivative) const {
  if (derivative < 0 || derivative > degree_)
    argument_error("derivative", "", "must be in 0..", degree_, ", got ", derivative);
  const double T = duration();
  for (Eigen::Index i = 0; i < t.size(); ++i)
    if (!(t[i] >= 0.0 && t[i] <= T))  // also rejects nan
      argument_error("t", t.size() > 1 ? concat("[", i, "]") : "", "must be in [0, T = ", T,
                       "], got ", t[i]);
  const int stored = std::min(derivative, kPieceDerivatives - 1);
  const int n_coef = degree_ + 1 - derivative;
  Eigen::MatrixXd out(t.size(), dof());
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const int j = locate(t[i]);
    const double h = dt_[j];
    // At T exactly s = 1 (times_[N] - times_[N-1] need not round to dt[N-1]): the rest
    // conditions then hold exactly at the end.
    const double s = t[i] == T ? 1.0 : std::clamp((t[i] - times_[j]) / h, 0.0, 1.0);
    for (int p = 0; p < dof(); ++p) {
      double c[kBernsteinStride];
      if (j == 0 && derivative > stored && boundary_.free_knots()) {
        // a full start state: from segment 0's Taylor form, exact at t_0 in every order
        system_.start_coefficients(increments_, derivatives_, p, derivative, c);
      } else {
        const double* src = piece(p, stored, j);
        for (int l = 0; l <= degree_ - stored; ++l) c[l] = src[l * dof()];
        // Orders above 3 are not stored: keep differencing (q^(d+1) = (k-d)/h * diff q^(d)).
        for (int d = stored; d < derivative; ++d)
          for (int l = 0; l < degree_ - d; ++l) c[l] = (degree_ - d) / h * (c[l + 1] - c[l]);
      }
      const double v = bernstein_value(c, n_coef, s);
      out(i, p) = derivative == 0 ? waypoints_(j, p) + v : v;
    }
  }
  return out;
}

Eigen::VectorXd JointSpline::max_abs(int derivative) const {
  if (derivative < 0 || derivative > 3)
    argument_error("derivative", "", "must be in 0..3, got ", derivative);
  const int N = intervals(), n = dof();
  std::vector<MaxAbsResult> results(n);
  if (derivative > 0) {  // the objective's routine: the same bits as Evaluation's maxima
    system_.maxima(increments_, derivatives_, hulls_.data(), lowers_.data(), derivative, nullptr,
                   results.data());
  } else {  // the position pieces are relative to the segment's first waypoint
    const double* c = piece(0, 0, 0);
    std::vector<double> absolute(c, c + static_cast<std::size_t>(N) * kBernsteinStride * n);
    for (int j = 0; j < N; ++j)
      for (int i = 0; i <= degree_; ++i)
        for (int p = 0; p < n; ++p)
          absolute[(static_cast<std::size_t>(j) * kBernsteinStride + i) * n + p] +=
              waypoints_(j, p);
    certified_max_abs(absolute.data(), N, degree_ + 1, n, nullptr, results.data());
  }
  Eigen::VectorXd out(n);
  for (int p = 0; p < n; ++p) out[p] = results[p].bound;
  return out;
}

Eigen::MatrixX2d JointSpline::position_range() const {
  const int N = intervals(), n = dof(), nc = degree_ + 1;
  std::vector<double> pieces(static_cast<std::size_t>(N) * n * nc);
  std::vector<int> groups(static_cast<std::size_t>(N) * n);
  const double* c = piece(0, 0, 0);
  for (int j = 0; j < N; ++j)
    for (int p = 0; p < n; ++p) {
      const std::size_t row = static_cast<std::size_t>(j) * n + p;
      groups[row] = p;
      for (int i = 0; i < nc; ++i)  // the position pieces are relative to the segment's start
        pieces[row * nc + i] =
            c[(static_cast<std::size_t>(j) * kBernsteinStride + i) * n + p] + waypoints_(j, p);
    }
  const std::vector<RangeResult> ranges =
      certified_range(pieces.data(), N * n, nc, groups.data(), n);
  Eigen::MatrixX2d out(n, 2);
  for (int p = 0; p < n; ++p) out.row(p) << ranges[p].lowest, ranges[p].highest;
  return out;
}

Eigen::VectorXd JointSpline::bernstein(int joint, int segment, int derivative) const {
  if (joint < 0 || joint >= dof())
    argument_error("joint", "", "must be in [0, ", dof(), "), got ", joint);
  if (segment < 0 || segment >= intervals())
    argument_error("segment", "", "must be in [0, ", intervals(), "), got ", segment);
  if (derivative < 0 || derivative > 3)
    argument_error("derivative", "", "must be in 0..3, got ", derivative);
  const double* c = piece(joint, derivative, segment);
  Eigen::VectorXd out(degree_ + 1 - derivative);
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = c[i * dof()];
  return out;
}

}  // namespace timejerk
