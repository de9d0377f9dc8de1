// Inverse kinematics: analytic round trips on random and singular poses of every built-in arm,
// the documented order, nearest-to-seed selection against brute force, numeric IK of a URDF
// robot against the analytic solutions, and the errors.
#include "test_robot_support.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/kinematics/robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

namespace timejerk {
namespace {

using testing::distance_to_rows;
using testing::message_of;
using testing::random_q;
using testing::uniform;

std::vector<Robot> all_builtin() {
  return {Robot::ur3(), Robot::ur5(), Robot::ur10(), Robot::ur3e(),
          Robot::ur5e(), Robot::ur10e(), Robot::ur16e()};
}

// Worst pose error of the solutions; also checks the range of every angle and distinctness.
double check_solutions(const Robot& robot, const Eigen::MatrixXd& S, const Eigen::Matrix4d& pose) {
  EXPECT_GE(S.rows(), 1);
  EXPECT_LE(S.rows(), 8);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    const PoseError e = pose_error(robot.fk(S.row(i).transpose()), pose);
    worst = std::max({worst, e.position, e.rotation});
    EXPECT_TRUE((S.row(i).array() > -M_PI).all() && (S.row(i).array() <= M_PI).all()) << S;
    for (Eigen::Index j = 0; j < i; ++j)
      EXPECT_GT(testing::wrapped_distance(S.row(i).transpose(), S.row(j).transpose()), 1e-6)
          << "duplicate solutions\n" << S;
  }
  return worst;
}

TEST(Ik, RoundTripOn10000RandomConfigurationsOfEveryArm) {
  for (const Robot& robot : all_builtin()) {
    std::mt19937_64 rng(1234);
    double worst_pose = 0.0, worst_member = 0.0, worst_seeded = 0.0;
    for (int k = 0; k < 10000; ++k) {
      const Eigen::VectorXd q = random_q(rng, 6);
      const Eigen::Matrix4d pose = robot.fk(q);
      const Eigen::MatrixXd S = robot.ik(pose);
      worst_pose = std::max(worst_pose, check_solutions(robot, S, pose));
      worst_member = std::max(worst_member, distance_to_rows(S, q));
      worst_seeded = std::max(worst_seeded, (robot.ik(pose, q) - q).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst_pose, 1e-9) << robot.name();
    EXPECT_LE(worst_member, 1e-8) << robot.name();  // the input is among the solutions
    EXPECT_LE(worst_seeded, 1e-8) << robot.name();  // and is the one closest to itself
  }
}

// Configurations at each kind of singularity, built from their geometric conditions.
std::vector<Eigen::VectorXd> singular_configurations(const UrParameters& p, std::mt19937_64& rng) {
  std::vector<Eigen::VectorXd> out;
  Eigen::VectorXd q(6);
  q << 0, -M_PI / 2, 0, -M_PI / 2, 0, 0;  // upright: shoulder, elbow and wrist singular at once
  out.push_back(q);
  for (int k = 0; k < 300; ++k) {
    // Shoulder: wrist-2 origin in the plane of the base axis and w, i.e. X + d5 s234 = 0.
    const double q3 = uniform(rng, -3.0, 3.0), q234 = uniform(rng, -M_PI, M_PI);
    const std::complex<double> A(p.a2 + p.a3 * std::cos(q3), p.a3 * std::sin(q3));
    const double sign = k % 2 ? 1.0 : -1.0, cosine = -p.d5 * std::sin(q234) / std::abs(A);
    if (std::abs(cosine) <= 1.0) {  // else this elbow angle cannot put the wrist there
      const double q2 = sign * std::acos(cosine) - std::arg(A);
      q << uniform(rng, -M_PI, M_PI), q2, q3, q234 - q2 - q3, uniform(rng, -3.0, 3.0),
          uniform(rng, -3.0, 3.0);
      out.push_back(q.unaryExpr([](double x) { return wrap_angle(x); }));
    }
    // Elbow straight (q3 = 0) and folded (q3 = pi).
    q = random_q(rng, 6);
    q[2] = k % 2 ? 0.0 : M_PI;
    out.push_back(q);
    // Wrist: q5 = 0 or pi.
    q = random_q(rng, 6);
    q[4] = k % 2 ? 0.0 : M_PI;
    out.push_back(q);
  }
  return out;
}

TEST(Ik, SingularPosesKeepTheirSolutions) {
  for (const Robot& robot : all_builtin()) {
    std::mt19937_64 rng(99);
    double worst_pose = 0.0, worst_seeded = 0.0, worst_member = 0.0;
    for (const Eigen::VectorXd& q : singular_configurations(*robot.ur_parameters(), rng)) {
      SCOPED_TRACE(::testing::Message() << robot.name() << " q = " << q.transpose());
      const Eigen::Matrix4d pose = robot.fk(q);
      const Eigen::MatrixXd S = robot.ik(pose);  // never empty: a peer returns 0 rows here
      worst_pose = std::max(worst_pose, check_solutions(robot, S, pose));
      // With the input as seed the input comes back (q6 from the seed at a wrist singularity).
      const Eigen::VectorXd back = robot.ik(pose, q);
      worst_seeded = std::max(worst_seeded, (back - q).cwiseAbs().maxCoeff());
      // The input is among the solutions; at a wrist singularity, where q6 is free (with q2,
      // q3, q4 following it: the self-motion moves the elbow), among those for q6 = its q6.
      const bool wrist = std::abs(std::sin(q[4])) < 1e-12;
      if (!wrist) worst_member = std::max(worst_member, distance_to_rows(S, q));
      const UrIkSolutions hinted = ur_ik(*robot.ur_parameters(), pose, q[5]);
      Eigen::MatrixXd H(hinted.count, 6);
      for (int i = 0; i < hinted.count; ++i) H.row(i) = hinted[i].transpose();
      worst_member = std::max(worst_member, distance_to_rows(H, q));
    }
    EXPECT_LE(worst_pose, 1e-9) << robot.name();
    // Joint-space accuracy at a double root is ~sqrt(rounding), far below any use.
    EXPECT_LE(worst_seeded, 1e-6) << robot.name();
    EXPECT_LE(worst_member, 1e-6) << robot.name();
  }
}

TEST(Ik, DoubleRootsAppearOnceAndWristSingularityUsesTheHint) {
  const Robot robot = Robot::ur10();
  Eigen::VectorXd up(6);
  up << 0, -M_PI / 2, 0, -M_PI / 2, 0, 0;
  const Eigen::Matrix4d upright = robot.fk(up);
  const Eigen::MatrixXd S = robot.ik(upright);
  ASSERT_EQ(S.rows(), 1);  // shoulder, elbow and wrist double roots: one configuration
  EXPECT_LE(testing::wrapped_distance(S.row(0).transpose(), up), 1e-7);
  EXPECT_LE(std::abs(S(0, 5)), 1e-7);  // q6 = 0 without a seed
  // Upright, the self-motion of q6 would pull the straight elbow out of reach: q6 stays 0.
  Eigen::VectorXd seed = up;
  seed[5] = 2.5;
  EXPECT_LE((robot.ik(upright, seed) - up).cwiseAbs().maxCoeff(), 1e-7);

  // With a bent elbow q6 is free at q5 = 0: it comes from the seed, q2, q3, q4 follow.
  Eigen::VectorXd q(6);
  q << 0.3, -1.0, 1.2, 0.8, 0.0, -0.4;
  const Eigen::Matrix4d pose = robot.fk(q);
  EXPECT_NEAR(robot.ik(pose)(0, 5), 0.0, 1e-12);
  seed = q;
  seed[5] = 2.5;
  const Eigen::VectorXd back = robot.ik(pose, seed);
  EXPECT_NEAR(back[5], 2.5, 1e-12);
  // q2 + q3 + q4 + q6 (the invariant at q5 = 0) is kept; q2, q3 follow the moved elbow.
  EXPECT_NEAR(std::remainder(back.sum() - back[0] - back[4] - (q.sum() - q[0] - q[4]), 2 * M_PI),
              0.0, 1e-9);
  EXPECT_LE(pose_error(robot.fk(back), pose).rotation, 1e-12);
  EXPECT_LE(pose_error(robot.fk(back), pose).position, 1e-12);
}

TEST(Ik, NearSingularPosesStayAccurate) {
  const Robot robot = Robot::ur10();
  for (double eps : {1e-4, 1e-7, 1e-9, 1e-11, 1e-13, 1e-15}) {
    for (int joint : {2, 4}) {
      Eigen::VectorXd q(6);
      q << 0.4, -1.1, 0.9, 0.6, 1.3, -0.7;
      q[joint] = eps;
      const Eigen::Matrix4d pose = robot.fk(q);
      EXPECT_LE(check_solutions(robot, robot.ik(pose), pose), 1e-9) << eps;
      const Eigen::VectorXd back = robot.ik(pose, q);
      EXPECT_LE(pose_error(robot.fk(back), pose).position, 1e-9);
      // Near the wrist singularity joint values are ill-conditioned: a pose error of ~1e-16
      // allows q4, q6 errors of ~1e-16 / sin(q5); near the straight elbow ~sqrt(1e-16).
      const double tol = joint == 4 ? 1e-9 + 1e-15 / eps : 2e-6;
      EXPECT_LE((back - q).cwiseAbs().maxCoeff(), tol) << "joint " << joint << " eps " << eps;
    }
  }
}

TEST(Ik, CombinedNearSingularitiesNeverLoseSolutions) {
  // Wrist and elbow both nearly singular: rounding in q6 (~1e-16 / sin q5) must not push the
  // nearly straight elbow out of reach (a regression found by this sweep).
  for (const Robot& robot : all_builtin()) {
    std::mt19937_64 rng(31);
    double worst = 0.0;
    for (int k = 0; k < 3000; ++k) {
      Eigen::VectorXd q = random_q(rng, 6);
      q[4] = (k % 2 ? 1.0 : -1.0) * std::pow(10.0, -uniform(rng, 0.0, 16.0));
      q[2] = (k % 3 ? 1.0 : -1.0) * std::pow(10.0, -uniform(rng, 0.0, 16.0));
      if (k % 5 == 0) q[4] += M_PI;
      const Eigen::Matrix4d pose = robot.fk(q);
      worst = std::max(worst, check_solutions(robot, robot.ik(pose), pose));
      const PoseError e = pose_error(robot.fk(robot.ik(pose, q)), pose);
      worst = std::max({worst, e.position, e.rotation});
    }
    EXPECT_LE(worst, 1e-9) << robot.name();
  }
}

TEST(Ik, SolutionsFollowTheDocumentedBranchOrder) {
  const Robot robot = Robot::ur10();
  const UrParameters p = *robot.ur_parameters();
  std::mt19937_64 rng(5);
  int full = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Matrix4d pose = robot.fk(random_q(rng, 6));
    const Eigen::MatrixXd S = robot.ik(pose);
    if (S.rows() != 8) continue;
    ++full;
    const Eigen::Vector3d p5 = pose.topRightCorner<3, 1>() - p.d6 * pose.block<3, 1>(0, 2);
    const double phi = std::atan2(p5.y(), p5.x()), r = std::hypot(p5.x(), p5.y());
    const double first_q1 = wrap_angle(phi + M_PI / 2 + std::acos(p.d4 / r));
    for (int i = 0; i < 8; ++i) {
      const int shoulder = i / 4, wrist = (i / 2) % 2, elbow = i % 2;
      EXPECT_EQ(S(i, 0), S(shoulder * 4, 0));
      if (shoulder == 0) EXPECT_NEAR(S(i, 0), first_q1, 1e-12);
      EXPECT_EQ(S(i, 4) >= 0, wrist == 0);
      EXPECT_EQ(S(i, 2) >= 0, elbow == 0);
    }
  }
  EXPECT_GT(full, 500);
}

TEST(Ik, SeededIkIsTheNearestEquivalentByBruteForce) {
  // Reference: every solution, every joint shifted by k * 2 pi (|k| <= 3) within the limits,
  // joint by joint (the squared distance is a sum over joints), minimum over solutions.
  const Robot robot = Robot::ur10();
  const Eigen::MatrixX2d lim = robot.position_limits();
  std::mt19937_64 rng(42);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Matrix4d pose = robot.fk(random_q(rng, 6));
    const Eigen::VectorXd seed = random_q(rng, 6, -2 * M_PI, 2 * M_PI);
    const Eigen::MatrixXd S = robot.ik(pose);
    double best = INFINITY;
    for (Eigen::Index i = 0; i < S.rows(); ++i) {
      double d2 = 0.0;
      for (int j = 0; j < 6; ++j) {
        double dj = INFINITY;
        for (int shift = -3; shift <= 3; ++shift) {
          const double v = S(i, j) + 2 * M_PI * shift;
          if (v >= lim(j, 0) && v <= lim(j, 1)) dj = std::min(dj, std::abs(v - seed[j]));
        }
        d2 += dj * dj;
      }
      best = std::min(best, d2);
    }
    const Eigen::VectorXd q = robot.ik(pose, seed);
    EXPECT_NEAR((q - seed).squaredNorm(), best, 1e-9);
    EXPECT_TRUE((q.array() >= lim.col(0).array()).all() && (q.array() <= lim.col(1).array()).all());
    EXPECT_LE(pose_error(robot.fk(q), pose).position, 1e-9);
  }
}

