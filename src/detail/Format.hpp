#pragma once

#include <sstream>
#include <string>

namespace stp::detail {

/// `value` in fixed notation with `decimals` digits after the point, for messages ("12.5 m").
inline std::string fixedDecimals(double value, int decimals = 1) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

}  // namespace stp::detail
