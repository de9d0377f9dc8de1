// The optimize domain: the SQP engine (sqp_minimize, SqpOptions, SqpResult, their enums; beyond
// the paper) and the particle swarm (ParticleSwarm, SwarmOptions, SwarmResult, their enums,
// BenchmarkFunction). SwarmOptions' field table lives in bind_optimize_options.cpp.
#include "bind_optimize.hpp"
#include "bind_optimize_options.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/optimize/benchmark_functions.hpp"
#include "timejerk/optimize/sqp.hpp"
#include "timejerk/optimize/swarm_options.hpp"

#include <pybind11/native_enum.h>

#include <cmath>
#include <limits>
#include <optional>

namespace timejerk::bindings {
namespace {

// --- SQP ---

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
             "Default: lagrangian above 300 intervals and for time alone (b = 0) without "
             "torque rows from LAGRANGIAN_TIME_ALONE_INTERVALS; else auglag_lbfgs when b > 0, "
             "slsqp for time alone.")
      .finalize();
  m.attr("LAGRANGIAN_TIME_ALONE_INTERVALS") = kLagrangianTimeAloneIntervals;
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
  float_field(options, "gap_rel", &SqpOptions::gap_rel,
              "Lagrangian engine: the polish also ends at a settled subproblem (violation "
              "and complementarity below 1e-3) whose end, scaled onto the limits, is "
              "certified within this (relative) of the end's own fitness, in [0, 1); 0 "
              "(default): only ftol_rel's test.");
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

// --- Particle swarm ---

py::array_t<double> to_numpy(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

// The objective's return value: a number, or a pair (fitness, violation).
PointValue to_point_value(const py::handle& r) {
  const auto number = [&](const py::handle& h) {
    const double v = PyFloat_AsDouble(h.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      argument_error("objective", "", "must return a float or (fitness, violation), got ",
                     short_repr(r));
    }
    return v;
  };
  if (py::isinstance<py::tuple>(r) || py::isinstance<py::list>(r)) {
    const py::sequence pair = py::reinterpret_borrow<py::sequence>(r);
    if (pair.size() != 2)
      argument_error("objective", "", "must return a float or (fitness, violation), got ",
                     short_repr(r));
    return {number(pair[0]), number(pair[1])};
  }
  if (py::isinstance<py::str>(r) || r.is_none())
    argument_error("objective", "", "must return a float or (fitness, violation), got ",
                   short_repr(r));
  return number(r);
}

void bind_enums(py::module_& m) {
  py::native_enum<Method>(m, "Method", "enum.Enum",
                          "How timejerk.optimize plans a task; SwarmOptions.method takes the "
                          "swarm methods (pso, hpso).")
      .value("uniform", Method::uniform, "no search: the uniform dt (the baseline)")
      .value("pso", Method::pso, "standard PSO (the paper's Algorithm 1), global best")
      .value("hpso", Method::hpso, "hybrid PSO: subgroup bests (eq. 7) and breeding (eq. 9, 10)")
      .value("sqp", Method::sqp,
             "beyond the paper: SQP (NLopt) with exact adjoint gradients from the uniform dt or "
             "a start")
      .value("hpso_sqp", Method::hpso_sqp,
             "beyond the paper: HPSO at the given budget, then SQP from its best")
      .value("knots", Method::knots,
             "reported, not asked for: time alone of a joint path whose corners all rest, "
             "timed by its knots (each straight stretch near its time optimum; no optimiser)")
      .finalize();
  py::native_enum<Initialization>(m, "Initialization", "enum.Enum", "How the swarm starts.")
      .value("box", Initialization::box, "every particle uniform in [lo, hi]")
      .value("box_with_baseline", Initialization::box_with_baseline,
             "uniform, but particle 0 is the baseline (needs baseline)")
      .value("around", Initialization::around,
             "particle 0 the baseline, the others baseline +- around_noise * (hi - lo)")
      .finalize();
  py::native_enum<ConstraintHandling>(m, "ConstraintHandling", "enum.Enum",
                                      "How violations rank particles in every best comparison.")
      .value("feasibility_rules", ConstraintHandling::feasibility_rules,
             "Deb: feasible beats infeasible, then violation, then fitness")
      .value("penalty", ConstraintHandling::penalty, "compare fitness + penalty * violation")
      .finalize();
  py::native_enum<BoundaryHandling>(m, "BoundaryHandling", "enum.Enum",
                                    "What happens to a coordinate leaving the box.")
      .value("clamp", BoundaryHandling::clamp, "clamp x_j to the bound, set v_j = 0")
      .value("reflect", BoundaryHandling::reflect, "mirror x_j at the bound, flip v_j")
      .finalize();
  py::native_enum<InertiaSchedule>(m, "InertiaSchedule", "enum.Enum", "Inertia w over the run.")
      .value("constant", InertiaSchedule::constant, "w = inertia")
      .value("linear", InertiaSchedule::linear, "w from inertia (first move) to inertia_end (last)")
      .finalize();
  py::native_enum<CrossoverWeights>(m, "CrossoverWeights", "enum.Enum",
                                    "How the crossover weights p of eq. (10) are drawn.")
      .value("per_dimension", CrossoverWeights::per_dimension, "one p_j ~ U(0, 1) per dimension")
      .value("per_pair", CrossoverWeights::per_pair, "one p ~ U(0, 1) per breeding pair")
      .finalize();
  py::native_enum<SwarmStatus>(m, "SwarmStatus", "enum.Enum", "Why a swarm run stopped.")
      .value("max_iterations", SwarmStatus::max_iterations, "all iterations ran")
      .value("target_reached", SwarmStatus::target_reached, "best feasible <= target_fitness")
      .value("cancelled", SwarmStatus::cancelled, "the callback returned False")
      .finalize();
  py::native_enum<BenchmarkFunctionKind>(m, "BenchmarkFunctionKind", "enum.Enum",
                                         "A standard benchmark function.")
      .value("sphere", BenchmarkFunctionKind::sphere, "sum x^2 on [-5.12, 5.12]^D")
      .value("rosenbrock", BenchmarkFunctionKind::rosenbrock, "Rosenbrock on [-5, 10]^D, min at 1")
      .value("rastrigin", BenchmarkFunctionKind::rastrigin, "Rastrigin on [-5.12, 5.12]^D")
      .value("ackley", BenchmarkFunctionKind::ackley, "Ackley on [-32.768, 32.768]^D")
      .finalize();
}

void bind_options(py::module_& m) {
  py::class_<SwarmOptions> cls(m, "SwarmOptions", options_doc().c_str());
  cls.def(py::init([](const py::kwargs& fields) { return options_from(SwarmOptions{}, fields); }),
          "SwarmOptions(**fields): the defaults with the given fields set by name (validated "
          "one by one; ValueError naming the field, or an unknown name).");
  for (const OptionField& f : option_fields()) {
    cls.def_property(
        f.name, [get = f.get](const SwarmOptions& o) { return get(o); },
        [&f](SwarmOptions& o, const py::object& value) {
          SwarmOptions copy = o;
          f.set(copy, value);
          validate_fields(copy);
          o = copy;
        },
        f.doc);
  }
  cls.def("__repr__", &options_repr);
  cls.def("__eq__", [](const SwarmOptions& a, const SwarmOptions& b) {
    return options_repr(a) == options_repr(b);
  }, py::arg("other"));
  cls.def("__copy__", [](const SwarmOptions& o) { return o; });
  cls.def("__deepcopy__", [](const SwarmOptions& o, const py::dict&) { return o; },
          py::arg("memo"));
}

void bind_result(py::module_& m) {
  py::class_<SwarmResult>(m, "SwarmResult", "The outcome of ParticleSwarm.minimize.")
      .def_property_readonly("x", [](const SwarmResult& r) { return to_numpy(r.x); },
                             "Best point (D,), feasible whenever a feasible point was evaluated.")
      .def_readonly("fitness", &SwarmResult::fitness, "Fitness of x.")
      .def_readonly("violation", &SwarmResult::violation, "Violation of x (0 when feasible).")
      .def_readonly("feasible", &SwarmResult::feasible, "Whether x is feasible.")
      .def_readonly("status", &SwarmResult::status, "Why the run stopped.")
      .def_readonly("iterations", &SwarmResult::iterations, "Iterations run.")
      .def_readonly("evaluations", &SwarmResult::evaluations, "Objective evaluations.")
      .def_readonly("wall_time", &SwarmResult::wall_time, "Wall time of the run [s].")
      .def_property_readonly("history", [](const SwarmResult& r) { return to_numpy(r.history); },
                             "Fitness of the best point after each iteration, (iterations,).")
      .def_property_readonly(
          "mean_history", [](const SwarmResult& r) { return to_numpy(r.mean_history); },
          "Mean fitness of the swarm in each iteration, (iterations,).")
      .def_readonly("seed", &SwarmResult::seed, "The seed of the run.")
      .def("__repr__", [](const SwarmResult& r) {
        return concat("SwarmResult(fitness=", float_repr(r.fitness),
                      ", feasible=", r.feasible ? "True" : "False", ", status=SwarmStatus.",
                      to_string(r.status), ", iterations=", r.iterations,
                      ", evaluations=", r.evaluations, ", wall_time=", float_repr(r.wall_time), ")");
      });
}

void bind_test_function(py::module_& m) {
  py::class_<BenchmarkFunction>(m, "BenchmarkFunction",
                           "A standard test function (sphere, Rosenbrock, Rastrigin, Ackley) "
                           "with its usual box and known minimum. Passed to "
                           "ParticleSwarm.minimize it runs in C++ without the GIL.")
      .def(py::init([](BenchmarkFunctionKind kind, const IntLike& dimension, double cost) {
             return BenchmarkFunction(kind, to_int(dimension, "dimension"), cost);
           }),
           py::arg("kind"), py::arg("dimension"),
           py::arg("cost") = 0.0,
           "`cost` [s] is a busy wait added to every evaluation (for parallel benchmarks).")
      .def_property_readonly("kind", &BenchmarkFunction::kind, "Which function.")
      .def_property_readonly("dimension", &BenchmarkFunction::dimension, "D.")
      .def_property_readonly("cost", &BenchmarkFunction::cost, "Busy wait per evaluation [s].")
      .def_property_readonly("lo", [](const BenchmarkFunction& f) { return to_numpy(f.lo()); },
                             "Lower corner of the usual box (D,).")
      .def_property_readonly("hi", [](const BenchmarkFunction& f) { return to_numpy(f.hi()); },
                             "Upper corner of the usual box (D,).")
      .def_property_readonly(
          "minimizer", [](const BenchmarkFunction& f) { return to_numpy(f.minimizer()); },
          "The known global minimiser (D,).")
      .def_property_readonly("minimum", &BenchmarkFunction::minimum, "The known global minimum.")
      .def(
          "__call__",
          [](const BenchmarkFunction& f, const ArrayLike& x) {
            const Eigen::VectorXd v = to_vector(x, "x", f.dimension());
            py::gil_scoped_release release;
            return f(v);
          },
          py::arg("x"), "The value at x (D,).");
}

}  // namespace

IterationCallback python_callback(const py::handle& callback) {
  if (!callback.is_none() && !PyCallable_Check(callback.ptr()))
    argument_error("callback", "", "must be callable or None, got ", short_repr(callback));
  return [callback](int iteration, double best, double mean) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (callback.is_none()) return true;
    const py::object r = callback(iteration, best, mean);
    if (r.is_none()) return true;
    const int truth = PyObject_IsTrue(r.ptr());
    if (truth < 0) throw py::error_already_set();
    return truth == 1;
  };
}