// A finite but far seed overflows the squared distance to inf for every solution; that used to
// leave none selected and raise "no IK solution within the joint position limits".
TEST(Ik, FarSeedStillGetsASolution) {
  const Robot robot = Robot::ur10();
  std::mt19937_64 rng(3);
  for (double far : {1e200, -1e300}) {
    const Eigen::Matrix4d pose = robot.fk(random_q(rng, 6));
    const Eigen::VectorXd q = robot.ik(pose, Eigen::VectorXd::Constant(6, far));
    EXPECT_LE(pose_error(robot.fk(q), pose).position, 1e-9);
    const Eigen::MatrixX2d lim = robot.position_limits();
    EXPECT_TRUE((q.array() >= lim.col(0).array()).all() && (q.array() <= lim.col(1).array()).all());
  }
}

// A base joint at its +-2 pi limit: angle + 2 pi k rounded to an ulp beyond the limit in ~1%
// of these cases, and the Task then rejected the waypoint as outside the position limits.
TEST(Ik, SeededSolutionsAtTheLimitsAreWithinThemExactly) {
  const Robot robot = Robot::ur10();
  const Eigen::MatrixX2d lim = robot.position_limits();
  std::mt19937_64 rng(12);
  int outside = 0;
  for (int k = 0; k < 3000; ++k) {
    Eigen::VectorXd q = random_q(rng, 6, -3.0, 3.0);
    q[0] = k % 2 ? 2 * M_PI : -2 * M_PI;
    const Eigen::VectorXd s = robot.ik(robot.fk(q), q);
    outside += !((s.array() >= lim.col(0).array()).all() && (s.array() <= lim.col(1).array()).all());
    EXPECT_LE(pose_error(robot.fk(s), robot.fk(q)).position, 1e-9);
  }
  EXPECT_EQ(outside, 0);
}

