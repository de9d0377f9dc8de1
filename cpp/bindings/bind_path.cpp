// The path domain: timejerk.Line, timejerk.Arc, timejerk.Path (the Cartesian path,
// cpp/include/timejerk/path/path.hpp) and timejerk.SCurve, the seven-segment jerk-limited
// rest-to-rest profile that times it (cpp/include/timejerk/path/scurve.hpp).
#include "bind_vectorize.hpp"

#include "timejerk/path/path.hpp"
#include "timejerk/path/scurve.hpp"

#include <pybind11/typing.h>

#include <cstdio>
#include <sstream>
#include <optional>
#include <string>
#include <vector>

namespace timejerk::bindings {

/// The segments argument of Path: any iterable, shown as Iterable[Line | Arc] in signatures.
class SegmentIterable : public py::object {
 public:
  using py::object::object;
  static bool check_(py::handle h) { return h.ptr() != nullptr; }
};

}  // namespace timejerk::bindings

namespace pybind11::detail {
template <>
struct handle_type_name<timejerk::bindings::SegmentIterable> {
  static constexpr auto name = const_name("collections.abc.Iterable[") +
                               make_caster<timejerk::Segment>::name + const_name("]");
};
}  // namespace pybind11::detail

namespace timejerk::bindings {
namespace {

using OptionalArray = std::optional<ArrayLike>;

constexpr const char* kOrientationDoc =
    "Orientations are a (3, 3) rotation matrix or a (4,) quaternion (x, y, z, w) (scalar last, "
    "as in ROS and SciPy); quaternions are normalised (zero norm: ValueError). They are returned "
    "as (4,) quaternions (x, y, z, w).";

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

template <typename Derived>
std::string list_text(const Eigen::DenseBase<Derived>& v) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) text += (i ? ", " : "") + number(v[i]);
  return text + "]";
}

Eigen::Vector3d to_point(const ArrayLike& obj, const std::string& name) {
  return to_vector(obj, name, 3, /*allow_nonfinite=*/true);  // the core names a non-finite entry
}

// A (4,) quaternion (x, y, z, w) or a (3, 3) rotation matrix. The core normalises the
// quaternion and rejects a zero or non-finite one.
Eigen::Quaterniond to_orientation(const py::handle& obj, const std::string& name) {
  const auto arr = as_array(obj, name);
  if (arr.ndim() == 1 && arr.shape(0) == 4) {
    const double* q = arr.data();
    return Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
  }
  if (arr.ndim() == 2 && arr.shape(0) == 3 && arr.shape(1) == 3) {
    const Eigen::Matrix3d R = to_matrix(obj, name, 3, 3);
    const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (err > 1e-6 || R.determinant() < 0.0)
      argument_error(name, "", "must be a rotation matrix (orthonormal, det +1); R^T R deviates",
                       " from I by ", err, " and det(R) = ", R.determinant());
    return Eigen::Quaterniond(R).normalized();
  }
  argument_error(name, "", "must be a (3, 3) rotation matrix or a (4,) quaternion (x, y, z, w), ",
                   "got an array of shape ", short_repr(py::tuple(arr.attr("shape"))));
}

Eigen::Quaterniond start_orientation_of(const OptionalArray& obj, const std::string& kind) {
  return obj ? to_orientation(*obj, kind + ": start_orientation") : Eigen::Quaterniond::Identity();
}

std::optional<Eigen::Quaterniond> end_orientation_of(const OptionalArray& obj,
                                                     const std::string& kind) {
  if (!obj) return std::nullopt;
  return to_orientation(*obj, kind + ": end_orientation");
}

py::array_t<double> quaternion_array(const Eigen::Quaterniond& q) {
  return py::array_t<double>(4, q.coeffs().data());  // (x, y, z, w)
}

std::string orientations_text(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1) {
  return "start_orientation=" + list_text(q0.coeffs()) + ", end_orientation=" +
         list_text(q1.coeffs());
}

// ", speed=..." for a process segment, "" otherwise.
std::string speed_text(std::optional<double> speed) {
  if (!speed) return "";
  std::ostringstream out;
  out.precision(17);
  out << ", speed=" << *speed;
  return out.str();
}

