// Robot: built-in UR models, FK against the URDF/KDL model and hand-computed poses, Jacobian
// against finite differences and KDL, manipulability, limits, input errors, copies and threads.
#include "test_robot_support.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/kinematics/robot.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <complex>
#include <functional>
#include <stdexcept>
#include <thread>
#include <vector>

namespace timejerk {
namespace {

using testing::message_of;
using testing::random_q;

std::vector<Robot> all_builtin() {
  return {Robot::ur3(), Robot::ur5(), Robot::ur10(), Robot::ur3e(),
          Robot::ur5e(), Robot::ur10e(), Robot::ur16e()};
}

Robot ur10_urdf() { return Robot::from_urdf(testing::ur10_urdf_path(), "base_link", "tool0"); }

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(Robot, BuiltinUr10MatchesUrdfOn1000RandomConfigurations) {
  const Robot builtin = Robot::ur10();
  const Robot urdf = ur10_urdf();
  std::mt19937_64 rng(20240601);
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd q = random_q(rng, 6, -2 * M_PI, 2 * M_PI);
    worst = std::max(worst, (builtin.fk(q) - urdf.fk(q)).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-10);
}

TEST(Robot, ZeroConfigurationIsTheHandComputedPose) {
  // q = 0: the arm lies along -x of the base; flange at (a2 + a3, -(d4 + d6), d1 - d5) with
  // x6 = x0, y6 = z0, z6 = -y0 (e.g. the UR5's widely quoted (-817.25, -191.45, -5.491) mm).
  for (const Robot& robot : all_builtin()) {
    const UrParameters p = *robot.ur_parameters();
    Eigen::Matrix4d expected;
    expected << 1, 0, 0, p.a2 + p.a3,  //
        0, 0, -1, -(p.d4 + p.d6),      //
        0, 1, 0, p.d1 - p.d5,          //
        0, 0, 0, 1;
    EXPECT_LE((robot.fk(Eigen::VectorXd::Zero(6)) - expected).cwiseAbs().maxCoeff(), 1e-15)
        << robot.name();
  }
  const Eigen::Vector3d ur5 = Robot::ur5().fk(Eigen::VectorXd::Zero(6)).topRightCorner<3, 1>();
  EXPECT_NEAR(ur5.x(), -0.81725, 1e-12);
  EXPECT_NEAR(ur5.y(), -0.19145, 1e-12);
  EXPECT_NEAR(ur5.z(), -0.005491, 1e-12);
}

TEST(Robot, UprightConfigurationIsTheHandComputedPose) {
  // q = (0, -pi/2, 0, -pi/2, 0, 0): arm straight up; by hand from the DH table the flange is at
  // (0, -(d4 + d6), d1 - a2 - a3 + d5) with x6 = -x0, y6 = -z0, z6 = -y0.
  const Robot robot = Robot::ur10();
  const UrParameters p = *robot.ur_parameters();
  const Eigen::Matrix4d T = robot.fk(vec({0, -M_PI / 2, 0, -M_PI / 2, 0, 0}));
  EXPECT_NEAR(T(0, 3), 0.0, 1e-15);
  EXPECT_NEAR(T(1, 3), -(p.d4 + p.d6), 1e-15);
  EXPECT_NEAR(T(2, 3), p.d1 - p.a2 - p.a3 + p.d5, 1e-15);
  Eigen::Matrix3d R;
  R << -1, 0, 0, 0, 0, -1, 0, -1, 0;
  EXPECT_LE((T.topLeftCorner<3, 3>() - R).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Robot, JacobianMatchesCentralFiniteDifferences) {
  std::mt19937_64 rng(7);
  std::vector<Robot> robots = all_builtin();
  robots.push_back(ur10_urdf());
  for (const Robot& robot : robots) {
    double worst = 0.0;
    for (int k = 0; k < 200; ++k) {
      const Eigen::VectorXd q = random_q(rng, 6);
      worst = std::max(
          worst, (robot.jacobian(q) - testing::numeric_jacobian(robot, q)).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst, 1e-6) << robot.name();
  }
}

TEST(Robot, AnalyticJacobianMatchesKdl) {
  const Robot builtin = Robot::ur10();
  const Robot urdf = ur10_urdf();
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd q = random_q(rng, 6, -2 * M_PI, 2 * M_PI);
    worst = std::max(worst, (builtin.jacobian(q) - urdf.jacobian(q)).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-10);
}

TEST(Robot, ManipulabilityVanishesAtSingularPoses) {
  const Robot robot = Robot::ur10();
  const std::vector<Eigen::VectorXd> singular = {
      vec({0, -M_PI / 2, 0, -M_PI / 2, 0, 0}),  // upright
      vec({0.3, -1.0, 0.0, 0.8, 1.1, -0.4}),    // elbow straight
      vec({0.3, -1.0, 1.2, 0.8, 0.0, -0.4}),    // wrist: q5 = 0
      vec({0.3, -1.0, 1.2, 0.8, M_PI, -0.4}),   // wrist: q5 = pi
  };
  for (const Eigen::VectorXd& q : singular) {
    EXPECT_LE(robot.manipulability(q), 1e-12) << q.transpose();
    EXPECT_LE(ur10_urdf().manipulability(q), 1e-12) << q.transpose();
  }
  // Shoulder singular: wrist-2 origin on the plane of base axis and w (X + d5 s234 = 0).
  const UrParameters p = *robot.ur_parameters();
  const double q3 = 1.0, q234 = 0.5;
  const std::complex<double> A(p.a2 + p.a3 * std::cos(q3), p.a3 * std::sin(q3));
  const double q2 = std::acos(-p.d5 * std::sin(q234) / std::abs(A)) - std::arg(A);
  const Eigen::VectorXd shoulder = vec({0.2, q2, q3, q234 - q2 - q3, 0.7, 0.3});
  EXPECT_LE(robot.manipulability(shoulder), 1e-12);
  // A generic pose is far from singular, and the value is sqrt(det(J J^T)) computed directly.
  const Eigen::VectorXd q = vec({0.3, -1.0, 1.2, 0.4, 0.9, -0.5});
  const Eigen::MatrixXd J = robot.jacobian(q);
  EXPECT_GT(robot.manipulability(q), 1e-3);
  EXPECT_NEAR(robot.manipulability(q), std::sqrt((J * J.transpose()).determinant()), 1e-12);
}

TEST(Robot, BuiltinLimitsAndNames) {
  const Robot ur10 = Robot::ur10();
  EXPECT_EQ(ur10.name(), "ur10");
  EXPECT_EQ(ur10.dof(), 6);
  EXPECT_TRUE(ur10.has_analytic_ik());
  EXPECT_EQ(ur10.joint_names().front(), "shoulder_pan_joint");
  EXPECT_EQ(ur10.joint_names().back(), "wrist_3_joint");
  const Eigen::MatrixX2d pos = ur10.position_limits();
  ASSERT_EQ(pos.rows(), 6);
  for (int i = 0; i < 6; ++i) {
    const double bound = i == 2 ? M_PI : 2 * M_PI;
    EXPECT_EQ(pos(i, 0), -bound);
    EXPECT_EQ(pos(i, 1), bound);
  }
  // The 2.094 rad/s (base, shoulder) and 3.14 rad/s (others), here exact degrees.
  const Eigen::VectorXd v10 = ur10.velocity_limits();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(v10[i], i < 2 ? 2.094 : 3.14, 2e-3);
  EXPECT_DOUBLE_EQ(v10[0], 2 * M_PI / 3);
  EXPECT_EQ(Robot::ur10e().velocity_limits(), v10);
  EXPECT_EQ(Robot::ur5().velocity_limits(), Eigen::VectorXd::Constant(6, M_PI));
  EXPECT_DOUBLE_EQ(Robot::ur3().velocity_limits()[5], 2 * M_PI);
  EXPECT_EQ(Robot::ur3().joint_types()[5], JointType::continuous);
  EXPECT_TRUE(std::isinf(Robot::ur3().position_limits()(5, 1)));
  EXPECT_EQ(Robot::ur3e().joint_types()[5], JointType::revolute);
  // The e-Series DH values of the issue.
  const UrParameters e = UrParameters::ur10e();
  EXPECT_EQ(e.d1, 0.1807);
  EXPECT_EQ(e.a2, -0.6127);
  EXPECT_EQ(e.a3, -0.57155);
  EXPECT_EQ(e.d4, 0.17415);
  EXPECT_EQ(e.d5, 0.11985);
  EXPECT_EQ(e.d6, 0.11655);
}

TEST(Robot, BadJointVectorsAreRejectedWithTheirName) {
  const Robot robot = Robot::ur10();
  EXPECT_EQ(message_of<std::invalid_argument>([&] { robot.fk(Eigen::VectorXd::Zero(5)); }),
            "q must have 6 entries, got 5");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[2] = std::nan("");
  EXPECT_EQ(message_of<std::invalid_argument>([&] { robot.jacobian(q); }),
            "q[2] must be finite, got nan");
  EXPECT_EQ(message_of<std::invalid_argument>([&] { ur10_urdf().fk(Eigen::VectorXd::Zero(7)); }),
            "q must have 6 entries, got 7");
}

TEST(Robot, CopiesAreIndependentAndThreadsAgree) {
  // Each thread evaluates the same configurations on its own copy and, concurrently, on one
  // shared URDF robot (which serialises on its mutex); all must equal a serial reference.
  const Robot shared = ur10_urdf();
  std::mt19937_64 rng(3);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < 300; ++k) qs.push_back(random_q(rng, 6));
  std::vector<Eigen::Matrix4d> reference;
  for (const auto& q : qs) reference.push_back(shared.fk(q));

  std::vector<double> worst(4, 0.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      const Robot own = shared;  // deep copy
      for (std::size_t k = 0; k < qs.size(); ++k) {
        const double e1 = (own.fk(qs[k]) - reference[k]).cwiseAbs().maxCoeff();
        const double e2 = (shared.fk(qs[k]) - reference[k]).cwiseAbs().maxCoeff();
        worst[static_cast<std::size_t>(t)] = std::max({worst[static_cast<std::size_t>(t)], e1, e2});
      }
    });
  }
  for (auto& th : threads) th.join();
  for (double w : worst) EXPECT_EQ(w, 0.0);

  Robot moved = Robot(shared);
  Robot assigned = Robot::ur5();
  assigned = moved;
  EXPECT_EQ(assigned.name(), "ur10");
  EXPECT_EQ(assigned.fk(qs[0]), reference[0]);
}

}  // namespace
}  // namespace timejerk
