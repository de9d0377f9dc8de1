// timejerk._core.sqp_minimize and its plain-data option/result types (the gradient planner's
// engine, beyond the paper).
#include "bind_common.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/optimize/sqp.hpp"

#include <pybind11/native_enum.h>

namespace timejerk::bindings {
namespace {

// A double field converted and named like the other option structs' (ValueError, not TypeError).
void float_field(py::class_<SqpOptions>& cls, const char* name, double SqpOptions::*member,
                 const char* doc) {
  cls.def_property(
      name, [member](const SqpOptions& o) { return o.*member; },
      [member, name](SqpOptions& o, const FloatLike& v) { o.*member = to_double(v, name); }, doc);
}

// SqpOptions.algorithm from a member or its name (as SwarmOptions' enum fields take them).
SqpAlgorithm to_algorithm(const py::handle& value) {
  static const std::pair<const char*, SqpAlgorithm> names[] = {
      {"slsqp", SqpAlgorithm::slsqp}, {"mma", SqpAlgorithm::mma}, {"ccsaq", SqpAlgorithm::ccsaq},
      {"auglag_lbfgs", SqpAlgorithm::auglag_lbfgs}, {"automatic", SqpAlgorithm::automatic}};
  if (py::isinstance<py::str>(value)) {
    const std::string given = value.cast<std::string>();
    for (const auto& [name, algorithm] : names)
      if (given == name) return algorithm;
  } else {
    try {
      return value.cast<SqpAlgorithm>();
    } catch (const py::cast_error&) {
    }
  }
  throw ArgumentError("SqpOptions.", "algorithm", "",
                      concat("must be one of slsqp, mma, ccsaq, auglag_lbfgs, automatic, got ",
                             short_repr(value)));
}

// SqpOptions.per_joint: True or False only (not 'yes', not 1).
bool to_flag(const py::handle& value, const char* name) {
  if (!py::isinstance<py::bool_>(value))
    throw ArgumentError("SqpOptions.", name, "",
                        concat("must be True or False, got ", short_repr(value)));
  return value.cast<bool>();
}

}  // namespace

void bind_sqp(py::module_& m) {
  py::native_enum<SqpAlgorithm>(m, "SqpAlgorithm", "enum.Enum", "NLopt algorithm of sqp_minimize.")
      .value("slsqp", SqpAlgorithm::slsqp, "NLOPT_LD_SLSQP: sequential least-squares QP.")
      .value("mma", SqpAlgorithm::mma, "NLOPT_LD_MMA: method of moving asymptotes.")
      .value("ccsaq", SqpAlgorithm::ccsaq, "NLOPT_LD_CCSAQ: conservative quadratic approximations.")
      .value("auglag_lbfgs", SqpAlgorithm::auglag_lbfgs,
             "NLOPT_AUGLAG with NLOPT_LD_LBFGS subproblems (fastest on Task.paper()).")
      .value("lagrangian", SqpAlgorithm::lagrangian,
             "Our augmented Lagrangian, O(N) per iteration (dense paths; time alone).")
      .value("automatic", SqpAlgorithm::automatic,
             "Default: lagrangian above 300 intervals; else auglag_lbfgs when b > 0, slsqp for "
             "time alone (b = 0).")
      .finalize();
  py::native_enum<SqpStatus>(m, "SqpStatus", "enum.Enum", "How sqp_minimize ended.")
      .value("converged", SqpStatus::converged, "Tolerance reached; dt certified feasible.")
      .value("max_evaluations", SqpStatus::max_evaluations,
             "Stopped at max_evaluations or max_time; dt the best feasible iterate.")
      .value("stalled", SqpStatus::stalled,
             "The solver stopped early (round-off, line search); the best feasible iterate kept.")
      .value("infeasible", SqpStatus::infeasible,
             "No evaluated point was certified feasible; dt the least violation.")
      .finalize();

  py::class_<SqpOptions> options(m, "SqpOptions",
                         "Options of sqp_minimize, set by name: SqpOptions(max_evaluations=500). "
                         "Validated when it runs (ArgumentError naming the field).");
  options
      .def(py::init([](const py::kwargs& fields) {
             SqpOptions o;
             py::object self = py::cast(o);
             for (const auto& [key, value] : fields) {
               const std::string name = py::str(key);
               if (!py::hasattr(self, name.c_str()) || name.rfind("_", 0) == 0)
                 throw ArgumentError(concat("unknown SQP option '", name, "'"),
                                     ArgumentError("", name, "", "is not an SQP option"));
               self.attr(name.c_str()) = value;
             }
             return self.cast<SqpOptions>();
           }),
           "SqpOptions(**fields): the defaults with the given fields set by name.")
      .def("validate", [](const SqpOptions& o) { validate(o); },
           "The checks sqp_minimize makes first; ArgumentError naming the field.")
      .def_property(
          "algorithm", [](const SqpOptions& o) { return o.algorithm; },
          [](SqpOptions& o, const py::object& v) { o.algorithm = to_algorithm(v); },
          "SqpAlgorithm or its name: slsqp, mma, ccsaq, auglag_lbfgs or automatic (default).");
  float_field(options, "reference_interval", &SqpOptions::reference_interval,
              "The uniform interval the box is relative to [s]; 0: mean of the start.");
  float_field(options, "box_lo", &SqpOptions::box_lo,
              "Lower bound of dt_i in reference intervals.");
  float_field(options, "box_hi", &SqpOptions::box_hi,
              "Upper bound of dt_i in reference intervals.");
  float_field(options, "ftol_rel", &SqpOptions::ftol_rel,
              "Relative fitness tolerance.");
  float_field(options, "xtol_rel", &SqpOptions::xtol_rel,
              "Relative tolerance on log dt.");
  options.def_property(
      "max_evaluations", [](const SqpOptions& o) { return o.max_evaluations; },
      [](SqpOptions& o, const IntLike& v) { o.max_evaluations = to_int(v, "max_evaluations"); },
      "Cap on objective+gradient evaluations (>= 1).");
  float_field(options, "max_time", &SqpOptions::max_time,
              "Wall-clock cap [s]; 0: none.");
  float_field(options, "margin", &SqpOptions::margin,
              "The constraint model's limits are (1 - margin) x limit, in [0, 0.5).");
  float_field(options, "gradient_fraction", &SqpOptions::gradient_fraction,
              "Constraint rows below this fraction of their limit carry no gradient.");
  options.def_property(
      "per_joint", [](const SqpOptions& o) { return o.per_joint; },
      [](SqpOptions& o, const py::object& v) { o.per_joint = to_flag(v, "per_joint"); },
      "One constraint per (quantity, segment, joint) instead of per (quantity, segment).");

  py::class_<SqpIteration>(m, "SqpIteration", "One objective+gradient evaluation of a run.")
      .def_readonly("evaluation", &SqpIteration::evaluation, "1-based evaluation count.")
      .def_readonly("fitness", &SqpIteration::fitness, "Fitness at this point.")
      .def_readonly("violation", &SqpIteration::violation, "Certified violation (0 iff feasible).")
      .def_readonly("best_fitness", &SqpIteration::best_fitness,
                    "Best certified-feasible fitness so far (inf before the first).")
      .def("__repr__", [](const SqpIteration& it) {
        return concat("SqpIteration(evaluation=", it.evaluation, ", fitness=", it.fitness,
                      ", violation=", it.violation, ", best_fitness=", it.best_fitness, ")");
      });

  py::class_<SqpResult>(m, "SqpResult", "The result of sqp_minimize.")
      .def_readonly("status", &SqpResult::status, "SqpStatus.")
      .def_readonly("message", &SqpResult::message, "What stopped the run, in words.")
      .def_readonly("dt", &SqpResult::dt, "(N,) [s] the best certified-feasible iterate.")
      .def_readonly("evaluation", &SqpResult::evaluation, "Evaluation at dt.")
      .def_readonly("feasible", &SqpResult::feasible, "dt certified feasible.")
      .def_readonly("history", &SqpResult::history, "list of SqpIteration, per evaluation.")
      .def_readonly("evaluations", &SqpResult::evaluations, "Objective+gradient evaluations.")
      .def_readonly("algorithm", &SqpResult::algorithm, "The SqpAlgorithm that ran.")
      .def_readonly("nlopt_result", &SqpResult::nlopt_result, "NLopt's result code.")
      .def("__repr__", [](const SqpResult& r) {
        return concat("SqpResult(status=", static_cast<int>(r.status), ", fitness=",
                      r.evaluation.fitness, ", feasible=", r.feasible ? "True" : "False",
                      ", evaluations=", r.evaluations, ")");
      });

  m.def(
      "sqp_minimize",
      [](const TimeJerkObjective& objective, const ArrayLike& start, const SqpOptions& options) {
        const Eigen::VectorXd x = to_vector(start, "start", objective.dimension(), true);
        py::gil_scoped_release release;
        return sqp_minimize(objective, x, options);
      },
      py::arg("objective"), py::arg("start"), py::arg("options") = SqpOptions(),
      R"doc(Minimises objective's fitness over dt from `start` (N,) [s] with NLopt and the exact
adjoint gradients: variables log dt in [box_lo, box_hi] x reference_interval, one constraint per
segment and limited quantity (peak/limit - 1 + margin <= 0). The result is the best certified-
feasible iterate (never worse than a feasible start). Deterministic; releases the GIL.)doc");
}

}  // namespace timejerk::bindings