// The queries shared by Line and Arc.
template <typename T>
void bind_segment(py::class_<T>& cls) {
  cls.def_property_readonly("speed", &T::speed,
                            "Process speed [m/s] the tool holds on this segment, or None.")
      .def("with_speed", &T::with_speed, py::arg("speed"),
           "A copy with process speed `speed` [m/s] (finite, > 0; None: no process speed).")
      .def_property_readonly("length", &T::length, "Arc length [m].")
      .def_property_readonly(
          "start", [](const T& x) { return Eigen::Vector3d(x.start()); }, "(3,) first point [m].")
      .def_property_readonly(
          "end", [](const T& x) { return Eigen::Vector3d(x.end()); }, "(3,) last point [m].")
      .def_property_readonly(
          "start_orientation", [](const T& x) { return quaternion_array(x.start_orientation()); },
          "(4,) orientation at the start, quaternion (x, y, z, w).")
      .def_property_readonly(
          "end_orientation", [](const T& x) { return quaternion_array(x.end_orientation()); },
          "(4,) orientation at the end, quaternion (x, y, z, w).")
      .def(
          "position",
          [](const T& x, const ArrayLike& s) {
            return vectorize(s, "s", {3}, [&x](double v, double* out) {
              write_row_major(x.position(v), out);
            });
          },
          py::arg("s"),
          "Point at arc length s [m] along this segment (clamped to [0, length]).\n\n"
          "s: a float -> (3,), or an array of shape S -> S + (3,) [m].")
      .def(
          "tangent",
          [](const T& x, const ArrayLike& s) {
            return vectorize(s, "s", {3}, [&x](double v, double* out) {
              write_row_major(x.tangent(v), out);
            });
          },
          py::arg("s"),
          "Unit direction of travel at arc length s [m] (clamped to [0, length]).\n\n"
          "s: a float -> (3,), or an array of shape S -> S + (3,).")
      .def(
          "orientation",
          [](const T& x, const ArrayLike& s) {
            return vectorize(s, "s", {4}, [&x](double v, double* out) {
              write_row_major(x.orientation(v).coeffs(), out);
            });
          },
          py::arg("s"),
          "Orientation at arc length s [m] (clamped): the shorter-arc slerp from start_orientation "
          "to end_orientation by s / length.\n\n"
          "s: a float -> (4,), or an array of shape S -> S + (4,); quaternions (x, y, z, w).");
}

