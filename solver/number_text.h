#pragma once
// Numbers in messages: the shortest text of a value to a given number of significant digits
// (12 by default, enough to tell a user's 1e4 from 10000.000001), as std::ostream prints them.
#include <sstream>
#include <string>

namespace ringtire {

inline std::string number_text(double v, int significant_digits = 12) {
  std::ostringstream os;
  os.precision(significant_digits);
  os << v;
  return os.str();
}

}  // namespace ringtire
