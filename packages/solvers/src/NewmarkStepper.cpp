/// \file NewmarkStepper.cpp
/// \brief Newmark's method, "Newmark" and "Trapezoid Rule".

#include <memory>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/solvers/NewmarkFamilyStepper.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"
#include "grainbridge/solvers/TimeStepControl.hpp"

namespace grainbridge::solvers {

namespace {

Teuchos::RCP<const Teuchos::ParameterList> newmarkParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Newmark"));
  TimeStepControl::addValidParameters(*valid, 1.0e-5, "dt in s (> 0); shrunk to fit t_end exactly", true);
  valid->set("Beta", 0.25, "Newmark beta, in (0, 0.5]");
  valid->set("Gamma", 0.5, "Newmark gamma, in [0.5, 1]");
  return valid;
}

/// Newmark (1959): default beta = 1/4, gamma = 1/2, average acceleration (the trapezoidal rule),
/// unconditionally stable and energy conserving for linear systems, order 2; gamma > 1/2
/// dissipates, order 1 (Hughes 1987, sec. 9.1).
NewmarkCoefficients coefficientsOf(const Teuchos::ParameterList& p) {
  NewmarkCoefficients c;
  c.beta = p.get<double>("Beta");
  c.gamma = p.get<double>("Gamma");
  requireInRange(p, "Beta", c.beta, 0.0, 0.5);
  requireInRange(p, "Gamma", c.gamma, 0.5, 1.0, true);
  return c;
}

}  // namespace

void registerNewmarkStepper(StepperRegistry& registry) {
  registry.add("Newmark", "implicit Newmark (Beta, Gamma), order 2 for Gamma = 1/2", newmarkParameters,
               [](const Teuchos::ParameterList& p) -> std::unique_ptr<Stepper> {
                 return std::make_unique<NewmarkFamilyStepper>(coefficientsOf(p));
               });
  // Piro's own TrapezoidRuleSolver needs a Piro::TransientDecorator model and is not used
  // (docs/solvers.md): the name selects Newmark with its fixed coefficients.
  registry.add("Trapezoid Rule", "Newmark with Beta = 1/4, Gamma = 1/2", newmarkParameters,
               [](const Teuchos::ParameterList& p) -> std::unique_ptr<Stepper> {
                 const NewmarkCoefficients c = coefficientsOf(p);
                 if (c.beta != 0.25 || c.gamma != 0.5)
                   throw InputError("\"" + p.name() + "\": the Trapezoid Rule is Newmark with Beta = 0.25 and "
                                    "Gamma = 0.5; use Solver Type Newmark for other values");
                 return std::make_unique<NewmarkFamilyStepper>(c);
               });
}

}  // namespace grainbridge::solvers
