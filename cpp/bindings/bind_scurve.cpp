// timejerk.SCurve: the seven-segment jerk-limited rest-to-rest profile
// (cpp/include/timejerk/scurve.hpp).
#include "bind_vectorize.hpp"

#include "timejerk/path/scurve.hpp"

#include <pybind11/typing.h>

#include <cstdio>
#include <string>

namespace timejerk::bindings {
namespace {

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

constexpr const char* kClassDoc = R"doc(Seven-segment ("double-S") jerk-limited rest-to-rest motion.

A scalar motion s(t) from 0 to ``distance`` that starts and ends at rest, with jerk
+J, 0, -J, 0, -J, 0, +J over phases of durations (Tj, Tc, Tj, Tv, Tj, Tc, Tj): Tj jerk phase,
Tc constant acceleration, Tv cruise at the peak velocity V; Ta = 2 Tj + Tc is the acceleration
time and T = 2 Ta + Tv the duration. Peaks: A = J Tj, V = A (Ta - Tj); distance = V (Ta + Tv).

``SCurve(distance, vmax, amax, jmax)`` is the minimum-time profile under the limits
(Biagiotti & Melchiorri 2008, sec. 3.4), in all four cases (vmax and amax reached, vmax not
reached, amax not reached, neither). ``SCurve.with_duration`` is the symmetric profile of a given
duration (the time scale of a task, paper eq. (1)).

A negative distance mirrors the profile (position, velocity, acceleration and jerk change sign);
``distance`` keeps the sign, ``vmax``/``amax``/``jmax`` are magnitudes. Distance 0 gives a
zero-duration profile.

Units: distance in the unit of the motion (m along a path, or rad), time s, velocity unit/s,
acceleration unit/s^2, jerk unit/s^3.)doc";

constexpr const char* kInitDoc = R"doc(The minimum-time rest-to-rest profile.

Args:
    distance: signed distance to travel [unit], finite.
    vmax: velocity limit [unit/s], finite and > 0.
    amax: acceleration limit [unit/s^2], finite and > 0.
    jmax: jerk limit [unit/s^3], finite and > 0.

Raises:
    ValueError: a limit <= 0 or NaN, or a non-finite distance (the message names it).)doc";

constexpr const char* kWithDurationDoc =
    R"doc(The symmetric profile that takes exactly ``duration``.

Ta = accel_fraction * duration is the acceleration (and deceleration) time, Tj = jerk_fraction *
Ta each jerk phase, duration - 2 Ta the cruise; the peaks follow from the distance D:
V = D / (T - Ta), A = V / (Ta - Tj), J = A / Tj.

Args:
    distance: signed distance to travel [unit], finite (0: at rest throughout).
    duration: total time T [s], finite and > 0.
    accel_fraction: Ta / T, in (0, 0.5] (0.5: no cruise).
    jerk_fraction: Tj / Ta, in (0, 0.5] (0.5: no constant-acceleration phase).

Raises:
    ValueError: an argument out of range (the message names it).)doc";

constexpr const char* kEvaluateDoc = R"doc(Position, velocity, acceleration and jerk at time t.

t is clamped to [0, duration]: for t < 0 the state is (0, 0, 0, 0), for t >= duration exactly
(distance, 0, 0, 0). The jerk is right-continuous at phase boundaries.

Args:
    t: time [s]: a float, or an array of any shape.

Returns:
    For a scalar t, an ``SCurve.State`` (unpacks as ``p, v, a, j = curve.evaluate(t)``); for an
    array of shape S, an array of shape S + (4,) whose last axis is (position [unit],
    velocity [unit/s], acceleration [unit/s^2], jerk [unit/s^3]).

Raises:
    ValueError: t is NaN (naming the entry of an array).)doc";

}  // namespace

void bind_scurve(py::module_& m) {
  using State = SCurve::State;
  py::class_<SCurve> curve(m, "SCurve", kClassDoc);

  py::class_<State>(curve, "State", "The kinematic state of an SCurve at one instant.")
      .def_readonly("position", &State::position, "s(t) [unit].")
      .def_readonly("velocity", &State::velocity, "ds/dt [unit/s].")
      .def_readonly("acceleration", &State::acceleration, "d2s/dt2 [unit/s^2].")
      .def_readonly("jerk", &State::jerk, "d3s/dt3 [unit/s^3].")
      .def(
          "__iter__",
          [](const State& s) {
            return py::iter(py::make_tuple(s.position, s.velocity, s.acceleration, s.jerk));
          },
          "Iterates (position, velocity, acceleration, jerk), so a State unpacks like a tuple.")
      .def("__repr__", [](const State& s) {
        return "SCurve.State(position=" + number(s.position) + ", velocity=" +
               number(s.velocity) + ", acceleration=" + number(s.acceleration) +
               ", jerk=" + number(s.jerk) + ")";
      });

  curve
      .def(py::init<double, double, double, double>(), py::arg("distance"), py::arg("vmax"),
           py::arg("amax"), py::arg("jmax"), kInitDoc)
      .def_static("with_duration", &SCurve::with_duration, py::arg("distance"),
                  py::arg("duration"), py::arg("accel_fraction") = 0.25,
                  py::arg("jerk_fraction") = 1.0 / 3.0, kWithDurationDoc)
      .def_property_readonly("duration", &SCurve::duration, "Total time T [s].")
      .def_property_readonly("distance", &SCurve::distance, "Signed distance travelled [unit].")
      .def_property_readonly(
          "phase_durations",
          [](const SCurve& c) {
            const auto phases = c.phase_durations();
            return py::array_t<double>(static_cast<py::ssize_t>(phases.size()), phases.data());
          },
          "(7,) durations of the phases [s]: (Tj, Tc, Tj, Tv, Tj, Tc, Tj); they sum to duration.")
      .def_property_readonly("vmax", &SCurve::vmax, "Peak |velocity| reached [unit/s].")
      .def_property_readonly("amax", &SCurve::amax, "Peak |acceleration| reached [unit/s^2].")
      .def_property_readonly("jmax", &SCurve::jmax, "|jerk| of the jerk phases [unit/s^3].")
      .def(
          "evaluate",
          [](const SCurve& c, const ArrayLike& t) -> py::typing::Union<State, py::array_t<double>> {
            if (PyFloat_Check(t.ptr()))  // the common scalar call, without a NumPy round trip
              return py::cast(c.evaluate(PyFloat_AS_DOUBLE(t.ptr())));
            const auto times = as_array(t, "t");
            if (times.ndim() == 0) return py::cast(c.evaluate(*times.data()));
            return vectorize(times, "t", {4}, [&c](double x, double* out) {
              const State s = c.evaluate(x);
              out[0] = s.position;
              out[1] = s.velocity;
              out[2] = s.acceleration;
              out[3] = s.jerk;
            });
          },
          py::arg("t"), kEvaluateDoc)
      .def("__repr__", [](const SCurve& c) {
        // The peaks reached, not the limits given: hence not the constructor's syntax.
        return "<SCurve distance=" + number(c.distance()) + " duration=" + number(c.duration()) +
               " reached vmax=" + number(c.vmax()) + " amax=" + number(c.amax()) +
               " jmax=" + number(c.jmax()) + ">";
      });
}

}  // namespace timejerk::bindings
