#include "timejerk/plan/tool_bounds.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"
#include "timejerk/kinematics/tool_acceleration.hpp"
#include "timejerk/plan/cartesian_deviation.hpp"
#include "tool_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace timejerk {
namespace detail {

double bezier(const Eigen::VectorXd& b, double u, Eigen::VectorXd& work) {
  work = b;
  for (Eigen::Index level = b.size() - 1; level > 0; --level)
    for (Eigen::Index i = 0; i < level; ++i) work[i] = (1.0 - u) * work[i] + u * work[i + 1];
  return work[0];
}

std::vector<IntervalHull> interval_hulls(const JointSpline& spline) {
  const int N = spline.intervals(), n = spline.dof();
  std::vector<IntervalHull> hull(N);
  for (int i = 0; i < N; ++i) {
    IntervalHull& h = hull[i];
    h.position.resize(n), h.velocity.resize(n), h.acceleration.resize(n);
    h.V.resize(n), h.A.resize(n), h.Jk.resize(n);
    for (int j = 0; j < n; ++j) {
      h.position[j] = spline.bernstein(j, i, 0).array() + spline.waypoints()(i, j);
      h.velocity[j] = spline.bernstein(j, i, 1);
      h.acceleration[j] = spline.bernstein(j, i, 2);
      h.V[j] = h.velocity[j].cwiseAbs().maxCoeff();
      h.A[j] = h.acceleration[j].cwiseAbs().maxCoeff();
      h.Jk[j] = spline.bernstein(j, i, 3).cwiseAbs().maxCoeff();
    }
  }
  return hull;
}

double acceleration_bound(const Eigen::VectorXd& C, const IntervalHull& h) {
  double accel = 0.0;
  const Eigen::Index n = h.V.size();
  for (Eigen::Index j = 0; j < n; ++j) {
    accel += C[j] * h.A[j];
    for (Eigen::Index k = 0; k < n; ++k) accel += C[std::max(j, k)] * h.V[j] * h.V[k];
  }
  return accel;
}

double jerk_bound(const Eigen::VectorXd& C, const IntervalHull& h) {
  double jerk = 0.0;
  const Eigen::Index n = h.V.size();
  for (Eigen::Index j = 0; j < n; ++j) {
    jerk += C[j] * h.Jk[j];
    for (Eigen::Index k = 0; k < n; ++k) {
      jerk += 3.0 * C[std::max(j, k)] * h.A[j] * h.V[k];
      for (Eigen::Index l = 0; l < n; ++l)
        jerk += C[std::max({j, k, l})] * h.V[j] * h.V[k] * h.V[l];
    }
  }
  return jerk;
}

void hull_state(const IntervalHull& h, double u, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                Eigen::VectorXd& qdd, Eigen::VectorXd& work) {
  const Eigen::Index n = h.V.size();
  q.resize(n), qd.resize(n), qdd.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    q[j] = bezier(h.position[j], u, work);
    qd[j] = bezier(h.velocity[j], u, work);
    qdd[j] = bezier(h.acceleration[j], u, work);
  }
}

}  // namespace detail

namespace {

using detail::IntervalHull;

struct Piece {
  int interval;
  double u0, u1;
  int depth;
  double lo, hi;  // the piece's bounds
};

// The certified upper bound of a quantity over intervals 0..N-1 of a spline: bound(i, u0, u1)
// returns an upper bound on [u0, u1] of interval i (and raises `attained`, the largest value
// met, and `evaluations`); pieces are halved depth first until each bound is within
// relative_tolerance of `attained`, a piece at max_depth or past max_evaluations counting as
// its bound.
template <class Bound>
double refine_upper(int N, Bound& bound, const double& attained, const int& evaluations,
                    double relative_tolerance, int max_depth, int max_evaluations) {
  std::vector<Piece> open;
  for (int i = N - 1; i >= 0; --i) open.push_back(Piece{i, 0.0, 1.0, 0, 0.0, bound(i, 0.0, 1.0)});
  double loose = 0.0;
  while (!open.empty()) {
    const Piece piece = open.back();
    open.pop_back();
    if (piece.hi <= attained * (1.0 + relative_tolerance)) continue;
    if (piece.depth >= max_depth || evaluations >= max_evaluations) {
      loose = std::max(loose, piece.hi);
      continue;
    }
    const double um = 0.5 * (piece.u0 + piece.u1);
    open.push_back(Piece{piece.interval, um, piece.u1, piece.depth + 1, 0.0,
                         bound(piece.interval, um, piece.u1)});
    open.push_back(Piece{piece.interval, piece.u0, um, piece.depth + 1, 0.0,
                         bound(piece.interval, piece.u0, um)});
  }
  return std::max(attained * (1.0 + relative_tolerance), loose);
}

void require_spline(const Robot& robot, const JointSpline& spline) {
  if (spline.dof() != robot.dof())
    argument_error("spline", "", "has ", spline.dof(), " joints, the robot ", robot.dof());
}

}  // namespace

