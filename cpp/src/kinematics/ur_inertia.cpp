// Mass properties and torque limits of the built-in UR arms. Source: Universal Robots'
// Universal_Robots_ROS2_Description (github.com/UniversalRobots/Universal_Robots_ROS2_Description,
// commit 2221ec0f, 2024-10-14), config/<model>/physical_parameters.yaml (inertia_parameters:
// <link>_mass, center_of_mass.<link>_cog, rotation.<link>, tensor.<link>) and
// config/<model>/joint_limits.yaml (max_effort). The centres of mass follow UR's "DH parameters
// for calculations of kinematics and dynamics" article, moved into ur_description's link frames;
// the UR3/UR5/UR3e/UR5e tensors are ur_description's cylinder approximations (UR publishes no
// tensors for them), the UR10/UR10e/UR16e ones UR's own. The base link's mass does not act on
// the joints and is left out. See third_party/README.md.
#include "ur_inertia.hpp"

#include "timejerk/common/errors.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cmath>

namespace timejerk {
namespace {

// mass [kg], centre of mass [m], rpy of the tensor's frame [rad], tensor about the centre of
// mass (ixx, iyy, izz, ixy, ixz, iyz) [kg m^2].
struct Link {
  double mass;
  std::array<double, 3> com, rpy;
  std::array<double, 6> tensor;
};
struct Model {
  const char* name;
  std::array<double, 6> effort;
  std::array<Link, 6> links;
};

constexpr double h = 1.570796326794897;  // pi / 2 as written in the YAML files

const std::array<Model, 7> kModels{{
    {"ur3", {56.0, 56.0, 28.0, 12.0, 12.0, 12.0},
     {{{2.0, {0.0, 0.0, -0.02}, {0, 0, 0}, {0.008093166666666665, 0.008093166666666665, 0.005625, 0, 0, 0}},
       {3.42, {-0.11365, 0.0, 0.1157}, {0, h, 0}, {0.021728491912499998, 0.021728491912499998, 0.00961875, 0, 0, 0}},
       {1.26, {-0.16325, 0.0, 0.0238}, {0, h, 0}, {0.0065468090625, 0.0065468090625, 0.00354375, 0, 0, 0}},
       {0.8, {0.0, -0.01, 0.0}, {0, 0, 0}, {0.0016106414999999998, 0.0016106414999999998, 0.00225, 0, 0, 0}},
       {0.8, {0.0, 0.01, 0.0}, {0, 0, 0}, {0.0015721739999999998, 0.0015721739999999998, 0.00225, 0, 0, 0}},
       {0.35, {0.0, 0.0, -0.02}, {0, 0, 0}, {0.00013626666666666665, 0.00013626666666666665, 0.0001792, 0, 0, 0}}}}},
    {"ur5", {150.0, 150.0, 150.0, 28.0, 28.0, 28.0},
     {{{3.7, {0.0, -0.00193, -0.02561}, {0, 0, 0}, {0.014972358333333331, 0.014972358333333331, 0.01040625, 0, 0, 0}},
       {8.393, {-0.2125, 0.0, 0.11336}, {0, h, 0}, {0.13388583541666665, 0.13388583541666665, 0.0151074, 0, 0, 0}},
       {2.33, {-0.24225, 0.0, 0.0265}, {0, h, 0}, {0.031216803515624995, 0.031216803515624995, 0.004095, 0, 0, 0}},
       {1.219, {0.0, -0.01634, -0.0018}, {0, 0, 0}, {0.002013889583333333, 0.002013889583333333, 0.0021942, 0, 0, 0}},
       {1.219, {0.0, 0.01634, -0.0018}, {0, 0, 0}, {0.0018310395833333333, 0.0018310395833333333, 0.0021942, 0, 0, 0}},
       {0.1879, {0.0, 0.0, -0.001159}, {0, 0, 0}, {8.062475833333332e-05, 8.062475833333332e-05, 0.0001321171875, 0, 0, 0}}}}},
    {"ur10", {330.0, 330.0, 150.0, 56.0, 56.0, 56.0},
     {{{7.1, {0.021, -0.027, 0.0}, {h, 0, 0}, {0.03408, 0.03529, 0.02156, 2e-05, -0.00425, 8e-05}},
       {12.7, {-0.232, 0.0, 0.158}, {0, 0, 0}, {0.02814, 0.77068, 0.76943, 5e-05, -0.01561, 2e-05}},
       {4.27, {-0.3323, 0.0, 0.068}, {0, 0, 0}, {0.01014, 0.30928, 0.30646, 8e-05, 0.00916, 0.0}},
       {2.0, {0.0, -0.018, 0.007}, {h, 0, 0}, {0.00296, 0.00222, 0.00258, -1e-05, 0.0, -0.00024}},
       {2.0, {0.0, 0.018, -0.007}, {-h, 0, 0}, {0.00296, 0.00222, 0.00258, -1e-05, 0.0, -0.00024}},
       {0.365, {0.0, 0, -0.026}, {0, 0, 0}, {0.0004, 0.00041, 0.00034, 0.0, 0.0, 0.0}}}}},
    {"ur3e", {54.0, 54.0, 28.0, 9.0, 9.0, 9.0},
     {{{1.98, {0.0, 0.0, -0.02}, {0, 0, 0}, {0.008093166666666665, 0.008093166666666665, 0.005625, 0, 0, 0}},
       {3.4445, {-0.11355, 0.0, 0.1157}, {0, h, 0}, {0.021728491912499998, 0.021728491912499998, 0.00961875, 0, 0, 0}},
       {1.437, {-0.1632, 0.0, 0.0238}, {0, h, 0}, {0.006544570199999999, 0.006544570199999999, 0.00354375, 0, 0, 0}},
       {0.871, {0.0, -0.01, 0.0}, {0, 0, 0}, {0.0020849999999999996, 0.0020849999999999996, 0.00225, 0, 0, 0}},
       {0.805, {0.0, 0.01, 0.0}, {0, 0, 0}, {0.0020849999999999996, 0.0020849999999999996, 0.00225, 0, 0, 0}},
       {0.261, {0.0, 0.0, -0.02}, {0, 0, 0}, {0.00013626666666666665, 0.00013626666666666665, 0.0001792, 0, 0, 0}}}}},
    {"ur5e", {150.0, 150.0, 150.0, 28.0, 28.0, 28.0},
     {{{3.761, {0.0, -0.00193, -0.02561}, {0, 0, 0}, {0.010267499999999999, 0.010267499999999999, 0.00666, 0, 0, 0}},
       {8.058, {-0.2125, 0.0, 0.11336}, {0, h, 0}, {0.13388583541666665, 0.13388583541666665, 0.0151074, 0, 0, 0}},
       {2.846, {-0.2422, 0.0, 0.0265}, {0, h, 0}, {0.03120936758333333, 0.03120936758333333, 0.004095, 0, 0, 0}},
       {1.37, {0.0, -0.01634, -0.0018}, {0, 0, 0}, {0.0025599, 0.0025599, 0.0021942, 0, 0, 0}},
       {1.3, {0.0, 0.01634, -0.0018}, {0, 0, 0}, {0.0025599, 0.0025599, 0.0021942, 0, 0, 0}},
       {0.365, {0.0, 0.0, -0.001159}, {0, 0, 0}, {9.890414008333333e-05, 9.890414008333333e-05, 0.0001321171875, 0, 0, 0}}}}},
    {"ur10e", {330.0, 330.0, 150.0, 54.0, 54.0, 54.0},
     {{{7.369, {0.021, -0.027, 0.0}, {h, 0, 0}, {0.03408, 0.03529, 0.02156, 2e-05, -0.00425, 8e-05}},
       {13.051, {-0.2327, 0.0, 0.158}, {0, 0, 0}, {0.02814, 0.77068, 0.76943, 5e-05, -0.01561, 2e-05}},
       {3.989, {-0.33155, 0.0, 0.068}, {0, 0, 0}, {0.01014, 0.30928, 0.30646, 8e-05, 0.00916, 0.0}},
       {2.1, {0.0, -0.018, 0.007}, {h, 0, 0}, {0.00296, 0.00222, 0.00258, -1e-05, 0.0, -0.00024}},
       {1.98, {0.0, 0.018, -0.007}, {-h, 0, 0}, {0.00296, 0.00222, 0.00258, -1e-05, 0.0, -0.00024}},
       {0.615, {0.0, 0.0, -0.026}, {0, 0, 0}, {0.0004, 0.00041, 0.00034, 0.0, 0.0, 0.0}}}}},
    {"ur16e", {330.0, 330.0, 150.0, 54.0, 54.0, 54.0},
     {{{7.369, {0.0, -0.03, -0.016}, {h, 0, 0}, {0.03351, 0.03374, 0.021, 2e-05, -1e-05, 0.00374}},
       {10.45, {-0.1764, 0.0, 0.16}, {0, 0, 0}, {0.02796, 0.47558, 0.47635, -0.0001, -0.0072, 3e-05}},
       {4.321, {-0.166, 0.0, 0.065}, {0, 0, 0}, {0.01091, 0.1206, 0.11714, 6e-05, 0.01012, 1e-05}},
       {2.18, {0.0, -0.011, -0.009}, {h, 0, 0}, {0.00609, 0.00245, 0.00579, -1e-05, 0.0, 0.00083}},
       {2.033, {0.0, 0.012, -0.018}, {-h, 0, 0}, {0.00389, 0.00219, 0.00363, -1e-05, 0.0, -0.00045}},
       {0.907, {0.0, 0.0, -0.044}, {0, 0, 0}, {0.00117, 0.00118, 0.00084, 0.0, 0.0, 0.0}}}}},
}};

const Model& find(const std::string& name) {
  for (const Model& m : kModels)
    if (name == m.name) return m;
  argument_message("name", "no published mass properties for UR model '", name, "'");
}

Eigen::Matrix3d rpy(const std::array<double, 3>& a) {  // URDF: Rz(yaw) Ry(pitch) Rx(roll)
  return (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

std::vector<ChainSegment> ur_segments(const std::string& model, const UrParameters& dh) {
  const Model& m = find(model);
  const std::array<double, 6> a{0.0, dh.a2, dh.a3, 0.0, 0.0, 0.0};
  const std::array<double, 6> d{dh.d1, 0.0, 0.0, dh.d4, dh.d5, dh.d6};
  const std::array<double, 6> alpha{M_PI / 2, 0.0, 0.0, M_PI / 2, -M_PI / 2, 0.0};
  static const std::array<const char*, 6> names{"shoulder_pan_joint", "shoulder_lift_joint",
                                                "elbow_joint",        "wrist_1_joint",
                                                "wrist_2_joint",      "wrist_3_joint"};
  std::vector<ChainSegment> out(6);
  for (int i = 0; i < 6; ++i) {
    ChainSegment& s = out[static_cast<std::size_t>(i)];
    s.joint_name = names[static_cast<std::size_t>(i)];
    Eigen::Affine3d origin = Eigen::Affine3d::Identity();
    if (i > 0)
      origin = Eigen::Translation3d(a[i - 1], 0.0, 0.0) *
               Eigen::AngleAxisd(alpha[i - 1], Eigen::Vector3d::UnitX());
    origin = origin * Eigen::Translation3d(0.0, 0.0, d[i]);
    s.origin = origin.matrix();
    s.axis = Eigen::Vector3d::UnitZ();
    const Link& l = m.links[static_cast<std::size_t>(i)];
    Inertial body;
    body.mass = l.mass;
    const auto& t = l.tensor;
    body.inertia << t[0], t[3], t[4], t[3], t[1], t[5], t[4], t[5], t[2];
    Eigen::Matrix4d frame = Eigen::Matrix4d::Identity();
    frame.topLeftCorner<3, 3>() = rpy(l.rpy);
    frame.topRightCorner<3, 1>() << l.com[0], l.com[1], l.com[2];
    s.inertial = body.transformed(frame);
  }
  return out;
}

Vector6d ur_effort_limits(const std::string& model) {
  const Model& m = find(model);
  return Eigen::Map<const Vector6d>(m.effort.data());
}

}  // namespace timejerk