void bind_cartesian_path(py::module_& m) {
  py::class_<Line> line(m, "Line",
                        (std::string("A straight path segment from start to end [m], with the tool "
                                     "orientation slerped from start_orientation to "
                                     "end_orientation by arc length. ") +
                         kOrientationDoc)
                            .c_str());
  line.def(py::init([](const ArrayLike& start, const ArrayLike& end,
                       const OptionalArray& start_orientation,
                       const OptionalArray& end_orientation, std::optional<double> speed) {
             return Line(to_point(start, "Line: start"), to_point(end, "Line: end"),
                         start_orientation_of(start_orientation, "Line"),
                         end_orientation_of(end_orientation, "Line"))
                 .with_speed(speed);
           }),
           py::arg("start"), py::arg("end"), py::arg("start_orientation") = py::none(),
           py::arg("end_orientation") = py::none(), py::arg("speed") = py::none(),
           "Args:\n"
           "    start: (3,) start point [m].\n"
           "    end: (3,) end point [m], at least 1e-9 m from start.\n"
           "    start_orientation: (3, 3) rotation or (4,) quaternion (x, y, z, w);\n"
           "        None: identity.\n"
           "    end_orientation: the same; None: start_orientation (constant orientation).\n"
           "    speed: process speed [m/s] the tool holds on this segment (ripple <= 1 %);\n"
           "        None: free (time-jerk optimal).\n\n"
           "Raises:\n    ValueError: non-finite or coincident points, a bad orientation or speed.");
  bind_segment(line);
  line.def("__repr__", [](const Line& x) {
    return "Line(start=" + list_text(x.start()) + ", end=" + list_text(x.end()) + ", " +
           orientations_text(x.start_orientation(), x.end_orientation()) + speed_text(x.speed()) +
           ")";
  });

  py::class_<Arc> arc(m, "Arc",
                      (std::string("A circular path segment in any plane of space, from start via a "
                                   "point to end [m], with the tool orientation slerped from "
                                   "start_orientation to end_orientation by arc length. ") +
                       kOrientationDoc)
                          .c_str());
  arc.def(py::init([](const ArrayLike& start, const ArrayLike& via, const ArrayLike& end,
                      const OptionalArray& start_orientation,
                      const OptionalArray& end_orientation, std::optional<double> speed) {
            return Arc(to_point(start, "Arc: start"), to_point(via, "Arc: via"),
                       to_point(end, "Arc: end"),
                       start_orientation_of(start_orientation, "Arc"),
                       end_orientation_of(end_orientation, "Arc"))
                .with_speed(speed);
          }),
          py::arg("start"), py::arg("via"), py::arg("end"), py::arg("start_orientation") = py::none(),
          py::arg("end_orientation") = py::none(), py::arg("speed") = py::none(),
          "The arc of the circle through three points that starts at start, passes via and ends "
          "at end.\n\n"
          "Args:\n"
          "    start, via, end: (3,) points [m], pairwise >= 1e-9 m apart, not collinear.\n"
          "    start_orientation: (3, 3) rotation or (4,) quaternion (x, y, z, w);\n"
           "        None: identity.\n"
          "    end_orientation: the same; None: start_orientation (constant orientation).\n"
          "    speed: process speed [m/s] the tool holds on this segment (as for Line).\n\n"
          "Raises:\n"
          "    ValueError: non-finite, coincident or collinear points, a bad orientation or "
          "speed.");
  arc.def_static(
      "from_center",
      [](const ArrayLike& center, const ArrayLike& axis, double angle, const ArrayLike& start,
         const OptionalArray& start_orientation, const OptionalArray& end_orientation,
         std::optional<double> speed) {
        return Arc::from_center(to_point(center, "Arc: center"), to_point(axis, "Arc: axis"), angle,
                                to_point(start, "Arc: start"),
                                start_orientation_of(start_orientation, "Arc"),
                                end_orientation_of(end_orientation, "Arc"))
            .with_speed(speed);
      },
      py::arg("center"), py::arg("axis"), py::arg("angle"), py::arg("start"),
      py::arg("start_orientation") = py::none(), py::arg("end_orientation") = py::none(),
      py::arg("speed") = py::none(),
      "The arc that rotates `start` by `angle` about the line through `center` along `axis`.\n\n"
      "Args:\n"
      "    center: (3,) any point of the rotation axis [m]; the circle's centre is its projection "
      "onto the plane through start normal to axis.\n"
      "    axis: (3,) rotation axis, any non-zero length (right-handed).\n"
      "    angle: swept angle [rad], 0 < |angle| < 2 pi; negative turns the other way (the stored "
      "axis is then flipped so that angle > 0).\n"
      "    start: (3,) first point [m], >= 1e-9 m off the axis.\n"
      "    start_orientation, end_orientation, speed: as for Arc().");
  bind_segment(arc);
  arc.def_property_readonly(
         "center", [](const Arc& x) { return Eigen::Vector3d(x.center()); },
         "(3,) centre of the circle [m].")
      .def_property_readonly(
          "axis", [](const Arc& x) { return Eigen::Vector3d(x.axis()); },
          "(3,) unit normal of the arc's plane; travel is a positive rotation about it.")
      .def_property_readonly(
          "via", [](const Arc& x) { return Eigen::Vector3d(x.via()); },
          "(3,) the via point given, or the arc's mid-point for from_center [m].")
      .def_property_readonly("radius", &Arc::radius, "Radius [m].")
      .def_property_readonly("angle", &Arc::angle, "Swept angle [rad], in (0, 2 pi).")
      .def("__repr__", [](const Arc& x) {
        return "Arc(start=" + list_text(x.start()) + ", via=" + list_text(x.via()) +
               ", end=" + list_text(x.end()) + ", " +
               orientations_text(x.start_orientation(), x.end_orientation()) +
               speed_text(x.speed()) + ")";
      });

  py::class_<Path>(m, "Path",
                   "A tangent-continuous chain of Line and Arc segments, parametrised by arc "
                   "length s [m] in [0, length].\n\n"
                   "Construction checks every junction (segments numbered from 1 in messages): "
                   "positions agree to 1e-9 m, tangents within 1 deg, orientations to 1e-9 rad. "
                   "Queries accept s within 1e-9 m of [0, length] (clamped); further out or NaN is "
                   "a ValueError. At a junction the later segment is used.")
      .def(py::init([](const SegmentIterable& segments) {
             if (py::isinstance<py::str>(segments) || !py::isinstance<py::iterable>(segments))
               argument_error("segments", "", "must be an iterable of timejerk.Line and "
                              "timejerk.Arc, "
                              "got ", short_repr(segments));
             std::vector<Segment> list;
             for (const py::handle item : segments) {
               if (py::isinstance<Line>(item))
                 list.emplace_back(item.cast<Line>());
               else if (py::isinstance<Arc>(item))
                 list.emplace_back(item.cast<Arc>());
               else
                 argument_error("segment", "", "", list.size() + 1, " (segments[", list.size(),
                                "]) must be a timejerk.Line or timejerk.Arc, got ",
                                short_repr(item));
             }
             py::gil_scoped_release release;
             return Path(std::move(list));
           }),
           py::arg("segments"),
           "Args:\n    segments: the Line and Arc segments in order of travel (at least one).\n\n"
           "Raises:\n    ValueError: no segment, or a junction that is not continuous, e.g. "
           "'between segments 2 and 3: tangent turns 37.2 deg (at most 1 deg allowed); insert "
           "an arc'.")
      .def_property_readonly("length", &Path::length, "Total arc length [m] (exact).")
      .def_property_readonly("segments", &Path::segments, "The segments, in order (copies).")
      .def_property_readonly(
          "segment_starts",
          [](const Path& p) {
            const auto starts = p.segment_starts();
            return py::array_t<double>(static_cast<py::ssize_t>(starts.size()), starts.data());
          },
          "(n,) arc length at which each segment begins [m] (the first is 0).")
      .def(
          "pose",
          [](const Path& p, const ArrayLike& s) {
            return vectorize(s, "s", {4, 4}, [&p](double v, double* out) {
              write_row_major(p.pose(v), out);
            });
          },
          py::arg("s"),
          "Homogeneous tool pose at arc length s [m]: rotation from the slerped orientation, "
          "translation = position(s) [m].\n\n"
          "s: a float -> (4, 4), or an array of shape S -> S + (4, 4).")
      .def(
          "position",
          [](const Path& p, const ArrayLike& s) {
            return vectorize(s, "s", {3}, [&p](double v, double* out) {
              write_row_major(p.position(v), out);
            });
          },
          py::arg("s"),
          "Tool position at arc length s [m].\n\n"
          "s: a float -> (3,), or an array of shape S -> S + (3,) [m].")
      .def(
          "tangent",
          [](const Path& p, const ArrayLike& s) {
            return vectorize(s, "s", {3}, [&p](double v, double* out) {
              write_row_major(p.tangent(v), out);
            });
          },
          py::arg("s"),
          "Unit direction of travel at arc length s [m].\n\n"
          "s: a float -> (3,), or an array of shape S -> S + (3,).")
      .def(
          "orientation",
          [](const Path& p, const ArrayLike& s) {
            return vectorize(s, "s", {4}, [&p](double v, double* out) {
              write_row_major(p.orientation(v).coeffs(), out);
            });
          },
          py::arg("s"),
          "Tool orientation at arc length s [m], quaternion (x, y, z, w).\n\n"
          "s: a float -> (4,), or an array of shape S -> S + (4,).")
      .def("__repr__", [](const Path& p) {
        std::string kinds;
        for (const auto& segment : p.segments())
          kinds += (kinds.empty() ? "" : ", ") +
                   std::string(std::holds_alternative<Line>(segment) ? "Line" : "Arc");
        return "<Path of " + std::to_string(p.segments().size()) + " segments (" + kinds +
               "), length " + number(p.length()) + " m>";
      });
}

// SCurve's docstrings.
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

}  // namespace

// Line, Arc and Path first, then SCurve (the stub lists classes in this order).
void bind_path(py::module_& m) {
  bind_cartesian_path(m);
  bind_scurve(m);
}

}  // namespace timejerk::bindings
