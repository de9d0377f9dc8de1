// Line, Arc and Path: closed-form geometry, orientation slerp, validation and continuity
// messages. (Random arcs, numeric arc length and finite differences are in test_path.py.)
#include "test_support.hpp"

#include "timejerk/path/path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using timejerk::Arc;
using timejerk::Line;
using timejerk::Path;

constexpr double kPi = 3.141592653589793238462643383279502884;

using timejerk::testing::message_of;

Quaterniond about_z(double angle) {
  return Quaterniond(Eigen::AngleAxisd(angle, Vector3d::UnitZ()));
}

TEST(Line, GeometryAndSlerp) {
  const Line line(Vector3d(1, 2, 3), Vector3d(4, 6, 3), about_z(0.0), about_z(1.0));
  EXPECT_DOUBLE_EQ(line.length(), 5.0);
  EXPECT_TRUE(line.position(2.5).isApprox(Vector3d(2.5, 4, 3), 1e-15));
  EXPECT_TRUE(line.tangent(1.0).isApprox(Vector3d(0.6, 0.8, 0), 1e-15));
  EXPECT_EQ(line.position(-1.0), line.start());  // clamped
  EXPECT_EQ(line.position(7.0), line.end());
  EXPECT_NEAR(timejerk::rotation_angle(line.orientation(2.0), about_z(0.4)), 0.0, 1e-15);
  EXPECT_EQ(line.orientation(5.0).coeffs(), about_z(1.0).coeffs());
  EXPECT_EQ(line.orientation(0.0).coeffs(), about_z(0.0).coeffs());
}

TEST(Line, OrientationDefaultsToConstantAndIsNormalised) {
  const Line line(Vector3d::Zero(), Vector3d::UnitX(), Quaterniond(2, 0, 0, 0));
  EXPECT_EQ(line.start_orientation().coeffs(), Quaterniond::Identity().coeffs());
  EXPECT_EQ(line.end_orientation().coeffs(), Quaterniond::Identity().coeffs());
}

// Components whose squares overflow (1e300) or underflow (1e-300) still give the unit quaternion
// or axis (the norm was inf or 0: orientation (0, 0, 0, 0) or "norm 0"); coordinates beyond 1e6 m
// are named instead of overflowing into an infinite length or a "collinear (sine nan)".
TEST(Line, HugeAndTinyQuaternionsNormaliseAndHugeCoordinatesAreNamed) {
  for (const double scale : {1e300, 1e200, 1e154, 1e-300, 1e-320}) {
    const Line line(Vector3d::Zero(), Vector3d::UnitX(), Quaterniond(scale, scale, scale, scale));
    EXPECT_NEAR((line.start_orientation().coeffs() - Eigen::Vector4d::Constant(0.5)).norm(), 0.0,
                1e-15) << scale;
    const Line down(Vector3d::Zero(), Vector3d::UnitX(), Quaterniond(0, scale, 0, 0));  // (x,y,z,w)
    EXPECT_EQ(down.start_orientation().coeffs(), Eigen::Vector4d(1, 0, 0, 0)) << scale;
  }
  EXPECT_EQ(message_of([] { Line(Vector3d::Zero(), Vector3d(1e300, 0, 0)); }),
            "Line: end must have coordinates within +-1e+06 m, got (1e+300, 0, 0)");
  EXPECT_EQ(message_of([] {
              Arc(Vector3d(1e200, 0, 0), Vector3d(0, 1e200, 0), Vector3d(-1e200, 0, 0),
                  Quaterniond::Identity());
            }),
            "Arc: start must have coordinates within +-1e+06 m, got (1e+200, 0, 0)");
  for (const double scale : {1e300, 1e-300}) {
    const Arc arc = Arc::from_center(Vector3d::Zero(), Vector3d(0, 0, scale), kPi / 2,
                                     Vector3d::UnitX(), Quaterniond::Identity());
    EXPECT_EQ(arc.axis(), Vector3d::UnitZ()) << scale;
  }
}

TEST(Line, SlerpTakesTheShorterArc) {
  // -q is the same orientation as q: the slerp must not swing through a full turn.
  const Quaterniond q1(-about_z(0.5).coeffs());
  const Line line(Vector3d::Zero(), Vector3d::UnitX(), about_z(0.0), q1);
  EXPECT_NEAR(timejerk::rotation_angle(line.orientation(0.5), about_z(0.25)), 0.0, 1e-14);
}

