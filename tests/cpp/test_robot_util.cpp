// kinematics_util: angle wrapping, nearest 2*pi-equivalents (against brute force), pose checks
// and pose distances.
#include "test_robot_support.hpp"

#include "timejerk/kinematics/kinematics_util.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace timejerk {
namespace {

using testing::uniform;

TEST(KinematicsUtil, WrapAngleMapsIntoHalfOpenRange) {
  EXPECT_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_EQ(wrap_angle(-M_PI), M_PI);
  EXPECT_EQ(wrap_angle(0.5), 0.5);
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-15);
  std::mt19937_64 rng(1);
  for (int k = 0; k < 10000; ++k) {
    const double a = uniform(rng, -100.0, 100.0);
    const double w = wrap_angle(a);
    EXPECT_TRUE(w > -M_PI && w <= M_PI) << a;
    EXPECT_NEAR(std::remainder(w - a, 2 * M_PI), 0.0, 1e-12);
  }
  EXPECT_TRUE(std::isnan(wrap_angle(std::nan(""))));
}

TEST(KinematicsUtil, NearestEquivalentMatchesBruteForce) {
  std::mt19937_64 rng(2);
  for (int k = 0; k < 10000; ++k) {
    const double angle = uniform(rng, -M_PI, M_PI), reference = uniform(rng, -15.0, 15.0);
    double lower = uniform(rng, -12.0, 6.0), upper = lower + uniform(rng, 0.0, 14.0);
    if (k % 7 == 0) lower = -std::numeric_limits<double>::infinity();
    if (k % 11 == 0) upper = std::numeric_limits<double>::infinity();
    double best = NAN;
    for (int shift = -5; shift <= 5; ++shift) {
      const double v = angle + 2 * M_PI * shift;
      if (v < lower || v > upper) continue;
      if (std::isnan(best) || std::abs(v - reference) < std::abs(best - reference)) best = v;
    }
    const std::optional<double> got = nearest_equivalent(angle, reference, lower, upper);
    if (std::isnan(best)) {
      // Only an empty range (narrower than 2 pi and missing every equivalent) has no answer.
      EXPECT_FALSE(got.has_value()) << angle << " in [" << lower << ", " << upper << "]";
    } else {
      ASSERT_TRUE(got.has_value());
      EXPECT_NEAR(*got, best, 1e-12);
    }
  }
  EXPECT_NEAR(nearest_equivalent(0.1, 13.0), 0.1 + 4 * M_PI, 1e-12);
  EXPECT_EQ(nearest_equivalent(0.0, M_PI), 0.0);  // a tie (0 or 2 pi) goes to the smaller value
  EXPECT_NEAR(*nearest_equivalent(-M_PI, M_PI, -M_PI, M_PI), M_PI, 0.0);
  // A joint at its 2 pi limit: 1e-15 + 2 pi rounds to one ulp above 2 pi, inside the slack; the
  // result is clamped onto the limit, so a strict limit check passes.
  EXPECT_EQ(*nearest_equivalent(1e-15, 7.0, -2 * M_PI, 2 * M_PI), 2 * M_PI);
  EXPECT_EQ(*nearest_equivalent(-1e-15, -7.0, -2 * M_PI, 2 * M_PI), -2 * M_PI);
}

TEST(KinematicsUtil, NearestWithinLimitsKeepsPrismaticJoints) {
  Eigen::MatrixX2d limits(2, 2);
  limits << -2 * M_PI, 2 * M_PI, 0.0, 0.5;
  const std::vector<JointType> types = {JointType::revolute, JointType::prismatic};
  const auto q = nearest_within_limits(Eigen::Vector2d(-0.1, 0.3), Eigen::Vector2d(6.0, 2.0),
                                       types, limits);
  ASSERT_TRUE(q.has_value());
  EXPECT_NEAR((*q)[0], -0.1 + 2 * M_PI, 1e-15);
  // 0.1 + 2 pi would be nearer to 6.2 but exceeds the limit 2 pi.
  EXPECT_EQ((*nearest_within_limits(Eigen::Vector2d(0.1, 0.3), Eigen::Vector2d(6.2, 0.0), types,
                                    limits))[0], 0.1);
  EXPECT_EQ((*q)[1], 0.3);
  EXPECT_FALSE(nearest_within_limits(Eigen::Vector2d(0.1, 0.6), Eigen::Vector2d::Zero(), types,
                                     limits));
}

TEST(KinematicsUtil, PoseErrorAndPoseChecks) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity(), b = Eigen::Matrix4d::Identity();
  b.topLeftCorner<3, 3>() = Eigen::AngleAxisd(1e-9, Eigen::Vector3d(1, 2, 3).normalized())
                                .toRotationMatrix();
  b.topRightCorner<3, 1>() << 3e-10, 4e-10, 0;
  const PoseError e = pose_error(a, b);
  EXPECT_NEAR(e.position, 5e-10, 1e-24);
  EXPECT_NEAR(e.rotation, 1e-9, 1e-22);  // accurate for tiny angles, unlike acos of the trace
  b.topLeftCorner<3, 3>() = Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(pose_error(a, b).rotation, 3.0, 1e-14);

  EXPECT_NO_THROW(require_pose(b, "pose"));
  b(3, 0) = 0.5;
  EXPECT_THROW(require_pose(b, "pose"), std::invalid_argument);
  a(0, 0) = -1.0;  // a reflection is not a rotation
  EXPECT_THROW(require_pose(a, "pose"), std::invalid_argument);
}

}  // namespace
}  // namespace timejerk
