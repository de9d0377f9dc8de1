// The Task's check of its settings, shared by the Task's source files (task.cpp, joint_task.cpp).
#pragma once

#include "timejerk/task/task.hpp"

namespace timejerk::detail {

// Checks every setting up front (the limits in broadcast_limits), so that a Task that exists
// always has a valid objective(); ArgumentError naming the setting otherwise. Returns s.
const TaskSettings& checked(const TaskSettings& s);

}  // namespace timejerk::detail
