// timejerk._core: the compiled core. Private; python/timejerk/__init__.py re-exports the API.
#include "bind_common.hpp"

#include "timejerk/errors.hpp"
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

}  // namespace timejerk::bindings

PYBIND11_MODULE(_core, m) {
  using namespace timejerk::bindings;
  m.doc() = "timejerk's C++ core: kinematics, path, S-curve, splines, objective and PSO/HPSO.";
  m.attr("__version__") = timejerk::version;
  bind_errors(m);
  bind_robot(m);
  bind_path(m);
  bind_scurve(m);
  bind_spline(m);
  bind_objective(m);
  bind_optimizer(m);
  bind_task(m);
  bind_sqp(m);
}
