// The one check every parameter and input goes through: a value outside what is allowed is an
// InputError naming the key and the value and saying what was expected.
#pragma once

#include <string>

namespace biped {

/// Throws InputError "KEY = VALUE: expected EXPECTED" unless `ok`.
void check_input(bool ok, const std::string& key, double value, const std::string& expected);
/// Throws InputError "KEY = VALUE: expected a number in [LO, HI]" unless VALUE is finite and
/// within [lo, hi].
void check_range(const std::string& key, double value, double lo, double hi);

}  // namespace biped