TEST(Line, RejectsDegenerateInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of([&] { Line(Vector3d(0, nan, 0), Vector3d::UnitX()); }),
            "Line: start[1] must be finite, got nan");
  EXPECT_EQ(message_of([] { Line(Vector3d::UnitX(), Vector3d::UnitX()); }),
            "Line: end coincides with start (0 m apart; at least 1e-09 m needed)");
  EXPECT_EQ(message_of([] { Line(Vector3d::Zero(), Vector3d::UnitX(), Quaterniond(0, 0, 0, 0)); }),
            "Line: start_orientation must be a quaternion with non-zero norm, got norm 0");
  EXPECT_EQ(message_of([&] {
              Line(Vector3d::Zero(), Vector3d::UnitX(), Quaterniond::Identity(),
                   Quaterniond(nan, 0, 0, 0));
            }),
            "Line: end_orientation must be a finite quaternion, got (x, y, z, w) = (0, 0, 0, nan)");
}

TEST(Arc, QuarterCircleThroughThreePoints) {
  const double r = 0.5, h = std::sqrt(0.5) * r;
  const Arc arc(Vector3d(1 + r, 0, 2), Vector3d(1 + h, h, 2), Vector3d(1, r, 2));
  EXPECT_TRUE(arc.center().isApprox(Vector3d(1, 0, 2), 1e-15));
  EXPECT_TRUE(arc.axis().isApprox(Vector3d::UnitZ(), 1e-15));
  EXPECT_NEAR(arc.radius(), r, 1e-15);
  EXPECT_NEAR(arc.angle(), kPi / 2, 1e-15);
  EXPECT_NEAR(arc.length(), r * kPi / 2, 1e-15);
  EXPECT_TRUE(arc.position(arc.length() / 2).isApprox(arc.via(), 1e-15));
  EXPECT_TRUE(arc.tangent(0.0).isApprox(Vector3d::UnitY(), 1e-15));
  EXPECT_TRUE(arc.tangent(arc.length()).isApprox(-Vector3d::UnitX(), 1e-15));
  EXPECT_EQ(arc.position(arc.length()), arc.end());
}

TEST(Arc, MajorArcTurnsTheOtherWay) {
  // From (1, 0) clockwise through (0, -1) to (0, 1): 270 deg about -z.
  const Arc arc(Vector3d(1, 0, 0), Vector3d(0, -1, 0), Vector3d(0, 1, 0));
  EXPECT_TRUE(arc.axis().isApprox(-Vector3d::UnitZ(), 1e-15));
  EXPECT_NEAR(arc.angle(), 1.5 * kPi, 1e-14);
  EXPECT_TRUE(arc.position(arc.length() / 3).isApprox(Vector3d(0, -1, 0), 1e-14));
}

TEST(Arc, FromCenterMatchesThreePoints) {
  // 120 deg about a tilted axis; the centre is given off the plane of the circle.
  const Vector3d axis = Vector3d(1, 2, 2) / 3.0, c(0.3, -0.2, 0.5), start(1.0, 0.0, 0.4);
  const Arc a = Arc::from_center(c + 0.7 * axis, 2.0 * axis, 2 * kPi / 3, start);
  const Arc b(a.start(), a.via(), a.end());
  EXPECT_NEAR(a.axis().dot(a.start() - a.center()), 0.0, 1e-15);
  EXPECT_TRUE(a.center().isApprox(b.center(), 1e-14));
  EXPECT_TRUE(a.axis().isApprox(b.axis(), 1e-14));
  EXPECT_NEAR(a.angle(), 2 * kPi / 3, 1e-15);
  EXPECT_NEAR(b.angle(), 2 * kPi / 3, 1e-14);
  EXPECT_NEAR(a.radius(), b.radius(), 1e-14);
  // A negative angle turns the other way: the stored axis flips, the angle stays positive.
  const Arc n = Arc::from_center(c, axis, -kPi / 2, start);
  EXPECT_TRUE(n.axis().isApprox(-axis, 1e-15));
  EXPECT_NEAR(n.angle(), kPi / 2, 1e-15);
}

TEST(Arc, RejectsDegenerateInput) {
  const Vector3d o = Vector3d::Zero(), x = Vector3d::UnitX(), y = Vector3d::UnitY();
  EXPECT_EQ(message_of([&] { Arc(o, 0.5 * x, x); }),
            "Arc: via is collinear with start and end (sine of the angle at via 0 < 1e-09); use a Line");
  EXPECT_EQ(message_of([&] { Arc(o, o, x); }).substr(0, 32), "Arc: via coincides with start (0");
  EXPECT_EQ(message_of([&] { Arc(o, x, x); }).substr(0, 30), "Arc: end coincides with via (0");
  EXPECT_EQ(message_of([&] { Arc(o, x, o); }).substr(0, 32), "Arc: end coincides with start (0");
  EXPECT_EQ(message_of([&] { Arc(o, x, Vector3d(std::nan(""), 0, 0)); }),
            "Arc: end[0] must be finite, got nan");
  EXPECT_EQ(message_of([&] { Arc::from_center(o, o, 1.0, x); }),
            "Arc: axis must be non-zero, got norm 0");
  EXPECT_EQ(message_of([&] { Arc::from_center(o, y, 7.0, x); }),
            "Arc: angle must satisfy 0 < |angle| < 2 pi [rad], got 7");
  EXPECT_EQ(message_of([&] { Arc::from_center(o, y, 0.0, x); }),
            "Arc: angle must satisfy 0 < |angle| < 2 pi [rad], got 0");
  EXPECT_EQ(message_of([&] { Arc::from_center(o, x, 1.0, 2.0 * x); }).substr(0, 32),
            "Arc: start lies on the axis (0 m");
}

