// timejerk._core: the compiled core. Private; python/timejerk/__init__.py re-exports the API.
#include "bind_common.hpp"

#include <pybind11/eval.h>

#include "timejerk/common/errors.hpp"
#include "timejerk/common/interrupt.hpp"
#include "timejerk/common/version.hpp"

namespace timejerk::bindings {

namespace {

// The Python classes, created once by bind_errors and kept for the translator (never freed:
// the module lives until the interpreter ends).
PyObject* error_type = nullptr;
PyObject* unreachable_type = nullptr;
PyObject* process_speed_type = nullptr;
PyObject* argument_type = nullptr;
PyObject* boundary_type = nullptr;

// BoundaryStateError is raised by the core and by the Python layers above it with the same
// constructor, so it is a Python class (timejerk.errors re-exports it).
constexpr const char* kBoundaryStateError = R"py(
class BoundaryStateError(Error):
    """A start or end state that no trajectory within the limits can take: already beyond a
    limit, one from which the planner found no trajectory within the limits that follows the
    path (e.g. too fast to stop before a reversal), or one that moves the tool across a
    Cartesian path or accelerates it off it. Nothing was written. Fields: end ("start" or
    "end"), joint (0-based, -1: the tool's motion over all joints), quantity ("velocity",
    "acceleration", "jerk", "torque", "path deviation" [m/s across a Cartesian path or rad across
    a joint path], "path deviation acceleration" [m: the least deviation from a Cartesian
    path that any motion within the limits incurs from the state's acceleration across it;
    limit: the tolerance], "orientation deviation" [rad/s]), value and limit in its unit, excess =
    |value| - limit (> 0)."""

    def __init__(self, message, end, joint, quantity, value, limit):
        super().__init__(message)
        self.end, self.joint, self.quantity = end, joint, quantity
        self.value, self.limit, self.excess = value, limit, abs(value) - limit
)py";

py::object index_or_none(int index) {
  if (index < 0) return py::none();
  return py::int_(index);
}

// Raises `type(message)` with the attributes `fields` set on the instance.
void raise(PyObject* type, const char* message, const py::dict& fields) {
  py::object error = py::reinterpret_borrow<py::object>(type)(message);
  for (const auto& [name, value] : fields) py::setattr(error, name, value);
  PyErr_SetObject(type, error.ptr());
}

PyObject* new_type(py::module_& m, const char* name, PyObject* base, const char* doc,
                   const py::dict& defaults) {
  PyObject* type = PyErr_NewExceptionWithDoc(
      (std::string("timejerk._core.") + name).c_str(), doc, base, defaults.ptr());
  if (type == nullptr) throw py::error_already_set();
  m.attr(name) = py::handle(type);
  return type;
}

}  // namespace

void bind_errors(py::module_& m) {
  py::dict none_indices;
  for (const char* name : {"waypoint", "joint", "segment"}) none_indices[name] = py::none();
  py::dict argument_defaults;
  for (const char* name : {"argument", "element", "reason"}) argument_defaults[name] = "";
  argument_defaults["segment"] = py::none();
  error_type = new_type(m, "Error", PyExc_RuntimeError,
                        "Base class of timejerk's errors: a well-formed but impossible request.",
                        py::dict());
  unreachable_type = new_type(
      m, "UnreachableError", error_type,
      "A pose or path point the robot cannot reach (or not without a branch jump).\n\n"
      "Attributes (0-based, None when not known): waypoint, joint, segment (the path segment "
      "holding the waypoint).",
      none_indices);
  py::dict process_defaults;
  for (const char* name : {"segment", "arc_length", "joint"}) process_defaults[name] = py::none();
  process_speed_type = new_type(
      m, "ProcessSpeedError", error_type,
      "A process speed (Line/Arc speed=) the joint limits cannot hold on its segment, or one "
      "that would start or end the path at speed from rest (add a lead-in / lead-out "
      "segment).\n\nAttributes: segment (0-based), arc_length (of the first failing point along "
      "the path [m]), joint (0-based, None for a rest start).",
      process_defaults);
  argument_type = new_type(
      m, "ArgumentError", PyExc_ValueError,
      "Malformed input: a ValueError whose parts are kept.\n\n"
      "Attributes: argument (its name, e.g. 'vmax', 'start', 'particles'), element ('' or the "
      "index, e.g. '[3]'), reason (e.g. 'must be > 0, got -1'), segment (the 0-based path "
      "segment it concerns, or None). str(error) reads '<argument><element> <reason>', after a "
      "context such as 'Line: ' or 'SwarmOptions.'.",
      argument_defaults);
  py::dict scope;
  scope["Error"] = py::handle(error_type);
  scope["__name__"] = "timejerk._core";
  py::exec(kBoundaryStateError, scope);
  boundary_type = py::object(scope["BoundaryStateError"]).release().ptr();  // kept, as the others
  m.attr("BoundaryStateError") = scope["BoundaryStateError"];
  // Newest first: this translator runs before pybind11's own (std::invalid_argument ->
  // ValueError), so ArgumentError keeps its fields.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ArgumentError& e) {
      py::dict fields;
      fields["argument"] = e.argument();
      fields["element"] = e.element();
      fields["reason"] = e.reason();
      fields["segment"] = index_or_none(e.segment());
      raise(argument_type, e.what(), fields);
    } catch (const UnreachableError& e) {
      py::dict fields;
      fields["waypoint"] = index_or_none(e.waypoint);
      fields["joint"] = index_or_none(e.joint);
      fields["segment"] = index_or_none(e.segment);
      raise(unreachable_type, e.what(), fields);
    } catch (const ProcessSpeedError& e) {
      py::dict fields;
      fields["segment"] = index_or_none(e.segment);
      fields["arc_length"] = e.arc_length;
      fields["joint"] = index_or_none(e.joint);
      raise(process_speed_type, e.what(), fields);
    } catch (const BoundaryStateError& e) {
      py::object error = py::reinterpret_borrow<py::object>(boundary_type)(
          e.what(), e.end, e.joint, e.quantity, e.value, e.limit);
      PyErr_SetObject(boundary_type, error.ptr());
    } catch (const Error& e) {
      PyErr_SetString(error_type, e.what());
    }
  });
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
  m.doc() = "timejerk's C++ core: kinematics, path, S-curve, splines and their certified bounds, "
            "objective, PSO/HPSO, the SQP planner and the trajectory check.";
  m.attr("__version__") = timejerk::version;
  bind_errors(m);
  timejerk::set_interrupt_check(&check_python_signals);
  bind_kinematics(m);
  bind_dynamics(m);
  bind_path(m);
  bind_spline(m);
  bind_objective(m);
  bind_optimize(m);  // before bind_plan, whose PlanOptions holds SwarmOptions and SqpOptions
  bind_task(m);
  bind_plan(m);
}
