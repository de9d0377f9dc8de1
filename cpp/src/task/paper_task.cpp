// Task::paper(): the default task, the paper's experiment (UR10, four spatial arcs and two
// lines, N = 100, T_uniform = 20 s, vmax = 1 rad/s, amax = 2 rad/s^2, a = 0.9, b = 0.1) on a
// path of our own, since the paper gives no coordinates.
//
// The path is a glue bead laid over a step, in the UR10's base frame [m] (z up, the table top
// at z = 0.10):
//   1. line   0.15 m along +x from (0.45, -0.56, 0.10);
//   2. arc    R 0.25, horizontal, turning left 90 deg (now heading +y);
//   3. arc    R 0.45, vertical (plane x = 0.85), climbing 30 deg onto the ramp;
//   4. line   0.20 m up the 30 deg ramp;
//   5. arc    R 0.45, vertical, levelling out on top of the step (z = 0.32);
//   6. arc    R 0.25, horizontal, turning left 90 deg (ending heading -x at (0.60, 0.56, 0.32)).
// The arcs lie in three different planes, tangents are continuous at every junction.
// The nozzle stays normal to the surface (tool z = -surface normal: it tilts 30 deg over the
// climbs) and yaws 45 deg through each corner (tool x = half-turned heading, projected onto the
// surface), so the orientation varies along the path and the wrist works.
// With T_uniform = 20 s the path speed cruises at 0.11 m/s; the uniform trajectory is feasible
// with its peak joint acceleration at about two thirds of amax (tests/python/test_task.py checks
// 40%..80%), so the limits bind when the time is cut by about a fifth.
#include "timejerk/task/task.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace timejerk {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Tool orientation for a heading (tool x, projected onto the surface) and a surface normal
// (tool z points into the surface).
Eigen::Quaterniond tool_frame(double yaw, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d z = -normal.normalized();
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d x = (heading - heading.dot(z) * z).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return Eigen::Quaterniond(R);
}

}  // namespace

Task Task::paper() {
  const double table = 0.10, line1 = 0.15, corner = 0.25, bend = 0.45, ramp = 0.20;
  const double slope = 30.0 * kPi / 180.0;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up = Z, ramp_normal(0.0, -std::sin(slope), std::cos(slope));
  const Eigen::Quaterniond o0 = tool_frame(0.0, up), o1 = tool_frame(kPi / 4, up),
                           o2 = tool_frame(kPi / 4, ramp_normal), o3 = tool_frame(kPi / 2, up);

  std::vector<Segment> segments;
  const Eigen::Vector3d p0(0.45, -0.56, table);
  const Eigen::Vector3d p1 = p0 + line1 * X;
  segments.emplace_back(Line(p0, p1, o0));
  const Arc corner1 = Arc::from_center(p1 + corner * Eigen::Vector3d::UnitY(), Z, kPi / 2, p1, o0, o1);
  segments.emplace_back(corner1);
  const Eigen::Vector3d p2 = corner1.end();
  const Arc climb = Arc::from_center(p2 + bend * Z, X, slope, p2, o1, o2);
  segments.emplace_back(climb);
  const Eigen::Vector3d p3 = climb.end();
  const Eigen::Vector3d p4 = p3 + ramp * climb.tangent(climb.length());
  segments.emplace_back(Line(p3, p4, o2));
  const Arc level = Arc::from_center(p4 - bend * ramp_normal, -X, slope, p4, o2, o1);
  segments.emplace_back(level);
  const Eigen::Vector3d p5 = level.end();
  segments.emplace_back(Arc::from_center(p5 - corner * X, Z, kPi / 2, p5, o1, o3));

  Eigen::VectorXd seed(6);
  seed << 2.02, -0.85, 1.62, 0.81, 1.57, 0.45;
  return Task(Robot::ur10(), Path(std::move(segments)), seed, TaskSettings{});
}

}  // namespace timejerk
