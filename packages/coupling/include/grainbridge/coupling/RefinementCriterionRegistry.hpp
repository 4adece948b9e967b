#pragma once
/// \file RefinementCriterionRegistry.hpp
/// \brief Every refinement criterion by its "Refinement -> Criterion" name.

#include <memory>

#include "grainbridge/core/Registry.hpp"
#include "grainbridge/coupling/RefinementCriterion.hpp"

namespace grainbridge::coupling {

/// Name -> (the criterion's entries of the Refinement list, factory from the validated list).
using RefinementCriterionRegistry = Registry<std::unique_ptr<RefinementCriterion>, const Teuchos::ParameterList&>;

/// The registry with every refinement criterion of grainbridge (filled once, on first use).
const RefinementCriterionRegistry& refinementCriterionRegistry();

}  // namespace grainbridge::coupling