TEST(Ik, UrdfRobotSolvesNumericallyNearTheAnalyticSolution) {
  const Robot urdf = Robot::from_urdf(testing::ur10_urdf_path(), "base_link", "tool0");
  const Robot analytic = Robot::ur10();
  EXPECT_FALSE(urdf.has_analytic_ik());
  std::mt19937_64 rng(8);
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = random_q(rng, 6, -3.0, 3.0);
    const Eigen::VectorXd seed = q + 0.05 * random_q(rng, 6, -1.0, 1.0);
    const Eigen::Matrix4d pose = analytic.fk(q);
    if (analytic.manipulability(q) < 1e-2) continue;  // keep away from branch ambiguity
    const Eigen::VectorXd numeric = urdf.ik(pose, seed);
    const PoseError e = pose_error(urdf.fk(numeric), pose);
    EXPECT_LE(std::max(e.position, e.rotation), numeric_ik_tolerance);
    EXPECT_LE((numeric - analytic.ik(pose, seed)).cwiseAbs().maxCoeff(), 1e-6) << q.transpose();
  }
}

TEST(Ik, ErrorsNameTheProblem) {
  const Robot robot = Robot::ur10();
  Eigen::Matrix4d far = Eigen::Matrix4d::Identity();
  far.topRightCorner<3, 1>() << 3.0, 0.0, 0.5;
  EXPECT_EQ(message_of<UnreachableError>([&] { robot.ik(far); }),
            "ur10 cannot reach the pose at position (3, 0, 0.5) m: no analytic IK solution (out "
            "of reach)");
  EXPECT_NE(message_of<UnreachableError>([&] { robot.ik(far, Eigen::VectorXd::Zero(6)); })
                .find("(3, 0, 0.5) m"),
            std::string::npos);
  // The wrist-2 origin on the base axis is unreachable (it keeps d4 away from it).
  Eigen::Matrix4d axis = Eigen::Matrix4d::Identity();
  axis(2, 3) = 0.5 + UrParameters::ur10().d6;
  EXPECT_NE(message_of<UnreachableError>([&] { robot.ik(axis); }).find("cannot reach"),
            std::string::npos);

  Eigen::Matrix4d bad = Eigen::Matrix4d::Identity();
  bad(0, 3) = std::nan("");
  EXPECT_EQ(message_of<std::invalid_argument>([&] { robot.ik(bad); }),
            "pose[0, 3] must be finite, got nan");
  bad = Eigen::Matrix4d::Identity();
  bad(0, 0) = 2.0;
  EXPECT_NE(message_of<std::invalid_argument>([&] { robot.ik(bad); }).find("rotation block"),
            std::string::npos);
  EXPECT_EQ(message_of<std::invalid_argument>(
                [&] { robot.ik(Eigen::Matrix4d::Identity(), Eigen::VectorXd::Zero(3)); }),
            "seed must have 6 entries, got 3");

  const Robot urdf = Robot::from_urdf(testing::ur10_urdf_path(), "base_link", "tool0");
  EXPECT_NE(message_of<std::invalid_argument>([&] { urdf.ik(Eigen::Matrix4d::Identity()); })
                .find("seed is required"),
            std::string::npos);
  EXPECT_EQ(message_of<UnreachableError>([&] { urdf.ik(far, Eigen::VectorXd::Zero(6)); }),
            "ur10 cannot reach the pose at position (3, 0, 0.5) m: numeric IK from the seed did "
            "not converge to 1e-09 m and rad within the joint limits");
}

