// Internal: the published mass properties and joint torque limits of the built-in UR arms.
#pragma once

#include "timejerk/kinematics/chain_model.hpp"
#include "timejerk/kinematics/ur_kinematics.hpp"

#include <string>
#include <vector>

namespace timejerk {

/// The six segments of built-in arm `model` ("ur3" ... "ur16e"): segment i maps link frame
/// i-1 to link frame i, L_i = L_{i-1} Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i) Rz(q_i) (L_0 = DH
/// frame 0, the base; L_6 = DH frame 6, the flange); these are the link frames of ROS 2
/// ur_description (shoulder_link ... wrist_3_link), in which its inertials are given.
std::vector<ChainSegment> ur_segments(const std::string& model, const UrParameters& dh);

/// The joint torque limits [N m] of `model` (ur_description's joint_limits.yaml max_effort).
Vector6d ur_effort_limits(const std::string& model);

}  // namespace timejerk
