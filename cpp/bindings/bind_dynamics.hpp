// Shared by bind_dynamics.cpp and bind_task.cpp: the Python forms of the dynamics settings.
#pragma once

#include "bind_common.hpp"

#include "timejerk/dynamics/dynamics.hpp"

namespace timejerk::bindings {

/// A Payload, a dict {mass, center_of_mass[, inertia]} or None (no payload); ArgumentError
/// naming payload.<key> otherwise.
Payload to_payload(const py::handle& obj);

/// The payload as the dict form (mass, center_of_mass, inertia).
py::dict payload_dict(const Payload& p);

}  // namespace timejerk::bindings
