#pragma once
/// \file InputErrorOf.hpp
/// \brief The message of the InputError that a callable throws, for tests of refusals.

#include <string>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge::test {

/// Calls \p f and returns the what() of the InputError it throws, or "" if it throws none (any
/// other exception passes through, so a crash of another kind fails the test as itself).
template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace grainbridge::test
