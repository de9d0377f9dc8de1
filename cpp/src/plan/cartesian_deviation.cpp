#include "timejerk/plan/cartesian_deviation.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"
#include "tool_hull.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace timejerk {

Eigen::VectorXd reach_bounds(const Robot& robot) {
  const std::vector<ChainSegment>& chain = robot.segments();
  const Eigen::MatrixX2d limits = robot.position_limits();
  Eigen::VectorXd out(robot.dof());
  double beyond = 0.0;  // summed offsets from the current segment's joint to the flange
  int joint = robot.dof();
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    if (it->movable) {
      --joint;
      if (it->type == JointType::prismatic) {
        const double travel = std::max(std::abs(limits(joint, 0)), std::abs(limits(joint, 1)));
        if (!std::isfinite(travel))
          argument_error("robot", "", "needs finite position limits on its prismatic joint ",
                         joint + 1, " for a certified Cartesian deviation");
        out[joint] = 1.0;
        beyond += travel;
      } else {
        out[joint] = beyond;
      }
    }
    // this segment's origin offset lies between its parent's joint and its own
    beyond += it->origin.topRightCorner<3, 1>().norm();
  }
  return out;
}

namespace {

using detail::acceleration_bound;
using detail::bezier;
using detail::interval_hulls;
using detail::IntervalHull;

// One path segment as seen by the bound.
struct Candidate {
  const Segment* segment;
  double rate;           // slerp rate of its orientation [rad/m]
  Eigen::Vector3d axis;  // the slerp's rotation axis in the base frame (constant along it)
};

// The tool at one time: position, velocity, rotation.
struct ToolState {
  Eigen::Vector3d p, v, omega;  // position, velocity, angular velocity
  Eigen::Quaterniond rotation;
};

// Distance data of p against one segment.
struct Against {
  double distance;           // to the clamped segment [m]
  double sigma;              // arc length of its closest point [m]
  bool in_range;             // the unclamped projection is inside the segment
  Eigen::VectorXd g, dg;     // distance vector and its time derivative (in range)
  double perp = 0.0;         // arc: distance from the axis |p_perp| [m]
  double sigma_rate = 0.0;   // d sigma / dt of the unclamped projection [m/s]
  bool smooth = false;       // the projection stays inside the segment over the piece
};

Against against(const Segment& segment, const ToolState& tool) {
  Against out;
  if (const Line* line = std::get_if<Line>(&segment)) {
    const Eigen::Vector3d u = (line->end() - line->start()) / line->length();
    const Eigen::Vector3d w = tool.p - line->start();
    const double s = w.dot(u);
    out.in_range = s >= 0.0 && s <= line->length();
    out.sigma = std::clamp(s, 0.0, line->length());
    out.distance = (w - out.sigma * u).norm();
    out.g = w - s * u;
    out.dg = tool.v - tool.v.dot(u) * u;
    out.sigma_rate = tool.v.dot(u);
    return out;
  }
  const Arc& arc = std::get<Arc>(segment);
  const Eigen::Vector3d& n = arc.axis();
  const Eigen::Vector3d w = tool.p - arc.center();
  const double z = n.dot(w);
  const Eigen::Vector3d wp = w - z * n;
  out.perp = wp.norm();
  const Eigen::Vector3d e1 = (arc.start() - arc.center()) / arc.radius();
  const Eigen::Vector3d e2 = n.cross(e1);
  double phi = std::atan2(wp.dot(e2), wp.dot(e1));
  if (phi < 0.0) phi += 2.0 * M_PI;
  out.in_range = out.perp > 0.0 && phi <= arc.angle();
  if (out.in_range) {
    out.sigma = arc.radius() * phi;
  } else {  // the nearer end
    const double to_start = (tool.p - arc.start()).norm(), to_end = (tool.p - arc.end()).norm();
    out.sigma = to_start <= to_end ? 0.0 : arc.length();
  }
  out.distance = (tool.p - arc.position(out.sigma)).norm();
  out.g = Eigen::Vector2d(z, out.perp - arc.radius());
  const Eigen::Vector3d vp = tool.v - n.dot(tool.v) * n;
  out.dg = Eigen::Vector2d(n.dot(tool.v), out.perp > 0.0 ? wp.dot(vp) / out.perp : 0.0);
  out.sigma_rate =
      out.perp > 0.0 ? arc.radius() * n.cross(wp).dot(vp) / (out.perp * out.perp) : 0.0;
  return out;
}

struct Piece {
  int interval;
  double u0, u1;  // local times in [0, 1] of the interval
  int depth;
};

}  // namespace

