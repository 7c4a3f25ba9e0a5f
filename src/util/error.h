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

// A parameter's value refused. Each caller knows the parameter by its own
// name (the vlf command by its flag, a VTK filter by its property), so the
// core gives its name in the core's API ("resolution", "elementSize") and the
// problem apart: what() is "resolution 0: must be between 1 and 8192", and
// namedAs("--resolution") the same with the caller's name.
class ParameterError : public InputError {
public:
  ParameterError(std::string parameter, std::string problem)
      : InputError(parameter + " " + problem), parameter_(std::move(parameter)), problem_(std::move(problem)) {}
  const std::string& parameter() const { return parameter_; }
  std::string namedAs(const std::string& name) const { return name + " " + problem_; }

private:
  std::string parameter_, problem_;
};

} // namespace vlf
