// timejerk_example: the C++ API end to end (grows with the library; ctest runs it).
//
// Kinematics: the UR10's flange pose at one configuration, all analytic IK solutions of that
// pose, the one nearest to a seed, and the same pose solved numerically on the UR10 URDF.
// Planning: Task::paper() (the paper's experiment) with Uniform, PSO and HPSO at Table I's
// budget, printed as the rows of Table II, each trajectory checked (certified limits, 1 kHz
// samples, Cartesian deviation). Exits non-zero if a round trip or a check fails.
#include "timejerk/plan/check.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/plan/planner.hpp"
#include "timejerk/kinematics/robot.hpp"
#include "timejerk/common/version.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

namespace {

void print_pose(const Eigen::Matrix4d& T) {
  for (int r = 0; r < 3; ++r)
    std::printf("  [% .6f % .6f % .6f]   p%c = % .6f m\n", T(r, 0), T(r, 1), T(r, 2), "xyz"[r],
                T(r, 3));
}

void print_q(const char* label, const Eigen::VectorXd& q) {
  std::printf("%s", label);
  for (Eigen::Index i = 0; i < q.size(); ++i) std::printf(" % .6f", q[i]);
  std::printf("\n");
}

// Largest of position [m] and rotation [rad] error of fk(q) against the pose.
double residual(const timejerk::Robot& robot, const Eigen::VectorXd& q, const Eigen::Matrix4d& T) {
  const timejerk::PoseError e = timejerk::pose_error(robot.fk(q), T);
  return e.position > e.rotation ? e.position : e.rotation;
}

// The paper's experiment: one Table II row per method; false if a check fails or a swarm does
// not beat the uniform baseline.
bool plan_paper_task() {
  using namespace timejerk;
  const Task task = Task::paper();
  std::printf("\nTask::paper(): UR10, %zu segments, %.4f m, N = %d, T_uniform = %g s\n",
              task.path().segments().size(), task.path().length(), task.settings().intervals,
              task.settings().duration);
  std::printf("%-8s %9s %9s %9s %9s %9s %9s %8s %8s %9s\n", "method", "T [s]", "J", "fitness",
              "max|qd|", "max|qdd|", "feasible", "evals", "wall [s]", "dev [mm]");
  bool ok = true;
  double uniform_fitness = 0.0;
  // sqp and hpso_sqp: the gradient planner, beyond the paper.
  for (const Method method :
       {Method::uniform, Method::pso, Method::hpso, Method::sqp, Method::hpso_sqp}) {
    PlanOptions options;
    options.method = method;
    const Result r = optimize(task, options);
    const TrajectoryCheck check = check_trajectory(r.trajectory);
    const Evaluation& e = r.evaluation;
    std::printf("%-8s %9.4f %9.4f %9.5f %9.4f %9.4f %9s %8ld %8.3f %9.4f\n",
                to_string(method).c_str(), e.total_time, e.jerk, e.fitness,
                e.max_velocity.maxCoeff(), e.max_acceleration.maxCoeff(),
                e.feasible ? "yes" : "NO", r.swarm.evaluations, r.wall_time,
                check.max_position_deviation * 1e3);
    if (method == Method::uniform) uniform_fitness = e.fitness;
    ok = ok && check.within_limits && (method == Method::uniform || e.fitness < uniform_fitness);
    if (is_sqp_method(method)) ok = ok && r.sqp.feasible && r.sqp.status != SqpStatus::infeasible;
  }
  std::printf("paper (for reference): Uniform 20 s / 19.3154 / 19.93154; PSO 18.5858 s / 7.2879 / "
              "17.45601; HPSO 17.3158 s / 7.9377 / 16.37799; sqp, hpso_sqp beyond the paper\n");
  return ok;
}

int run() {
  using timejerk::Robot;
  std::printf("timejerk %s\n\n", timejerk::version);

  const Robot ur10 = Robot::ur10();
  Eigen::VectorXd q(6);
  q << 0.3, -1.2, 1.4, -0.6, 1.1, 0.5;
  const Eigen::Matrix4d pose = ur10.fk(q);
  print_q("UR10 q [rad]:", q);
  std::printf("flange pose in the base frame:\n");
  print_pose(pose);

  const Eigen::MatrixXd solutions = ur10.ik(pose);
  std::printf("\n%ld analytic IK solutions [rad] (FK residual):\n",
              static_cast<long>(solutions.rows()));
  bool ok = true;
  for (Eigen::Index i = 0; i < solutions.rows(); ++i) {
    const Eigen::VectorXd s = solutions.row(i).transpose();
    const double err = residual(ur10, s, pose);
    ok = ok && err <= 1e-9;
    std::printf(" ");
    for (Eigen::Index j = 0; j < 6; ++j) std::printf(" % .6f", s[j]);
    std::printf("   (%.1e)\n", err);
  }

  Eigen::VectorXd seed = q;
  seed[0] -= 2 * M_PI - 0.05;  // near q with the base turned back once (limits +-2 pi)
  const Eigen::VectorXd nearest = ur10.ik(pose, seed);
  print_q("\nnearest to a seed near q - (2 pi, 0, ...):", nearest);
  ok = ok && residual(ur10, nearest, pose) <= 1e-9 && std::abs(nearest[0] - q[0] + 2 * M_PI) < 1e-9;

  const Robot urdf = Robot::from_urdf(std::string(TIMEJERK_SOURCE_DIR) +
                                          "/third_party/ur10/ur10.urdf",
                                      "base_link", "tool0");
  const Eigen::VectorXd numeric = urdf.ik(pose, q + Eigen::VectorXd::Constant(6, 0.05));
  print_q("numeric IK on third_party/ur10/ur10.urdf:", numeric);
  const double fk_gap = (urdf.fk(q) - pose).cwiseAbs().maxCoeff();
  std::printf("built-in vs URDF FK: %.1e\n", fk_gap);
  ok = ok && residual(urdf, numeric, pose) <= 1e-9 && fk_gap <= 1e-10;

  std::printf("\nround trips %s\n", ok ? "ok" : "FAILED");
  const bool planned = plan_paper_task();
  std::printf("plans %s\n", planned ? "ok" : "FAILED");
  return ok && planned ? 0 : 1;
}

}  // namespace

int main() {
  try {
    return run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "timejerk_example: %s\n", e.what());
    return 1;
  }
}