ToolSpeedBound tool_speed_bound(const Robot& robot, const JointSpline& spline,
                                double relative_tolerance, int max_depth,
                                int max_evaluations) {
  require_positive(relative_tolerance, "relative_tolerance");
  require_spline(robot, spline);
  const int N = spline.intervals(), n = spline.dof();
  const Eigen::VectorXd C = reach_bounds(robot);
  const Eigen::VectorXd times = spline.times();
  ToolSpeedBound out;
  const std::vector<IntervalHull> hull = detail::interval_hulls(spline);
  std::vector<double> accel_bound(N);
  for (int i = 0; i < N; ++i) accel_bound[i] = detail::acceleration_bound(C, hull[i]);
  Eigen::VectorXd q(n), qd(n), work;
  // the bound on [u0, u1] of interval i (and the attained speed at its centre)
  auto bound = [&](int i, double u0, double u1) {
    const double uc = 0.5 * (u0 + u1), h = spline.dt()[i];
    for (int j = 0; j < n; ++j) {
      q[j] = detail::bezier(hull[i].position[j], uc, work);
      qd[j] = detail::bezier(hull[i].velocity[j], uc, work);
    }
    const double v = (robot.jacobian(q).topRows(3) * qd).norm();
    ++out.evaluations;
    if (v > out.attained) out.attained = v, out.time = times[i] + uc * h;
    return v + 0.5 * (u1 - u0) * h * accel_bound[i];
  };
  out.certified = refine_upper(N, bound, out.attained, out.evaluations, relative_tolerance,
                               max_depth, max_evaluations);
  return out;
}

