#include "timejerk/method.hpp"

namespace timejerk {

std::string to_string(Method value) {
  switch (value) {
    case Method::uniform: return "uniform";
    case Method::pso: return "pso";
    case Method::hpso: return "hpso";
  }
  return "invalid";  // also ends the list of names the bindings accept (bind_swarm_options.cpp)
}

}  // namespace timejerk
