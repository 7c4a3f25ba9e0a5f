#pragma once
#include <stdexcept>
#include <string>

namespace vlf {

// A problem with what the user gave us (a file, a value, an option). The
// message names the input and the problem; the command exits with status 2.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace vlf