// A line along x, a half circle turning back, a line along -x: tangent-continuous.
std::vector<timejerk::Segment> hairpin(const Quaterniond& q) {
  const Line a(Vector3d(0, 0, 0), Vector3d(1, 0, 0), q);
  const Arc b(Vector3d(1, 0, 0), Vector3d(1.5, 0.5, 0), Vector3d(1, 1, 0), q);
  const Line c(Vector3d(1, 1, 0), Vector3d(0, 1, 0), q);
  return {a, b, c};
}

TEST(Path, LengthStartsAndPose) {
  const Path path(hairpin(about_z(0.3)));
  EXPECT_NEAR(path.length(), 2.0 + 0.5 * kPi, 1e-15);
  const auto starts = path.segment_starts();
  ASSERT_EQ(starts.size(), 3u);
  EXPECT_EQ(starts[0], 0.0);
  EXPECT_DOUBLE_EQ(starts[1], 1.0);
  EXPECT_NEAR(starts[2], 1.0 + 0.5 * kPi, 1e-15);
  const Eigen::Matrix4d T = path.pose(1.0 + 0.25 * kPi);  // the apex of the arc
  const Vector3d p = T.topRightCorner<3, 1>();
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  EXPECT_TRUE(p.isApprox(Vector3d(1.5, 0.5, 0), 1e-15));
  EXPECT_TRUE(R.isApprox(about_z(0.3).toRotationMatrix(), 1e-15));
  EXPECT_TRUE(T.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)));
  EXPECT_TRUE(path.tangent(1.0 + 0.25 * kPi).isApprox(Vector3d::UnitY(), 1e-15));
  EXPECT_EQ(path.position(path.length()), Vector3d(0, 1, 0));
  EXPECT_EQ(path.position(0.0), Vector3d(0, 0, 0));
  EXPECT_EQ(path.locate(1.0).first, 1u);  // a junction belongs to the later segment
  EXPECT_EQ(path.position(-1e-10), Vector3d(0, 0, 0));  // rounding is clamped
}

TEST(Path, RejectsArcLengthOutsideThePath) {
  const Path path(hairpin(Quaterniond::Identity()));
  EXPECT_EQ(message_of([&] { path.pose(4.0); }).substr(0, 14), "s must be in [");
  EXPECT_EQ(message_of([&] { path.position(-0.1); }).substr(0, 14), "s must be in [");
  EXPECT_NE(message_of([&] { path.tangent(std::nan("")); }).find("got nan"), std::string::npos);
}

TEST(Path, ContinuityErrorsNameTheJunction) {
  const auto q = Quaterniond::Identity();
  EXPECT_EQ(message_of([] { Path({}); }), "segments must hold at least one Line or Arc, got none");
  // A 90 deg corner.
  EXPECT_EQ(message_of([&] {
              Path({Line(Vector3d(0, 0, 0), Vector3d(1, 0, 0)),
                    Line(Vector3d(1, 0, 0), Vector3d(1, 1, 0))});
            }),
            "between segments 1 and 2: tangent turns 90 deg (at most 1 deg allowed); "
            "insert an arc");
  // A gap after the arc (segment 3 starts 1 mm off).
  auto segments = hairpin(q);
  segments[2] = Line(Vector3d(1.001, 1, 0), Vector3d(0, 1, 0));
  EXPECT_EQ(message_of([&] { Path{segments}; }),
            "between segments 2 and 3: segment 3's start is 0.001 m from the end of the previous "
            "segment (at most 1e-09 m allowed)");
  // An orientation jump of 0.01 rad.
  segments = hairpin(q);
  segments[1] = Arc(Vector3d(1, 0, 0), Vector3d(1.5, 0.5, 0), Vector3d(1, 1, 0), about_z(0.01));
  EXPECT_EQ(message_of([&] { Path{segments}; }),
            "between segments 1 and 2: orientation jumps 0.01 rad (0.573 deg; at most 1e-09 rad "
            "allowed); start the segment with the end orientation of the previous one");
  // Just inside the tolerances: a 0.9 deg kink, a 0.5e-9 m gap, q and -q.
  const double k = 0.9 * kPi / 180;
  EXPECT_NO_THROW(Path({Line(Vector3d(0, 0, 0), Vector3d(1, 0, 0), about_z(0.2)),
                        Line(Vector3d(1, 0.5e-9, 0), Vector3d(1 + std::cos(k), std::sin(k), 0),
                             Quaterniond(-about_z(0.2).coeffs()))}));
}

}  // namespace
