/// \file GeneralizedAlphaStepper.cpp
/// \brief The generalized-alpha method (Chung & Hulbert 1993), "Generalized Alpha".

#include <memory>

#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/solvers/NewmarkFamilyStepper.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"
#include "grainbridge/solvers/TimeStepControl.hpp"

namespace grainbridge::solvers {

namespace {

Teuchos::RCP<const Teuchos::ParameterList> generalizedAlphaParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Generalized Alpha"));
  TimeStepControl::addValidParameters(*valid, 1.0e-5, "dt in s (> 0); shrunk to fit t_end exactly", true);
  valid->set("Spectral Radius", 0.8,
             "rho_inf in [0, 1]: the amplification of the highest frequencies (omega dt -> infinity); "
             "1 dissipates nothing (the trapezoidal rule), 0 annihilates them in one step");
  return valid;
}

/// Chung & Hulbert (1993), eqs. 25 and 17: with rho_inf the spectral radius at infinity,
///   alpha_m = (2 rho_inf - 1) / (rho_inf + 1),  alpha_f = rho_inf / (rho_inf + 1),
///   gamma = 1/2 - alpha_m + alpha_f,  beta = (1 - alpha_m + alpha_f)^2 / 4:
/// second order, unconditionally stable, high-frequency dissipation with the least low-frequency
/// error for the given rho_inf. The step is M a_{n+1-alpha_m} + f_int(x_{n+1-alpha_f}) =
/// f_ext(t_{n+1-alpha_f}) (NewmarkFamilyStepModel).
NewmarkCoefficients coefficientsOf(const Teuchos::ParameterList& p) {
  const double rho = p.get<double>("Spectral Radius");
  requireInRange(p, "Spectral Radius", rho, 0.0, 1.0, true);
  NewmarkCoefficients c;
  c.alphaM = (2.0 * rho - 1.0) / (rho + 1.0);
  c.alphaF = rho / (rho + 1.0);
  c.gamma = 0.5 - c.alphaM + c.alphaF;
  c.beta = 0.25 * (1.0 - c.alphaM + c.alphaF) * (1.0 - c.alphaM + c.alphaF);
  return c;
}

}  // namespace

void registerGeneralizedAlphaStepper(StepperRegistry& registry) {
  registry.add("Generalized Alpha", "implicit generalized-alpha (Spectral Radius), order 2", generalizedAlphaParameters,
               [](const Teuchos::ParameterList& p) -> std::unique_ptr<Stepper> {
                 return std::make_unique<NewmarkFamilyStepper>(coefficientsOf(p));
               });
}

}  // namespace grainbridge::solvers
