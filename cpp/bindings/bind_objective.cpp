// The objective domain: timejerk.TimeJerkObjective, Evaluation and EvaluationBatch.
#include "bind_common.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/objective/objective.hpp"

#include <optional>

namespace timejerk::bindings {
namespace {

std::string vector_text(const Eigen::VectorXd& v) {
  std::ostringstream out;
  out.precision(6);
  out << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  out << "]";
  return out.str();
}

template <typename M>
py::object optional_array(const M& a) {
  if (a.size() == 0) return py::none();
  return py::cast(a);
}

py::array_t<bool> bool_array(const Eigen::Array<bool, Eigen::Dynamic, 1>& a) {
  py::array_t<bool> out(a.size());
  auto w = out.mutable_unchecked<1>();
  for (Eigen::Index i = 0; i < a.size(); ++i) w(i) = a[i];
  return out;
}

}  // namespace

void bind_objective(py::module_& m) {
  py::class_<Evaluation>(m, "Evaluation",
                         "The time-jerk objective and the certified joint maxima for one dt.")
      .def_readonly("total_time", &Evaluation::total_time, "T = sum(dt) [s].")
      .def_readonly("jerk", &Evaluation::jerk, "J = sum_j sqrt(int jerk_j^2 dt / T) [rad/s^3].")
      .def_readonly("fitness", &Evaluation::fitness, "a T + b J.")
      .def_readonly("max_velocity", &Evaluation::max_velocity, "(n,) certified max |q'| [rad/s].")
      .def_readonly("max_acceleration", &Evaluation::max_acceleration,
                    "(n,) certified max |q''| [rad/s^2].")
      .def_readonly("max_jerk", &Evaluation::max_jerk, "(n,) certified max |q'''| [rad/s^3].")
      .def_readonly("feasible", &Evaluation::feasible,
                    "Every certified maximum within its limit (over continuous time).")
      .def_readonly("violation", &Evaluation::violation,
                    "Sum over joints and limited quantities of max(0, max/limit - 1); 0 iff "
                    "feasible.")
      .def_property_readonly(
          "fitness_gradient", [](const Evaluation& e) { return optional_array(e.fitness_gradient); },
          "(N,) d fitness / d dt_i [1/s], or None unless evaluate(dt, gradient=True).")
      .def_property_readonly(
          "jerk_gradient", [](const Evaluation& e) { return optional_array(e.jerk_gradient); },
          "(N,) d J / d dt_i [rad/s^4], or None.")
      .def_property_readonly(
          "total_time_gradient",
          [](const Evaluation& e) -> py::object {
            if (e.fitness_gradient.size() == 0) return py::none();
            return py::cast(Eigen::VectorXd::Ones(e.fitness_gradient.size()).eval());
          },
          "(N,) d T / d dt_i = 1 [-], or None.")
      .def_property_readonly(
          "max_velocity_gradient",
          [](const Evaluation& e) { return optional_array(e.max_velocity_gradient); },
          "(n, N) d max|q_p'| / d dt_i [rad/s^2] at the located argmax (a subgradient at ties), "
          "or None.")
      .def_property_readonly(
          "max_acceleration_gradient",
          [](const Evaluation& e) { return optional_array(e.max_acceleration_gradient); },
          "(n, N) d max|q_p''| / d dt_i [rad/s^3], or None.")
      .def_property_readonly(
          "max_jerk_gradient",
          [](const Evaluation& e) { return optional_array(e.max_jerk_gradient); },
          "(n, N) d max|q_p'''| / d dt_i [rad/s^4], or None.")
      .def("__repr__", [](const Evaluation& e) {
        return concat("Evaluation(total_time=", e.total_time, ", jerk=", e.jerk,
                      ", fitness=", e.fitness, ", feasible=", e.feasible ? "True" : "False",
                      ", violation=", e.violation, ", max_velocity=", vector_text(e.max_velocity),
                      ", max_acceleration=", vector_text(e.max_acceleration), ")");
      });

  py::class_<EvaluationBatch>(m, "EvaluationBatch",
                              "TimeJerkObjective.evaluate for M rows of dt: row r of every array "
                              "belongs to X[r].")
      .def_readonly("total_time", &EvaluationBatch::total_time, "(M,) [s].")
      .def_readonly("jerk", &EvaluationBatch::jerk, "(M,) [rad/s^3].")
      .def_readonly("fitness", &EvaluationBatch::fitness, "(M,).")
      .def_readonly("violation", &EvaluationBatch::violation, "(M,).")
      .def_property_readonly(
          "feasible", [](const EvaluationBatch& b) { return bool_array(b.feasible); }, "(M,) bool.")
      .def_readonly("max_velocity", &EvaluationBatch::max_velocity, "(M, n) [rad/s].")
      .def_readonly("max_acceleration", &EvaluationBatch::max_acceleration, "(M, n) [rad/s^2].")
      .def_readonly("max_jerk", &EvaluationBatch::max_jerk, "(M, n) [rad/s^3].")
      .def("__len__", [](const EvaluationBatch& b) { return b.fitness.size(); })
      .def("__repr__", [](const EvaluationBatch& b) {
        return concat("EvaluationBatch(rows=", b.fitness.size(), ", feasible=", b.feasible.count(),
                      ")");
      });

  py::class_<TimeJerkObjective>(m, "TimeJerkObjective", R"doc(
The paper's time-jerk objective (eq. 2-4) over the interval lengths dt between waypoints:
T = sum(dt), J = sum_j sqrt(int_0^T jerk_j(t)^2 dt / T), fitness = a T + b J, with the joint
maxima certified over continuous time; feasible iff every certified maximum is within its limit.
violation = sum over joints and limited quantities of max(0, max/limit - 1) (0 iff feasible).
)doc")
      .def(py::init([](const ArrayLike& waypoints, const ArrayLike& vmax, const ArrayLike& amax,
                       const std::optional<ArrayLike>& jmax, double a, double b,
                       const IntLike& degree, const py::object& rest,
                       const py::object& start_state, const py::object& end_state,
                       const py::object& start_higher) {
             Eigen::MatrixXd Q = to_matrix(waypoints, "waypoints");
             Eigen::VectorXd v = to_vector(vmax, "vmax", -1, true);
             Eigen::VectorXd acc = to_vector(amax, "amax", -1, true);
             std::optional<Eigen::VectorXd> j;
             if (jmax && !jmax->is_none()) j = to_vector(*jmax, "jmax", -1, true);
             std::vector<unsigned char> flags = to_flags(rest, "rest", Q.rows());
             SplineBoundary boundary = to_boundary(start_state, end_state, Q.cols(), start_higher);
             return TimeJerkObjective(std::move(Q), std::move(v), std::move(acc), std::move(j), a,
                                      b, to_int(degree, "degree"), std::move(flags),
                                      std::move(boundary));
           }),
           py::arg("waypoints"), py::arg("vmax"), py::arg("amax"), py::arg("jmax") = py::none(),
           py::arg("a") = 0.9, py::arg("b") = 0.1, py::arg("degree") = 7,
           py::arg("rest") = py::none(), py::kw_only(), py::arg("start_state") = py::none(),
           py::arg("end_state") = py::none(), py::arg("start_higher") = py::none(),
           "waypoints: (N+1, n) [rad]; vmax [rad/s], amax [rad/s^2], jmax [rad/s^3] or None: "
           "(n,) or a scalar, > 0; a [1/s], b [s^3/rad]: weights >= 0; degree: 3, 5 or 7; "
           "rest: None or (N+1,) bools, True where the spline stops (derivatives 1..m zero); "
           "start_state, end_state: None (rest) or (3, n) velocity [rad/s], acceleration "
           "[rad/s^2], jerk [rad/s^3] at the ends (rows beyond m must be 0); start_higher: None "
           "or (m, n) derivatives m+1..2m at the start [rad/s^r] (the full start state: knots "
           "1..m are then free knots, their waypoint rows not interpolated).")
      .def_property_readonly("dimension", &TimeJerkObjective::dimension, "N, the length of dt.")
      .def_property_readonly("dof", &TimeJerkObjective::dof, "Number of joints n.")
      .def_property_readonly("waypoints", &TimeJerkObjective::waypoints, "(N+1, n) [rad].")
      .def_property_readonly("vmax", &TimeJerkObjective::vmax, "(n,) [rad/s].")
      .def_property_readonly("amax", &TimeJerkObjective::amax, "(n,) [rad/s^2].")
      .def_property_readonly("jmax", &TimeJerkObjective::jmax, "(n,) [rad/s^3] or None.")
      .def_property_readonly("a", &TimeJerkObjective::a, "Weight of T [1/s].")
      .def_property_readonly("b", &TimeJerkObjective::b, "Weight of J [s^3/rad].")
      .def_property_readonly("degree", &TimeJerkObjective::degree, "Spline degree k.")
      .def(
          "evaluate",
          [](const TimeJerkObjective& o, const ArrayLike& dt, bool gradient) {
            const Eigen::VectorXd h = to_vector(dt, "dt", -1, true);
            py::gil_scoped_release release;
            return o.evaluate(h, gradient);
          },
          py::arg("dt"), py::arg("gradient") = false,
          "The objective at dt (N,) [s] (finite, > 0). gradient=True also computes the exact "
          "derivatives with respect to dt (the *_gradient attributes; one adjoint solve on the "
          "factored spline system); otherwise they are None and nothing extra is computed.")
      .def(
          "evaluate_batch",
          [](const TimeJerkObjective& o, const ArrayLike& X, const IntLike& threads) {
            const Eigen::MatrixXd rows = to_matrix(X, "X", -1, -1, true);
            const int workers = to_int(threads, "threads");
            py::gil_scoped_release release;
            return o.evaluate_batch(rows, workers);
          },
          py::arg("X"), py::arg("threads") = 1,
          "evaluate() for every row of X (M, N) [s], in C++ with the GIL released, on `threads` "
          "std::threads (1..256); bit-identical to row-by-row evaluate() for any thread count.")
      .def("__repr__", [](const TimeJerkObjective& o) {
        return concat("TimeJerkObjective(dimension=", o.dimension(), ", dof=", o.dof(),
                      ", degree=", o.degree(), ", a=", o.a(), ", b=", o.b(), ")");
      });
}

}  // namespace timejerk::bindings
