// URDF robots: a handcrafted chain (fixed, revolute, prismatic and continuous joints, a side
// branch) against hand-computed FK, its limits and Jacobian, and the documented parse errors.
#include "test_robot_support.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/kinematics/robot.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <complex>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace timejerk {
namespace {

using testing::message_of;

// world -mount(fixed)-> base -turn(revolute about z, axis given as 0 0 2)-> arm
// -slide(prismatic along x of a frame turned 0.3 rad)-> carriage -flange(fixed)-> wrist
// -spin(continuous about -z)-> tip -tool(fixed)-> tool; plus a side branch off base.
const char* const slider_urdf = R"(<?xml version="1.0"?>
<robot name="slider">
  <link name="world"/><link name="base"/><link name="arm"/><link name="carriage"/>
  <link name="wrist"/><link name="tip"/><link name="tool"/><link name="side"/>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/>
    <origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/>
  </joint>
  <joint name="turn" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 0 2"/>
    <limit lower="-2" upper="2.5" effort="10" velocity="1.5"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="arm"/><child link="carriage"/>
    <origin xyz="0.3 0 0" rpy="0 0 0.3"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.4" effort="10" velocity="0.25"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="carriage"/><child link="wrist"/><origin xyz="0 0 0.05"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="wrist"/><child link="tip"/>
    <origin xyz="0.02 0 0"/><axis xyz="0 0 -1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="tip"/><child link="tool"/><origin xyz="0.01 0 0"/>
  </joint>
  <joint name="side_joint" type="floating">
    <parent link="base"/><child link="side"/>
  </joint>
</robot>)";

// By hand: every rotation is about z, so the xy position is a sum of turned complex offsets.
Eigen::Matrix4d slider_fk(double turn, double slide, double spin) {
  using C = std::complex<double>;
  const auto e = [](double a) { return std::polar(1.0, a); };
  const C xy = e(M_PI / 2) * (0.1 + e(turn) * (0.3 + e(0.3) * (slide + 0.02 + e(-spin) * 0.01)));
  const double yaw = M_PI / 2 + turn + 0.3 - spin;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<2, 2>() << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
  T.topRightCorner<3, 1>() << xy.real(), xy.imag(), 0.55;
  return T;
}

TEST(Urdf, HandcraftedChainMatchesHandComputedFk) {
  const Robot robot = Robot::from_urdf(slider_urdf, "world", "tool");
  EXPECT_EQ(robot.name(), "slider");
  ASSERT_EQ(robot.dof(), 3);
  EXPECT_EQ(robot.joint_names(), (std::vector<std::string>{"turn", "slide", "spin"}));
  EXPECT_EQ(robot.joint_types(), (std::vector<JointType>{JointType::revolute,
                                                         JointType::prismatic,
                                                         JointType::continuous}));
  std::mt19937_64 rng(17);
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd q = testing::random_q(rng, 3, -3.0, 3.0);
    worst = std::max(worst, (robot.fk(q) - slider_fk(q[0], q[1], q[2])).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-14);
}

TEST(Urdf, LimitsComeFromTheUrdf) {
  const Robot robot = Robot::from_urdf(slider_urdf, "world", "tool");
  const Eigen::MatrixX2d pos = robot.position_limits();
  EXPECT_EQ(pos(0, 0), -2.0);
  EXPECT_EQ(pos(0, 1), 2.5);
  EXPECT_EQ(pos(1, 0), 0.0);
  EXPECT_EQ(pos(1, 1), 0.4);
  EXPECT_TRUE(std::isinf(pos(2, 0)) && pos(2, 0) < 0 && std::isinf(pos(2, 1)));
  const Eigen::VectorXd vel = robot.velocity_limits();
  EXPECT_EQ(vel[0], 1.5);
  EXPECT_EQ(vel[1], 0.25);
  EXPECT_TRUE(std::isinf(vel[2]));  // continuous without <limit>: unlimited

  const Robot ur10 = Robot::from_urdf(testing::ur10_urdf_path(), "base_link", "tool0");
  EXPECT_EQ(ur10.joint_names(), Robot::ur10().joint_names());
  EXPECT_LE((ur10.position_limits() - Robot::ur10().position_limits()).cwiseAbs().maxCoeff(),
            0.0);
  EXPECT_LE((ur10.velocity_limits() - Robot::ur10().velocity_limits()).cwiseAbs().maxCoeff(),
            1e-15);
}

