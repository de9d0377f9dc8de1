// Error types of timejerk.
//
// Two kinds, as in the Python API:
// - malformed input (wrong shape, NaN, non-positive limit, unknown name): std::invalid_argument,
//   which pybind11 turns into ValueError; the message names the argument and the value.
// - a well-formed but impossible request (pose out of reach, IK branch jump): timejerk::Error
//   and its subclasses, bound as timejerk.Error / timejerk.UnreachableError.
#pragma once

#include <charconv>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace timejerk {

/// A well-formed request that cannot be satisfied.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A pose (or a path point) that the robot cannot reach, or reach without a branch jump.
/// The indices say where (-1: not known or not applicable), so that callers map them to their
/// own names (a task file's keys) without reading the message.
class UnreachableError : public Error {
 public:
  using Error::Error;
  UnreachableError(const std::string& message, int waypoint, int joint, int segment)
      : Error(message), waypoint(waypoint), joint(joint), segment(segment) {}
  int waypoint = -1;  ///< 0-based waypoint index
  int joint = -1;     ///< 0-based joint index
  int segment = -1;   ///< 0-based index of the path segment holding the waypoint
};

/// A process speed (Segment::speed) that the joint limits cannot hold on its segment, or that
/// cannot be reached from rest (a process segment that starts or ends a path at rest needs a
/// lead-in / lead-out segment). The message names the segment and the first point that fails.
class ProcessSpeedError : public Error {
 public:
  ProcessSpeedError(const std::string& message, int segment, double arc_length, int joint)
      : Error(message), segment(segment), arc_length(arc_length), joint(joint) {}
  int segment = -1;         ///< 0-based index of the process segment
  double arc_length = 0.0;  ///< arc length along the path of the first failing point [m]
  int joint = -1;           ///< 0-based joint that fails there (-1: none, e.g. a rest start)
};

/// A moving start or end state that no trajectory can take (beyond the paper, which starts and
/// ends at rest): e.g. a Cartesian task whose start state moves the tool across its path.
/// Bound as timejerk.BoundaryStateError, with the fields of its Python constructor.
class BoundaryStateError : public Error {
 public:
  BoundaryStateError(const std::string& message, std::string end, int joint,
                     std::string quantity, double value, double limit)
      : Error(message), end(std::move(end)), joint(joint), quantity(std::move(quantity)),
        value(value), limit(limit) {}
  std::string end;       ///< "start" or "end"
  int joint = -1;        ///< 0-based joint, -1: over all joints (the tool's motion)
  /// "velocity", ..., "path deviation" ([m/s] across the path), "path deviation
  /// acceleration" ([m] the least deviation any motion within the limits incurs from the
  /// state's acceleration across the path; limit: the tolerance)
  std::string quantity;
  double value = 0.0;    ///< the state's value in the unit of `quantity`
  double limit = 0.0;    ///< what it may reach; value exceeds it
};

/// Malformed input (ValueError in Python, timejerk.ArgumentError): what() is
/// `context + argument + element + " " + reason`, e.g. "Line: " "start" "[1]" " must be finite,
/// got nan". The parts are kept, so callers re-key the argument without parsing the message.
class ArgumentError : public std::invalid_argument {
 public:
  ArgumentError(std::string context, std::string argument, std::string element,
                std::string reason, int segment = -1);
  /// The same error with a message of its own (the parts unchanged).
  ArgumentError(const std::string& message, const ArgumentError& parts);
  const std::string& argument() const { return argument_; }  ///< "start", "vmax", "particles"
  const std::string& element() const { return element_; }    ///< "", "[3]", "[1, 0]"
  const std::string& reason() const { return reason_; }      ///< "must be finite, got nan"
  int segment() const { return segment_; }  ///< 0-based path segment it concerns, or -1

 private:
  std::string argument_, element_, reason_;
  int segment_ = -1;
};

namespace detail {
// Doubles print in their shortest round-trip form (0.51, not 0.51000000000000001).
template <typename T>
void append(std::ostringstream& out, const T& part) {
  if constexpr (std::is_floating_point_v<T>) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, static_cast<double>(part));
    out.write(buffer, result.ptr - buffer);
  } else {
    out << part;
  }
}
}  // namespace detail

/// Build a message from streamable parts: `concat("dt[", i, "] must be > 0, got ", v)`.
template <typename... Parts>
std::string concat(const Parts&... parts) {
  std::ostringstream out;
  (detail::append(out, parts), ...);
  return out.str();
}

/// Throw ArgumentError for `name`, which may start with a context ending in ": " ("Arc: via"
/// is argument "via" in context "Arc: "): the message is `name element reason...`.
[[noreturn]] void throw_argument_error(const std::string& name, const std::string& element,
                                       const std::string& reason);
template <typename... Parts>
[[noreturn]] void argument_error(const std::string& name, const std::string& element,
                                 const Parts&... reason) {
  throw_argument_error(name, element, concat(reason...));
}

/// Throw ArgumentError for `name` with the message "name: reason..." (a problem found inside the
/// value, e.g. "source: joint 'x' has ...").
template <typename... Parts>
[[noreturn]] void argument_error_in(const std::string& name, const Parts&... reason) {
  const std::string r = concat(reason...);
  throw ArgumentError(concat(name, ": ", r), ArgumentError("", name, "", r));
}

/// Throw ArgumentError for `argument` whose message is `parts...` as written (a sentence that
/// does not start with the argument's name).
template <typename... Parts>
[[noreturn]] void argument_message(const std::string& argument, const Parts&... parts) {
  const std::string m = concat(parts...);
  throw ArgumentError(m, ArgumentError("", argument, "", m));
}

/// Throw std::invalid_argument (ValueError in Python) with a message built from `parts`.
template <typename... Parts>
[[noreturn]] void invalid_argument(const Parts&... parts) {
  throw std::invalid_argument(concat(parts...));
}

}  // namespace timejerk
