#pragma once
/// \file StepperRegistry.hpp
/// \brief Every time stepper by its Solver Type name ("Central Difference", "Newmark", ...).

#include <memory>

#include "grainbridge/core/Registry.hpp"
#include "grainbridge/solvers/Stepper.hpp"

namespace grainbridge::solvers {

/// Name -> (valid parameters of the scene's Piro -> <name> sublist, factory). The factory gets
/// that sublist, validated (defaults set) against the entry's valid parameters, which include
/// TimeStepControl's.
using StepperRegistry = Registry<std::unique_ptr<Stepper>, const Teuchos::ParameterList&>;

/// The registry with every stepper of grainbridge (filled once, on first use).
const StepperRegistry& stepperRegistry();

}  // namespace grainbridge::solvers
