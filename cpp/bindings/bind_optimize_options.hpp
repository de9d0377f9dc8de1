// SwarmOptions' fields, listed once: name, doc, and how a Python value converts to the field.
// The table drives the bound properties, SwarmOptions(**fields), ParticleSwarm(options, **kw),
// repr and the class docstring, so a field's name, default and check live in one place each
// (the default in the C++ struct, the range check in validate_fields). Defined in
// bind_optimize_options.cpp; used by bind_optimize.cpp and bind_plan.cpp.
#pragma once

#include "bind_common.hpp"

#include "timejerk/optimize/swarm_options.hpp"

#include <functional>
#include <string>
#include <vector>

namespace timejerk::bindings {

struct OptionField {
  const char* name;
  const char* doc;
  std::function<py::object(const SwarmOptions&)> get;
  /// Converts `value` (numbers via to_int / to_double, enums also by name) and assigns it;
  /// ValueError naming SwarmOptions.<name> for a wrong type. Range checks: validate_fields.
  std::function<void(SwarmOptions&, const py::handle&)> set;
  /// The field's value as Python source ("0.8", "Method.hpso", "float('-inf')").
  std::function<std::string(const SwarmOptions&)> repr;
};

/// Every field of SwarmOptions, in declaration order.
const std::vector<OptionField>& option_fields();

/// A copy of `base` with each keyword set by name, then validate_fields; ValueError for an
/// unknown name ("unknown swarm option 'partcles'") or a bad value. `base` is not changed.
SwarmOptions options_from(const SwarmOptions& base, const py::kwargs& fields);

/// "SwarmOptions(method=Method.hpso, particles=100, ...)", which evaluates to equal options.
std::string options_repr(const SwarmOptions& options);

/// The class docstring: every field with its default.
std::string options_doc();

}  // namespace timejerk::bindings