ToolSpeedRange tool_speed_range(const Robot& robot, const JointSpline& spline, double t0,
                                double t1, double tolerance, int max_depth,
                                int max_evaluations) {
  require_positive(tolerance, "tolerance");
  require_spline(robot, spline);
  const int N = spline.intervals(), n = spline.dof();
  const Eigen::VectorXd times = spline.times();
  if (!(std::isfinite(t0) && std::isfinite(t1) && t0 >= 0.0 && t0 <= t1 &&
        t1 <= times[N] * (1.0 + 1e-12)))
    argument_error("t0", "", "and t1 must satisfy 0 <= t0 <= t1 <= T = ", times[N], " s, got ",
                   t0, " and ", t1);
  const Eigen::VectorXd C = reach_bounds(robot);
  const std::vector<IntervalHull> hull = detail::interval_hulls(spline);
  std::vector<double> p2(N, 0.0), p3(N, 0.0);
  ToolSpeedRange out;
  out.attained_minimum = std::numeric_limits<double>::infinity();
  Eigen::VectorXd q(n), qd(n), qdd(n), work;
  // the enclosure of the speed on [u0, u1] of interval i (file comment of tool_bounds.hpp)
  auto bound = [&](Piece& piece) {
    const int i = piece.interval;
    const double h = spline.dt()[i];
    const double uc = 0.5 * (piece.u0 + piece.u1), r = 0.5 * (piece.u1 - piece.u0) * h;
    detail::hull_state(hull[i], uc, q, qd, qdd, work);
    const Eigen::MatrixXd J = robot.jacobian(q);
    ++out.evaluations;
    const Eigen::Vector3d a = J.topRows<3>() * qd, b = tool_acceleration(J, qd, qdd);
    const double v = a.norm(), t = times[i] + uc * h;
    if (v > out.attained_maximum) out.attained_maximum = v, out.maximum_time = t;
    if (v < out.attained_minimum) out.attained_minimum = v, out.minimum_time = t;
    const double rest = 0.5 * r * r * p3[i];
    const double bb = b.squaredNorm();
    const double tau = bb > 0.0 ? std::clamp(-a.dot(b) / bb, -r, r) : 0.0;
    piece.hi = std::min(v + r * p2[i], std::max((a - r * b).norm(), (a + r * b).norm()) + rest);
    piece.lo = std::max({v - r * p2[i], (a + tau * b).norm() - rest, 0.0});
  };
  std::vector<Piece> pending;
  for (int i = N - 1; i >= 0; --i) {
    const bool overlaps = t0 < t1 ? times[i + 1] > t0 && times[i] < t1
                                  : times[i] <= t0 && t0 <= times[i + 1];
    if (!overlaps) continue;
    const double u0 = std::clamp((t0 - times[i]) / spline.dt()[i], 0.0, 1.0);
    const double u1 = std::clamp((t1 - times[i]) / spline.dt()[i], u0, 1.0);
    p2[i] = detail::acceleration_bound(C, hull[i]);
    p3[i] = detail::jerk_bound(C, hull[i]);
    Piece piece{i, u0, u1, 0, 0.0, 0.0};
    bound(piece);
    pending.push_back(piece);
  }
  if (pending.empty())
    argument_error("t0", "", "and t1 select no part of the spline: ", t0, " and ", t1);
  double lowest = std::numeric_limits<double>::infinity(), highest = 0.0;
  while (!pending.empty()) {
    const Piece piece = pending.back();
    pending.pop_back();
    const bool done_hi = piece.hi <= out.attained_maximum + tolerance;
    const bool done_lo = piece.lo >= out.attained_minimum - tolerance;
    if ((done_hi && done_lo) || piece.depth >= max_depth || out.evaluations >= max_evaluations) {
      lowest = std::min(lowest, piece.lo), highest = std::max(highest, piece.hi);
      continue;
    }
    const double um = 0.5 * (piece.u0 + piece.u1);
    Piece right{piece.interval, um, piece.u1, piece.depth + 1, 0.0, 0.0};
    Piece left{piece.interval, piece.u0, um, piece.depth + 1, 0.0, 0.0};
    bound(right), bound(left);
    pending.push_back(right), pending.push_back(left);
  }
  // an evaluated centre is a point of the window: the certificate is never inside it
  out.minimum = std::min(lowest, out.attained_minimum);
  out.maximum = std::max(highest, out.attained_maximum);
  return out;
}

ToolAccelerationBound tool_acceleration_bound(const Robot& robot, const JointSpline& spline,
                                              double relative_tolerance, int max_depth,
                                              int max_evaluations) {
  require_positive(relative_tolerance, "relative_tolerance");
  require_spline(robot, spline);
  const int N = spline.intervals(), n = spline.dof();
  const Eigen::VectorXd C = reach_bounds(robot);
  const Eigen::VectorXd times = spline.times();
  const std::vector<IntervalHull> hull = detail::interval_hulls(spline);
  std::vector<double> p3(N);
  for (int i = 0; i < N; ++i) p3[i] = detail::jerk_bound(C, hull[i]);
  ToolAccelerationBound out;
  Eigen::VectorXd q(n), qd(n), qdd(n), work;
  auto bound = [&](int i, double u0, double u1) {
    const double uc = 0.5 * (u0 + u1), h = spline.dt()[i];
    detail::hull_state(hull[i], uc, q, qd, qdd, work);
    const double a = tool_acceleration(robot.jacobian(q), qd, qdd).norm();
    ++out.evaluations;
    if (a > out.attained) out.attained = a, out.time = times[i] + uc * h;
    return a + 0.5 * (u1 - u0) * h * p3[i];
  };
  out.certified = refine_upper(N, bound, out.attained, out.evaluations, relative_tolerance,
                               max_depth, max_evaluations);
  return out;
}

}  // namespace timejerk