// Seeds of any finite size: beyond 1e6 rad they are reduced exactly modulo 2 pi. Before, with
// q6 = 1e15 on the UR3 (wrist 3 unlimited) the returned solution missed the pose by 0.028, with
// 1e17 by 1.7.
TEST(Ik, HugeSeedsGiveSolutionsThatReachThePose) {
  std::mt19937_64 rng(99);
  for (const Robot& robot : all_builtin()) {
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const Eigen::VectorXd q = random_q(rng, 6);
      const Eigen::Matrix4d pose = robot.fk(q);
      Eigen::VectorXd seed = q;
      const double magnitude = std::pow(10.0, uniform(rng, 0.0, 308.0));
      seed[static_cast<Eigen::Index>(k % 6)] = (k % 2 ? -1.0 : 1.0) * magnitude;
      if (k % 7 == 0) seed = Eigen::VectorXd::Constant(6, magnitude);
      try {
        const PoseError e = pose_error(robot.fk(robot.ik(pose, seed)), pose);
        worst = std::max({worst, e.position, e.rotation});
      } catch (const UnreachableError&) {
        // a huge seed on a limited joint: no shift reaches it, the nearest solution is taken
        ADD_FAILURE() << robot.name() << " seed " << seed.transpose();
      }
    }
    EXPECT_LE(worst, 1e-9) << robot.name();
  }
  const Robot ur3 = Robot::ur3();
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, -1.2, 1.1, -0.7, 1.4, 0.2).finished();
  for (const double q6 : {1e15, 1e17, 1e300}) {
    Eigen::VectorXd seed = q;
    seed[5] = q6;
    const Eigen::VectorXd s = ur3.ik(ur3.fk(q), seed);
    EXPECT_LE(pose_error(ur3.fk(s), ur3.fk(q)).rotation, 1e-12) << q6;
    EXPECT_NEAR(std::remainder(s[5] - q[5], 2 * M_PI), 0.0, 1e-12) << q6;
  }
}

}  // namespace
}  // namespace timejerk