TEST(Urdf, JacobianMatchesFiniteDifferencesWithAPrismaticJoint) {
  const Robot robot = Robot::from_urdf(slider_urdf, "world", "tool");
  std::mt19937_64 rng(4);
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q = testing::random_q(rng, 3, -2.0, 2.0);
    const Eigen::MatrixXd J = robot.jacobian(q);
    ASSERT_EQ(J.rows(), 6);
    ASSERT_EQ(J.cols(), 3);
    EXPECT_LE((J - testing::numeric_jacobian(robot, q)).cwiseAbs().maxCoeff(), 1e-6);
  }
  // The slide moves the tool without turning it; its direction is the turned x axis.
  const Eigen::MatrixXd J = robot.jacobian(Eigen::Vector3d(0.2, 0.1, 0.4));
  EXPECT_LE((J.block<3, 1>(3, 1).norm()), 1e-15);
  EXPECT_NEAR(J(0, 1), -std::sin(0.2 + 0.3), 1e-15);
  EXPECT_NEAR(J(1, 1), std::cos(0.2 + 0.3), 1e-15);
  EXPECT_GT(robot.manipulability(Eigen::Vector3d(0.2, 0.1, 0.4)), 0.0);
}

TEST(Urdf, NumericIkRespectsLimitsAndSeeds) {
  // A 3-DoF chain can only reach its own poses; those it must find, within the limits.
  const Robot robot = Robot::from_urdf(slider_urdf, "world", "tool");
  std::mt19937_64 rng(21);
  for (int k = 0; k < 100; ++k) {
    Eigen::Vector3d q(testing::uniform(rng, -1.9, 2.4), testing::uniform(rng, 0.01, 0.39),
                      testing::uniform(rng, -9.0, 9.0));
    const Eigen::Vector3d seed = q + Eigen::Vector3d(0.05, 0.02, 0.05);
    const Eigen::VectorXd sol = robot.ik(robot.fk(q), seed);
    EXPECT_LE((sol - q).cwiseAbs().maxCoeff(), 1e-8);  // continuous joint: no wrap to [-pi, pi]
  }
  EXPECT_NE(message_of<std::invalid_argument>([&] { robot.ik(robot.fk(Eigen::Vector3d::Zero())); })
                .find("seed is required: robot 'slider'"),
            std::string::npos);
}

std::string parse_error(const std::string& xml, const std::string& base = "a",
                        const std::string& tip = "b") {
  return message_of<std::invalid_argument>([&] { Robot::from_urdf(xml, base, tip); });
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string header = R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/>)";

TEST(Urdf, MalformedInputGivesValueErrorsWithoutStderrOutput) {
  ::testing::internal::CaptureStderr();
  const std::string xml_error = parse_error("<robot name='x'><link name='a'>");
  const std::string not_urdf = parse_error("<html></html>");
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(contains(xml_error, "source is not a valid URDF: ")) << xml_error;
  EXPECT_GT(xml_error.size(), std::string("source is not a valid URDF: ").size());
  EXPECT_TRUE(contains(not_urdf, "source is not a valid URDF")) << not_urdf;
  EXPECT_EQ(printed, "");

  EXPECT_EQ(parse_error(""),
            "source must be a URDF file path or URDF XML text, got an empty string");
  EXPECT_EQ(parse_error("/no/such/file.urdf"),
            "source: cannot read URDF file '/no/such/file.urdf'");
}

TEST(Urdf, LoopsAndSecondParentsAreRejected) {
  const std::string loop = header + R"(
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
    <joint name="ca" type="fixed"><parent link="c"/><child link="a"/></joint></robot>)";
  const std::string two_parents = header + R"(
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="cb" type="fixed"><parent link="c"/><child link="b"/></joint></robot>)";
  EXPECT_TRUE(contains(parse_error(loop), "source is not a valid URDF")) << parse_error(loop);
  EXPECT_TRUE(contains(parse_error(two_parents), "source is not a valid URDF"))
      << parse_error(two_parents);
}

TEST(Urdf, LinkNamesAndChainShapeAreChecked) {
  const std::string chain = header + R"(
    <joint name="ab" type="revolute"><parent link="a"/><child link="b"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint></robot>)";
  EXPECT_EQ(parse_error(chain, "nope", "b"), "base: no link named 'nope' in URDF robot 'r'");
  EXPECT_EQ(parse_error(chain, "a", "nope"), "tip: no link named 'nope' in URDF robot 'r'");
  EXPECT_EQ(parse_error(chain, "b", "a"),
            "tip: link 'a' is not below base link 'b' in URDF robot 'r'");
  EXPECT_EQ(parse_error(chain, "a", "a"), "tip must differ from base, both are 'a'");
  EXPECT_EQ(parse_error(chain, "b", "c"),
            "tip: no movable joint between base link 'b' and tip link 'c'");
  EXPECT_EQ(Robot::from_urdf(chain, "a", "c").dof(), 1);
}

