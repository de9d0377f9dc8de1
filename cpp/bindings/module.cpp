// timejerk._core: the compiled core. Private; python/timejerk/__init__.py re-exports the API.
#include "bind_common.hpp"

#include "timejerk/errors.hpp"
#include "timejerk/interrupt.hpp"
#include "timejerk/version.hpp"

namespace timejerk::bindings {

void bind_errors(py::module_& m) {
  // Base first: pybind11 tries translators newest first, so the subclass wins for its type.
  auto& error = py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  error.attr("__doc__") = "Base class of timejerk's errors: a well-formed but impossible request.";
  auto& unreachable = py::register_exception<UnreachableError>(m, "UnreachableError", error.ptr());
  unreachable.attr("__doc__") =
      "A pose or path point the robot cannot reach (or not without a branch jump).";
}

// The core's interrupt hook: a pending Ctrl-C (a Python signal handler that raised) aborts the
// C++ loop with the KeyboardInterrupt. Called without the GIL from any thread.
void check_python_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

}  // namespace timejerk::bindings

PYBIND11_MODULE(_core, m) {
  using namespace timejerk::bindings;
  m.doc() = "timejerk's C++ core: kinematics, path, S-curve, splines, objective and PSO/HPSO.";
  m.attr("__version__") = timejerk::version;
  bind_errors(m);
  timejerk::set_interrupt_check(&check_python_signals);
  bind_robot(m);
  bind_path(m);
  bind_scurve(m);
  bind_spline(m);
  bind_objective(m);
  bind_optimizer(m);
  bind_task(m);
}
