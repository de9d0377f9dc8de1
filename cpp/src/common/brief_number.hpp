// Private to the path sources: numbers for error messages, shortened ("0.001", "37.2", "1e-09")
// where the 17 digits of concat() would bury the point.
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

namespace timejerk::detail {

/// `x` with `digits` significant digits.
inline std::string brief(double x, int digits = 3) {
  std::ostringstream out;
  out << std::setprecision(digits) << x;
  return out.str();
}

}  // namespace timejerk::detail
