// Bad input (files, configuration, command line, logs): tier 2 of the house error style.
// Thrown at load time with a message naming the file, the key, the value and what was
// expected; caught at the command's edge and turned into exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace biped {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace biped
