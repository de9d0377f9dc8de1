// The optimize domain, second file: SwarmOptions' field table (bind_optimize_options.hpp). Kept
// apart from bind_optimize.cpp so that each stays under ~500 lines; the table is self-contained
// (bind_optimize.cpp binds the class from it, bind_plan.cpp prints PlanOptions.swarm with it).
#include "bind_optimize_options.hpp"

#include "timejerk/common/errors.hpp"

#include <pybind11/native_enum.h>

#include <cmath>

namespace timejerk::bindings {
namespace {

// A seed: an int (or anything with __index__, not a bool) in [0, 2**64).
std::uint64_t to_seed(const py::handle& value, const char* name) {
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    argument_error(name, "", "must be an integer, got ", short_repr(value));
  const auto v = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!v) throw py::error_already_set();
  if (v < py::int_(0) || v >= py::int_(1).attr("__lshift__")(64))
    argument_error(name, "", "must be in [0, 2**64), got ", short_repr(value));
  return v.cast<std::uint64_t>();
}

// An enum value from a member or its name; the names are those of to_string, whose
// out-of-range answer "invalid" ends the list.
template <typename Enum>
Enum to_enum(const py::handle& value, const char* name) {
  std::string names;
  for (int i = 0;; ++i) {
    const std::string member = to_string(static_cast<Enum>(i));
    if (member == "invalid" || member == "unknown") break;
    if (py::isinstance<py::str>(value) && value.cast<std::string>() == member)
      return static_cast<Enum>(i);
    names += (i ? ", " : "") + member;
  }
  if (!py::isinstance<py::str>(value)) {
    try {
      return value.cast<Enum>();
    } catch (const py::cast_error&) {
    }
  }
  argument_error(name, "", "must be one of ", names, ", got ", short_repr(value));
}

// A field of type T: the getter returns the value, the setter converts.
template <typename T>
OptionField field(const char* name, T SwarmOptions::*member, const char* doc,
                  const char* enum_type = nullptr) {
  OptionField f{name, doc, nullptr, nullptr, nullptr};
  f.get = [member](const SwarmOptions& o) { return py::cast(o.*member); };
  f.set = [member, name](SwarmOptions& o, const py::handle& value) {
    try {
      if constexpr (std::is_same_v<T, int>) {
        o.*member = to_int(value, name);
      } else if constexpr (std::is_same_v<T, double>) {
        o.*member = to_double(value, name);
      } else if constexpr (std::is_same_v<T, std::uint64_t>) {
        o.*member = to_seed(value, name);
      } else {
        o.*member = to_enum<T>(value, name);
      }
    } catch (const ArgumentError& e) {  // the same error, in the context "SwarmOptions."
      throw ArgumentError("SwarmOptions.", e.argument(), e.element(), e.reason());
    }
  };
  f.repr = [member, enum_type](const SwarmOptions& o) -> std::string {
    if constexpr (std::is_same_v<T, double>) {
      return float_repr(o.*member);
    } else if constexpr (std::is_integral_v<T>) {
      return std::to_string(o.*member);
    } else {
      return std::string(enum_type) + "." + to_string(o.*member);
    }
  };
  return f;
}

std::vector<OptionField> make_fields() {
  using O = SwarmOptions;
  return {
      field("method", &O::method, "Method: pso or hpso (default).", "Method"),
      field("particles", &O::particles, "Swarm size M (Table I: 100), >= 1."),
      field("iterations", &O::iterations,
            "Iterations (Table I: 400), >= 1; each evaluates all particles once."),
      field("c1", &O::c1, "Cognitive coefficient (Table I: 1.49445), >= 0."),
      field("c2", &O::c2, "Social coefficient (Table I: 1.49445), >= 0."),
      field("inertia", &O::inertia,
            "Inertia w (Table I: 0.8), >= 0; the start value of a linear schedule."),
      field("inertia_end", &O::inertia_end, "Final w of a linear schedule, >= 0."),
      field("inertia_schedule", &O::inertia_schedule, "constant or linear.", "InertiaSchedule"),
      field("velocity_fraction", &O::velocity_fraction,
            "|v_j| <= velocity_fraction * (hi_j - lo_j), in (0, 1]."),
      field("subgroups", &O::subgroups, "HPSO subgroups S, in [1, particles]."),
      field("breeding_probability", &O::breeding_probability,
            "HPSO: chance p_b of a particle to enter the breeding pool, in [0, 1]."),
      field("cross_subgroup_probability", &O::cross_subgroup_probability,
            "HPSO: chance a mate comes from another subgroup, in [0, 1]."),
      field("crossover_weights", &O::crossover_weights,
            "HPSO: per_dimension (default) or per_pair crossover weights of eq. (10).",
            "CrossoverWeights"),
      field("initialization", &O::initialization, "box, box_with_baseline (default) or around.",
            "Initialization"),
      field("around_noise", &O::around_noise,
            "Noise of `around` relative to the box width, in (0, 1]."),
      field("constraint_handling", &O::constraint_handling,
            "feasibility_rules (default) or penalty.", "ConstraintHandling"),
      field("penalty", &O::penalty, "rho of the penalty mode, >= 0 [fitness per unit violation]."),
      field("boundary", &O::boundary, "clamp (default) or reflect.", "BoundaryHandling"),
      field("target_fitness", &O::target_fitness,
            "Stop when the best feasible fitness is <= this (-inf: never)."),
      field("threads", &O::threads, "Evaluation threads, the calling one included, in [1, 256]."),
      field("seed", &O::seed, "The only source of randomness, in [0, 2**64)."),
  };
}

}  // namespace

const std::vector<OptionField>& option_fields() {
  static const std::vector<OptionField> fields = make_fields();
  return fields;
}

SwarmOptions options_from(const SwarmOptions& base, const py::kwargs& fields) {
  SwarmOptions o = base;
  for (const auto& [key, value] : fields) {
    const std::string name = py::str(key);
    const OptionField* found = nullptr;
    for (const OptionField& f : option_fields())
      if (name == f.name) found = &f;
    if (found == nullptr)
      throw ArgumentError(concat("unknown swarm option '", name, "'"),
                          ArgumentError("", name, "", "is not a swarm option"));
    found->set(o, value);
  }
  validate_fields(o);
  return o;
}

std::string options_repr(const SwarmOptions& o) {
  std::string text = "SwarmOptions(";
  for (const OptionField& f : option_fields())
    text += (text.back() == '(' ? "" : ", ") + std::string(f.name) + "=" + f.repr(o);
  return text + ")";
}

std::string options_doc() {
  std::string doc =
      "Options of ParticleSwarm (defaults: the paper's Table I), set by name: "
      "SwarmOptions(particles=50, initialization='box'). Every field is validated when set "
      "(ValueError naming it; enum fields also take the member's name); options that depend on "
      "each other are checked by ParticleSwarm.\n\nFields and defaults:\n";
  const SwarmOptions defaults;
  for (const OptionField& f : option_fields())
    doc += std::string("    ") + f.name + " = " + f.repr(defaults) + ": " + f.doc + "\n";
  return doc;
}

}  // namespace timejerk::bindings
