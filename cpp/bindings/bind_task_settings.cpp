// The task domain's keyword settings: one Python keyword (Task(...), Task.from_joint_path,
// Task.replace) onto its TaskSettings field, each read by the one value reader of
// bind_common.hpp (ValueError naming the keyword when malformed). The Task binding itself is
// bind_task.cpp.
#include "bind_common.hpp"
#include "bind_dynamics.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/task/task.hpp"

#include <optional>
#include <string>

namespace timejerk::bindings {

namespace {

constexpr const char* kEndStates[6] = {"start_velocity", "start_acceleration", "start_jerk",
                                       "end_velocity",   "end_acceleration",   "end_jerk"};

// The TaskSettings end-state vector called `name`, or nullptr.
Eigen::VectorXd* end_state_field(TaskSettings& s, const std::string& name) {
  Eigen::VectorXd* fields[6] = {&s.start_velocity, &s.start_acceleration, &s.start_jerk,
                                &s.end_velocity,   &s.end_acceleration,   &s.end_jerk};
  for (int i = 0; i < 6; ++i)
    if (name == kEndStates[i]) return fields[i];
  return nullptr;
}

}  // namespace

// Sets the TaskSettings field `name` from a Python value (ValueError naming it when malformed).
void set_setting(TaskSettings& s, const std::string& name, const py::handle& value) {
  auto number = [&](double& field) { field = to_double(value, name); };
  if (name == "intervals" || name == "degree") {
    (name == "intervals" ? s.intervals : s.degree) = to_int(value, name);
    if (name == "intervals") s.intervals_fixed = true;  // the user's N overrides a tolerance
  } else if (name == "tolerance" || name == "orientation_tolerance") {
    auto& field = name == "tolerance" ? s.tolerance : s.orientation_tolerance;
    field = value.is_none() ? std::nullopt : std::optional(to_double(value, name));
  } else if (name == "duration") {
    number(s.duration);
  } else if (name == "accel_fraction") {
    number(s.accel_fraction);
  } else if (name == "jerk_fraction") {
    number(s.jerk_fraction);
  } else if (name == "a") {
    number(s.a);
  } else if (name == "b") {
    number(s.b);
  } else if (name == "max_joint_step") {
    number(s.max_joint_step);
  } else if (name == "vmax") {
    s.vmax = to_vector(value, "vmax");
  } else if (name == "amax") {
    s.amax = to_vector(value, "amax");
  } else if (name == "jmax") {
    s.jmax = value.is_none() ? std::nullopt : std::optional(to_vector(value, "jmax"));
  } else if (name == "position_limits") {
    s.position_limits = value.is_none()
                            ? std::nullopt
                            : std::optional<Eigen::MatrixX2d>(to_matrix(value, name, -1, 2, true));
  } else if (name == "torque_max") {  // None: no torque limits; "robot": its effort limits
    if (value.is_none()) s.torque_max.reset();
    else if (py::isinstance<py::str>(value) && value.cast<std::string>() == "robot")
      s.torque_max = Eigen::VectorXd();
    else s.torque_max = to_vector(value, "torque_max");
  } else if (name == "payload") {
    s.dynamics.payload = to_payload(value);
  } else if (name == "gravity") {
    s.dynamics.gravity = to_vector(value, "gravity", 3);
  } else if (name == "viscous") {
    s.dynamics.viscous = value.is_none() ? Eigen::VectorXd() : to_vector(value, "viscous");
  } else if (name == "coulomb") {
    s.dynamics.coulomb = value.is_none() ? Eigen::VectorXd() : to_vector(value, "coulomb");
  } else if (name == "tool_speed_max") {
    s.tool_speed_max = value.is_none() ? std::nullopt : std::optional(to_double(value, name));
  } else if (name == "tool_acceleration_max") {
    s.tool_acceleration_max =
        value.is_none() ? std::nullopt : std::optional(to_double(value, name));
  } else if (name == "tool_samples") {
    s.tool_samples = to_int(value, name);
  } else if (name == "torque_samples") {
    s.torque_samples = to_int(value, name);
  } else if (Eigen::VectorXd* state = end_state_field(s, name)) {
    *state = value.is_none() ? Eigen::VectorXd() : to_vector(value, name);
  } else if (name == "start_higher") {
    s.start_higher = value.is_none() ? RowMatrixXd() : RowMatrixXd(to_matrix(value, name));
  } else if (name == "path_tolerance") {
    s.path_tolerance = value.is_none() ? std::nullopt : std::optional(to_double(value, name));
  } else {
    argument_message(name, "unknown Task setting '", name, "'");
  }
}

}  // namespace timejerk::bindings
