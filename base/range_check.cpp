#include "base/range_check.h"

#include <cmath>
#include <sstream>

#include "base/input_error.h"

namespace biped {

void check_input(bool ok, const std::string& key, double value, const std::string& expected) {
  if (ok) return;
  std::ostringstream os;
  os << key << " = " << value << ": expected " << expected;
  throw InputError(os.str());
}

void check_range(const std::string& key, double value, double lo, double hi) {
  std::ostringstream r;
  r << "a number in [" << lo << ", " << hi << "]";
  check_input(std::isfinite(value) && value >= lo && value <= hi, key, value, r.str());
}

}  // namespace biped
