#include "timejerk/plan/path_deviation.hpp"

#include "timejerk/common/errors.hpp"

#include <algorithm>
#include <cmath>

namespace timejerk {
namespace {

// Distance from p to the segment a + [0, 1] d (d2 = |d|^2).
double segment_distance(const Eigen::VectorXd& p, const Eigen::VectorXd& a,
                        const Eigen::VectorXd& d, double d2) {
  const Eigen::VectorXd x = p - a;
  const double s = d2 > 0.0 ? std::clamp(x.dot(d) / d2, 0.0, 1.0) : 0.0;
  return (x - s * d).norm();
}

// Control points (k+1, n) of the curve; halves by de Casteljau.
void halve(const Eigen::MatrixXd& P, Eigen::MatrixXd& left, Eigen::MatrixXd& right) {
  const Eigen::Index K = P.rows() - 1;
  left.resize(P.rows(), P.cols());
  right.resize(P.rows(), P.cols());
  Eigen::MatrixXd work = P;
  for (Eigen::Index level = K; level >= 0; --level) {
    left.row(K - level) = work.row(0);
    right.row(level) = work.row(level);
    if (level > 0)
      work.topRows(level) = 0.5 * (work.topRows(level) + work.middleRows(1, level)).eval();
  }
}

struct Piece {
  Eigen::MatrixXd points;
  double t0, h;
  int depth;
};

}  // namespace

PathDeviation path_deviation(const JointSpline& spline, const std::vector<int>& given_indices,
                             double rtol, double atol, int max_depth) {
  const int N = spline.intervals(), n = spline.dof(), k = spline.degree();
  // A full start state's free knots 1..m are no waypoints of the path (their positions are the
  // spline's): the deviation between the start and the next waypoint is from that segment.
  const int free = spline.boundary().free_knots();
  std::vector<int> waypoint_indices;
  for (int i : given_indices)
    if (i < 1 || i > free) waypoint_indices.push_back(i);
  const auto M = static_cast<int>(waypoint_indices.size());
  if (M < 2 || waypoint_indices.front() != 0 || waypoint_indices.back() != N)
    argument_message("waypoint_indices", "waypoint_indices must run from 0 to ", N, " (", M, " entries)");
  for (int i = 1; i < M; ++i)
    if (!(waypoint_indices[i] > waypoint_indices[i - 1]))
      argument_message("waypoint_indices", "waypoint_indices must be strictly increasing at ", i);
  const Eigen::MatrixXd& q = spline.waypoints();
  const Eigen::VectorXd times = spline.times();
  PathDeviation out;
  out.per_segment.setZero(M - 1);
  out.attained.setZero(M - 1);
  std::vector<Piece> open;
  Eigen::MatrixXd left, right;
  for (int i = 0; i + 1 < M; ++i) {
    const Eigen::VectorXd a = q.row(waypoint_indices[i]).transpose();
    const Eigen::VectorXd d = q.row(waypoint_indices[i + 1]).transpose() - a;
    const double d2 = d.squaredNorm();
    double best = 0.0, best_t = times[waypoint_indices[i]], loose = 0.0;
    auto attain = [&](const Eigen::MatrixXd& P, double t0, double h) {
      // the curve's ends are its first and last control points
      for (int e : {0, k}) {
        const double v = segment_distance(P.row(e).transpose(), a, d, d2);
        if (v > best) best = v, best_t = t0 + (e ? h : 0.0);
      }
    };
    open.clear();
    for (int j = waypoint_indices[i]; j < waypoint_indices[i + 1]; ++j) {
      Eigen::MatrixXd P(k + 1, n);
      for (int p = 0; p < n; ++p) P.col(p) = spline.bernstein(p, j, 0).array() + q(j, p);
      attain(P, times[j], spline.dt()[j]);
      open.push_back(Piece{std::move(P), times[j], spline.dt()[j], 0});
    }
    while (!open.empty()) {
      Piece piece = std::move(open.back());
      open.pop_back();
      double bound = 0.0;
      for (int e = 0; e <= k; ++e)
        bound = std::max(bound, segment_distance(piece.points.row(e).transpose(), a, d, d2));
      if (bound <= best * (1.0 + rtol) + atol) continue;
      if (piece.depth >= max_depth) {
        loose = std::max(loose, bound);
        continue;
      }
      halve(piece.points, left, right);
      const double h = 0.5 * piece.h;
      attain(left, piece.t0, h);  // its last point is the midpoint
      open.push_back(Piece{right, piece.t0 + h, h, piece.depth + 1});
      open.push_back(Piece{left, piece.t0, h, piece.depth + 1});
    }
    out.attained[i] = best;
    out.per_segment[i] = std::max(loose, best * (1.0 + rtol) + atol);
    if (best >= out.attained.maxCoeff()) out.worst_time = best_t;
  }
  out.max_deviation = out.per_segment.maxCoeff();
  return out;
}

}  // namespace timejerk
