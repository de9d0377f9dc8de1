#include "timejerk/optimize/method.hpp"

namespace timejerk {

std::string to_string(Method value) {
  switch (value) {
    case Method::uniform: return "uniform";
    case Method::pso: return "pso";
    case Method::hpso: return "hpso";
    case Method::sqp: return "sqp";
    case Method::hpso_sqp: return "hpso_sqp";
    case Method::knots: return "knots";
  }
  return "invalid";  // also ends the list of names the bindings accept (bind_swarm_options.cpp)
}

}  // namespace timejerk
