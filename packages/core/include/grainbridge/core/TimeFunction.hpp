#pragma once
/// \file TimeFunction.hpp
/// \brief Scalar functions of time for prescribed displacements and applied loads.

#include <memory>
#include <string>

#include <Teuchos_ParameterList.hpp>

namespace grainbridge {

/// \brief A scalar function g(t) with its first two derivatives.
///
/// Prescribed dofs need g, g' and g'' (velocity and acceleration enter the kinetic energy and the
/// inertia of a consistent mass matrix); loads need g only. Every function is exact in closed
/// form, so that the time integrators see no interpolation error from the boundary data.
///
/// Scene syntax (sublist "Function"):
///  - Type = "Constant": g = Value.
///  - Type = "Ramp": g = Value * min(t / Ramp Time, 1), linear from 0 (load or displacement
///    stepping in static runs, where t is the pseudo-time).
///  - Type = "Smooth Ramp": g = Value * s(t / Ramp Time) with s the C^2 quintic
///    10 s^3 - 15 s^4 + 6 s^5 (no acceleration jump, for dynamics).
///  - Type = "Sine": g = Value * sin(2 pi Frequency t + Phase).
///  - Type = "Half Sine Pulse": g = Value * sin(pi t / Duration) for t < Duration, else 0.
class TimeFunction {
 public:
  virtual ~TimeFunction() = default;
  virtual double value(double t) const = 0;
  virtual double rate(double t) const = 0;
  virtual double acceleration(double t) const = 0;

  /// Builds a function from its "Function" sublist, validating it (InputError on bad input).
  static std::shared_ptr<const TimeFunction> create(Teuchos::ParameterList& functionList);

  /// The valid parameters of a "Function" sublist, with defaults and documentation.
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();
};

}  // namespace grainbridge
