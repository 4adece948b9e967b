#pragma once
/// \file Errors.hpp
/// \brief The two kinds of failure a grainbridge run reports to its user.

#include <stdexcept>
#include <string>

namespace grainbridge {

/// \brief Bad input: a scene, parameter, mesh or time step that cannot be run.
///
/// The message names the parameter (with its sublist path) and the allowed range.
/// The driver exits with code 2 and writes no output that looks complete.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

/// \brief A run that started but had to stop: a bond that separated, a NaN in a state,
/// a Newton solve that did not converge. The driver exits with code 3.
class RunError : public std::runtime_error {
 public:
  explicit RunError(const std::string& what) : std::runtime_error(what) {}
};

/// Exit codes of the driver.
enum ExitCode : int { kExitSuccess = 0, kExitInputError = 2, kExitRunError = 3 };

}  // namespace grainbridge
