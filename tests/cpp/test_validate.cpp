#include "test_support.hpp"

#include "timejerk/common/validate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

using timejerk::testing::message_of;

TEST(Validate, FiniteNamesTheEntry) {
  Eigen::VectorXd x(3);
  x << 1.0, std::numeric_limits<double>::quiet_NaN(), 2.0;
  EXPECT_EQ(message_of([&] { timejerk::require_finite(x, "q"); }), "q[1] must be finite, got nan");
}

TEST(Validate, PositiveRejectsZeroAndNegative) {
  Eigen::VectorXd x(2);
  x << 1.0, -1.0;
  EXPECT_EQ(message_of([&] { timejerk::require_positive(x, "vmax"); }),
            "vmax[1] must be finite and > 0, got -1");
  EXPECT_THROW(timejerk::require_positive(0.0, "amax"), std::invalid_argument);
  EXPECT_NO_THROW(timejerk::require_positive(1e-300, "amax"));
}

TEST(Validate, NonnegativeAcceptsZeroOnly) {
  EXPECT_NO_THROW(timejerk::require_nonnegative(0.0, "a"));
  EXPECT_EQ(message_of([] { timejerk::require_nonnegative(-0.25, "a"); }),
            "a must be >= 0, got -0.25");
  EXPECT_EQ(message_of([] { timejerk::require_nonnegative(std::nan(""), "b"); }),
            "b must be finite, got nan");
  EXPECT_EQ(message_of([] {
              timejerk::require_nonnegative(std::numeric_limits<double>::infinity(), "b");
            }),
            "b must be finite, got inf");
}

TEST(Validate, BroadcastRepeatsScalarsAndChecksSize) {
  Eigen::VectorXd one(1);
  one << 2.5;
  const Eigen::VectorXd b = timejerk::broadcast(one, 4, "vmax");
  ASSERT_EQ(b.size(), 4);
  EXPECT_EQ(b.maxCoeff(), 2.5);
  EXPECT_EQ(b.minCoeff(), 2.5);
  Eigen::VectorXd three(3);
  three << 1, 2, 3;
  EXPECT_EQ(message_of([&] { timejerk::broadcast(three, 6, "vmax"); }),
            "vmax must have 6 entries, got 3");
}

}  // namespace