CartesianDeviation cartesian_deviation(const Task& task, const JointSpline& spline,
                                       const DeviationOptions& options) {
  if (!task.has_path())
    argument_error("task", "", "must be a Cartesian task (a joint-space task has no path)");
  require_positive(options.relative_tolerance, "relative_tolerance");
  require_nonnegative(options.position_floor, "position_floor");
  require_nonnegative(options.orientation_floor, "orientation_floor");
  const int N = spline.intervals(), n = spline.dof();
  // (with a full start state knots 1..m are free: the spline solved their positions)
  const int free = task.boundary().free_knots();
  const Eigen::Index rows = task.waypoints().rows();
  const Eigen::Index tail = rows - 1 - free;
  if (spline.waypoints().rows() != rows || n != task.dof() || tail < 1 ||
      spline.waypoints().row(0) != task.waypoints().row(0) ||
      spline.waypoints().bottomRows(tail) != task.waypoints().bottomRows(tail))
    argument_error("spline", "", "must interpolate the task's waypoints");
  const Robot& robot = task.robot();
  const Path& path = task.path();
  const Eigen::VectorXd C = reach_bounds(robot);
  std::vector<char> revolute(n);
  for (int j = 0; j < n; ++j) revolute[j] = robot.joint_types()[j] == JointType::revolute;
  const Eigen::VectorXd times = spline.times();
  const Eigen::VectorXd& s = task.arc_lengths();
  const auto& segments = path.segments();
  const std::vector<double> starts = path.segment_starts();

  // Per interval: Bernstein coefficients of q and q', and the hull bounds.
  const std::vector<IntervalHull> hull = interval_hulls(spline);
  std::vector<double> speed_bound(N), accel_bound(N), omega_bound(N), spin_bound(N);
  std::vector<std::vector<Candidate>> candidates(N);
  for (int i = 0; i < N; ++i) {
    const Eigen::VectorXd &V = hull[i].V, &A = hull[i].A;
    double speed = 0.0, omega = 0.0, spin = 0.0;
    for (int j = 0; j < n; ++j) {
      speed += C[j] * V[j];
      // |omega'| <= sum |q_j''| + sum_j |q_j'| sum_{k<j} |q_k'| (z_j turns with the joints before)
      if (revolute[j]) spin += A[j] + V[j] * omega, omega += V[j];
    }
    speed_bound[i] = speed, accel_bound[i] = acceleration_bound(C, hull[i]);
    omega_bound[i] = omega, spin_bound[i] = spin;
    // the segments over the arc lengths of this interval widened by one interval each side
    const double lo = s[std::max(i - 1, 0)], hi = s[std::min(i + 2, N)];
    for (std::size_t m = 0; m < segments.size(); ++m) {
      const double a = starts[m], b = a + length(segments[m]);
      if (b >= lo && a <= hi) {
        const Eigen::AngleAxisd turn(start_orientation(segments[m]).inverse() *
                                     end_orientation(segments[m]));
        const Eigen::Vector3d axis = start_orientation(segments[m]) * turn.axis();
        const double angle = rotation_angle(start_orientation(segments[m]),
                                            end_orientation(segments[m]));
        candidates[i].push_back(Candidate{&segments[m], angle / length(segments[m]), axis});
      }
    }
  }

  CartesianDeviation out;
  Eigen::VectorXd q(n), qd(n), work;
  auto tool_at = [&](int i, double u) {
    for (int j = 0; j < n; ++j) {
      q[j] = bezier(hull[i].position[j], u, work);
      qd[j] = bezier(hull[i].velocity[j], u, work);
    }
    const Eigen::Matrix4d pose = robot.fk(q);
    const Eigen::MatrixXd J = robot.jacobian(q);
    ++out.evaluations;
    ToolState tool;
    tool.p = pose.topRightCorner<3, 1>();
    tool.v = J.topRows(3) * qd;
    tool.omega = J.bottomRows(3) * qd;
    tool.rotation = Eigen::Quaterniond(Eigen::Matrix3d(pose.topLeftCorner<3, 3>()));
    return tool;
  };
  const double rtol = options.relative_tolerance;
  // The bounds on piece [u0, u1] of interval i; updates the attained value of the quantity
  // refined (the orientation: `turn`) at its centre.
  auto bound = [&](const Piece& piece, bool turn, double& bound_p, double& bound_o) {
    const int i = piece.interval;
    const double h = spline.dt()[i];
    const double uc = 0.5 * (piece.u0 + piece.u1), r = 0.5 * (piece.u1 - piece.u0) * h;
    const double tc = times[i] + uc * h;
    const ToolState tool = tool_at(i, uc);
    const double vmax = speed_bound[i], amax = accel_bound[i];
    std::vector<Against> seen;
    double attained_p = std::numeric_limits<double>::infinity();
    bound_p = std::numeric_limits<double>::infinity();
    for (const Candidate& c : candidates[i]) {
      seen.push_back(against(*c.segment, tool));
      const Against& a = seen.back();
      attained_p = std::min(attained_p, a.distance);
      double b = a.distance + r * vmax;  // 1-Lipschitz in p
      if (const Arc* arc = std::get_if<Arc>(c.segment)) {
        const double perp_min = a.perp - r * vmax;
        const double phi = a.sigma / arc->radius(), spread = perp_min > 0 ? r * vmax / perp_min : 1e300;
        if (a.in_range && perp_min > 0.0 && phi - spread >= 0.0 && phi + spread <= arc->angle()) {
          seen.back().smooth = true;
          const double curvature = amax + vmax * vmax / perp_min;
          b = std::min(b, std::max((a.g - r * a.dg).norm(), (a.g + r * a.dg).norm()) +
                              0.5 * curvature * r * r);
        }
      } else {
        const Line& line = std::get<Line>(*c.segment);
        if (a.in_range && a.sigma - r * vmax >= 0.0 && a.sigma + r * vmax <= line.length())
          seen.back().smooth = true,
          b = std::min(b, std::max((a.g - r * a.dg).norm(), (a.g + r * a.dg).norm()) +
                              0.5 * amax * r * r);
      }
      bound_p = std::min(bound_p, b);
    }
    bound_o = 0.0;
    if (!turn) {
      if (attained_p > out.position_attained) {
        out.position_attained = attained_p;
        out.position_time = tc;
      }
      return;
    }
    // the closest point lies on a candidate that can be nearer than the best upper bound
    double attained_o = 0.0;
    bool first = true;
    for (std::size_t m = 0; m < seen.size(); ++m) {
      const Against& a = seen[m];
      if (a.distance - r * vmax > bound_p) continue;
      const Candidate& c = candidates[i][m];
      const double angle = rotation_angle(tool.rotation, orientation(*c.segment, a.sigma));
      double sigma_rate = vmax;
      if (const Arc* arc = std::get_if<Arc>(c.segment)) {
        const double perp_min = a.perp - r * vmax;
        sigma_rate = perp_min > 0.0 ? vmax * arc->radius() / perp_min
                                    : std::numeric_limits<double>::infinity();
      }
      const double rate = omega_bound[i] + (c.rate > 0.0 ? c.rate * sigma_rate : 0.0);
      double b = angle + r * rate;
      if (a.smooth) {
        // The error rotation E = O(sigma)^T R turns at omega_E = omega - sigma' rate axis (the
        // slerp's axis is fixed in space), |omega_E'| <= |omega'| + rate |sigma''|: so
        // angle(E(t)) <= angle(E(c)) + r |omega_E(c)| + (spin + rate |sigma''|) r^2 / 2.
        double sigma_accel = amax;  // a line: sigma'' = u . p''
        if (const Arc* arc = std::get_if<Arc>(c.segment)) {
          const double perp_min = a.perp - r * vmax;
          sigma_accel = arc->radius() * (amax / perp_min + 2.0 * vmax * vmax / (perp_min * perp_min));
        }
        const Eigen::Vector3d omega_e = tool.omega - a.sigma_rate * c.rate * c.axis;
        b = std::min(b, angle + r * omega_e.norm() +
                            0.5 * (spin_bound[i] + c.rate * sigma_accel) * r * r);
      }
      bound_o = std::max(bound_o, b);
      if (a.distance == attained_p || first) attained_o = angle;  // at the closest candidate
      first = false;
    }
    if (attained_o > out.orientation_attained) {
      out.orientation_attained = attained_o;
      out.orientation_time = tc;
    }
  };

  auto target_p = [&] {
    return std::max(out.position_attained * (1.0 + rtol), options.position_floor);
  };
  auto target_o = [&] {
    return std::max(out.orientation_attained * (1.0 + rtol), options.orientation_floor);
  };
  // Branch and bound on one quantity, the widest piece first: a max-heap on the piece's bound,
  // so that when the evaluation budget ends the open pieces are the tightest that budget
  // allows (depth first, one interval's refinement could spend it all and leave the others at
  // their coarse bounds). Position and orientation are refined apart, each with its own
  // budget: a piece refined for one quantity does not loosen the other, and the position
  // certificate is the same whether the orientation is asked for or not.
  // Returns the certified maximum of the quantity.
  auto refine = [&](bool turn) {
    auto target = [&] { return turn ? target_o() : target_p(); };
    using Open = std::pair<double, Piece>;
    auto wider = [](const Open& a, const Open& b) {  // ties: the earlier piece (determinism)
      if (a.first != b.first) return a.first < b.first;
      if (a.second.interval != b.second.interval) return a.second.interval > b.second.interval;
      return a.second.u0 > b.second.u0;
    };
    std::priority_queue<Open, std::vector<Open>, decltype(wider)> pending(wider);
    const int budget = out.evaluations + options.max_evaluations;
    auto push = [&](const Piece& piece) {
      double bp, bo;
      bound(piece, turn, bp, bo);
      pending.push({turn ? bo : bp, piece});
    };
    // First the centres of every interval (good attained values prune the rest early).
    for (int i = 0; i < N; ++i) push(Piece{i, 0.0, 1.0, 0});
    double loose = 0.0;
    while (!pending.empty() && pending.top().first > target()) {
      const auto [b, piece] = pending.top();
      pending.pop();
      if (piece.depth >= options.max_depth || out.evaluations >= budget) {
        loose = std::max(loose, b);
        continue;
      }
      const double um = 0.5 * (piece.u0 + piece.u1);
      push(Piece{piece.interval, piece.u0, um, piece.depth + 1});
      push(Piece{piece.interval, um, piece.u1, piece.depth + 1});
    }
    return std::max(target(), loose);
  };
  out.position = refine(false);
  out.orientation = options.orientation ? refine(true) : 0.0;
  return out;
}

}  // namespace timejerk