// A two-link robot (a, b) with one joint between them, or three links when `joint` uses c.
std::string joint_error(const std::string& joint) {
  const bool uses_c = joint.find("\"c\"") != std::string::npos;
  return parse_error(std::string(R"(<robot name="r"><link name="a"/><link name="b"/>)") +
                     (uses_c ? R"(<link name="c"/>)" : "") + joint + "</robot>");
}

TEST(Urdf, UnsupportedJointsAreRejectedByName) {
  const std::string ab = R"(<parent link="a"/><child link="b"/>)";
  const std::string limit = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)";
  const std::string supported = " (supported: revolute, continuous, prismatic, fixed)";
  EXPECT_EQ(joint_error(R"(<joint name="f" type="floating">)" + ab + "</joint>"),
            "source: joint 'f' has unsupported type floating" + supported);
  EXPECT_EQ(joint_error(R"(<joint name="p" type="planar">)" + ab + limit + "</joint>"),
            "source: joint 'p' has unsupported type planar" + supported);
  EXPECT_EQ(joint_error(R"(<joint name="j" type="continuous"><parent link="a"/>
      <child link="c"/></joint><joint name="m" type="continuous"><parent link="c"/>
      <child link="b"/><mimic joint="j"/></joint>)"),
            "source: joint 'm' mimics joint 'j'; mimic joints are not supported");
  EXPECT_EQ(joint_error(R"(<joint name="z" type="continuous">)" + ab +
                        R"(<axis xyz="0 0 0"/></joint>)"),
            "source: joint 'z' has axis (0, 0, 0), which is not a direction");
  EXPECT_EQ(joint_error(R"(<joint name="l" type="revolute">)" + ab +
                        R"(<limit lower="1" upper="-1" effort="1" velocity="1"/></joint>)"),
            "source: joint 'l' has lower limit 1 above its upper limit -1");
  EXPECT_EQ(joint_error(R"(<joint name="v" type="revolute">)" + ab +
                        R"(<limit lower="-1" upper="1" effort="1" velocity="-2"/></joint>)"),
            "source: joint 'v' has velocity limit -2; it must be > 0 (or 0 for unlimited)");
  // urdfdom itself requires <limit> on revolute joints.
  EXPECT_TRUE(contains(joint_error(R"(<joint name="r" type="revolute">)" + ab + "</joint>"),
                       "source is not a valid URDF"));
}

// Hostile sources: TinyXML recursed once per level and crashed (SIGSEGV) at ~40,000 levels; a
// FIFO blocked forever and /dev/zero was read until memory ran out.
TEST(Urdf, DeepNestingFifosAndDevicesAreValueErrors) {
  std::string deep = "<robot name=\"x\">";
  for (int i = 0; i < 50000; ++i) deep += "<a>";
  for (int i = 0; i < 50000; ++i) deep += "</a>";
  deep += "</robot>";
  EXPECT_EQ(message_of([&] { Robot::from_urdf(deep, "a", "b"); }),
            "source: the URDF text nests elements more than 200 deep");
  // Comments, CDATA and quoted '>' do not count; 199 real levels parse (as malformed URDF).
  std::string ok = "<robot name=\"x\"><!-- <a><a> --><![CDATA[<a><a>]]><link name=\"a>\"/>";
  for (int i = 0; i < 198; ++i) ok += "<a>";
  for (int i = 0; i < 198; ++i) ok += "</a>";
  ok += "</robot>";
  EXPECT_EQ(message_of([&] { Robot::from_urdf(ok, "a>", "b"); }).find("nests"),
            std::string::npos);
  const std::string file = ::testing::TempDir() + "timejerk_deep.urdf";
  {
    std::ofstream out(file);
    out << deep;
  }
  EXPECT_EQ(message_of([&] { Robot::from_urdf(file, "a", "b"); }),
            "source: URDF file '" + file + "' nests elements more than 200 deep");
  std::remove(file.c_str());
  const std::string fifo = ::testing::TempDir() + "timejerk_fifo.urdf";
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(message_of([&] { Robot::from_urdf(fifo, "a", "b"); }),
            "source: URDF file '" + fifo + "' is not a regular file");
  std::remove(fifo.c_str());
  EXPECT_EQ(message_of([] { Robot::from_urdf("/dev/zero", "a", "b"); }),
            "source: URDF file '/dev/zero' is not a regular file");
}

}  // namespace
}  // namespace timejerk