SwarmObjective python_objective(const py::handle& objective) {
  if (!PyCallable_Check(objective.ptr()))
    argument_error("objective", "", "must be callable or a BenchmarkFunction, got ",
                   short_repr(objective));
  return [objective](const Eigen::Ref<const Eigen::VectorXd>& x) {
    py::gil_scoped_acquire gil;
    return to_point_value(objective(py::array_t<double>(x.size(), x.data())));
  };
}

namespace {

void bind_swarm(py::module_& m) {
  bind_enums(m);
  bind_options(m);
  bind_result(m);
  bind_test_function(m);
  py::class_<ParticleSwarm>(m, "ParticleSwarm",
                            "Standard PSO (the paper's Algorithm 1) and hybrid PSO (subgroups "
                            "and breeding, eq. 7-10) over a box; deterministic for a seed "
                            "whatever the thread count.")
      .def(py::init([](const std::optional<SwarmOptions>& options, const py::kwargs& overrides) {
             // A copy: neither `options` nor a default object is ever changed, and a failed
             // construction leaves nothing behind.
             return ParticleSwarm(options_from(options.value_or(SwarmOptions{}), overrides));
           }),
           py::arg("options") = py::none(),
           "A copy of `options` (None: SwarmOptions()) with any field overridden by keyword, e.g. "
           "ParticleSwarm(method=Method.pso, seed=3); validates them all (ValueError naming "
           "the option, or an unknown name). `options` itself is never changed.")
      .def_property_readonly(
          "options", [](const ParticleSwarm& s) { return SwarmOptions(s.options()); },
          "The options (a copy: changing it does not change the swarm).")
      .def("__repr__",
           [](const ParticleSwarm& s) { return concat("ParticleSwarm(", options_repr(s.options()),
                                                      ")"); })
      .def(
          "minimize",
          [](const ParticleSwarm& self, const py::object& objective, const ArrayLike& lo,
             const ArrayLike& hi, const std::optional<ArrayLike>& baseline,
             const py::object& callback) {
            const Eigen::VectorXd l = to_vector(lo, "lo"), h = to_vector(hi, "hi");
            std::optional<Eigen::VectorXd> b;
            if (baseline && !baseline->is_none()) b = to_vector(*baseline, "baseline");
            const IterationCallback cb = python_callback(callback);
            const SwarmObjective f = py::isinstance<BenchmarkFunction>(objective)
                                         ? objective.cast<const BenchmarkFunction&>().objective()
                                         : python_objective(objective);
            py::gil_scoped_release release;
            return self.minimize(f, l, h, b, cb);
          },
          py::arg("objective"), py::arg("lo"), py::arg("hi"), py::arg("baseline") = py::none(),
          py::arg("callback") = py::none(),
          "Minimises `objective` over the box [lo, hi] (each (D,), lo < hi).\n\n"
          "objective: a callable x (D,) -> fitness or (fitness, violation) (violation >= 0, 0 = "
          "feasible), called with the GIL held, so threads > 1 serialise on it (and add GIL "
          "hand-overs: prefer threads=1); or a BenchmarkFunction, evaluated in C++ in parallel "
          "without the GIL.\n"
          "baseline: (D,) in the box, required by Initialization.box_with_baseline and around.\n"
          "callback: None or callable (iteration, best_fitness, mean_fitness) after each "
          "iteration; a falsy result other than None cancels (status cancelled).\n"
          "Ctrl-C stops the run within one iteration and raises KeyboardInterrupt; exceptions of "
          "the objective or callback propagate. The GIL is released for the run.");
}

}  // namespace

// The SQP's types first: the stub lists classes in registration order, and the planner's
// PlanOptions (bound later, in bind_plan.cpp) holds an SqpOptions.
void bind_optimize(py::module_& m) {
  bind_sqp(m);
  bind_swarm(m);
}

}  // namespace timejerk::bindings
