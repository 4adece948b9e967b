#pragma once
/// \file CouplingStrategyRegistry.hpp
/// \brief Every coupling strategy by its "Coupling -> Strategy" name.

#include <memory>

#include "grainbridge/core/Registry.hpp"
#include "grainbridge/coupling/CouplingStrategy.hpp"

namespace grainbridge::coupling {

/// Name -> (the strategy's own sublists of Coupling, factory from the validated Coupling list).
/// Sublists two strategies share (Energy Partition) are declared by both, identically.
using CouplingStrategyRegistry = Registry<std::unique_ptr<CouplingStrategy>, Teuchos::ParameterList&>;

/// The registry with every coupling strategy of grainbridge (filled once, on first use).
const CouplingStrategyRegistry& couplingStrategyRegistry();

}  // namespace grainbridge::coupling
