#pragma once
/// \file RefinementCriterionRegistry.hpp
/// \brief Every refinement criterion by its "Refinement -> Criterion" name.

#include <memory>
#include <string>

#include "grainbridge/core/Registry.hpp"
#include "grainbridge/coupling/RefinementCriterion.hpp"

namespace grainbridge::coupling {

/// Name -> (the criterion's entries of the Refinement list, factory from the validated list).
using RefinementCriterionRegistry = Registry<std::unique_ptr<RefinementCriterion>, const Teuchos::ParameterList&>;

/// The registry with every refinement criterion of grainbridge (filled once, on first use).
const RefinementCriterionRegistry& refinementCriterionRegistry();

/// Registers \p Criterion, built from the validated Refinement list, under \p name with its one
/// entry \p entry (a double, \p entryDoc); what every criterion's register<Name>() calls.
template <class Criterion>
void addSingleEntryCriterion(RefinementCriterionRegistry& registry, const std::string& name,
                             const std::string& description, const std::string& entry, double defaultValue,
                             const std::string& entryDoc) {
  registry.add(
      name, description,
      [=] {
        auto valid = Teuchos::rcp(new Teuchos::ParameterList("Refinement"));
        valid->set(entry, defaultValue, entryDoc);
        return Teuchos::RCP<const Teuchos::ParameterList>(valid);
      },
      [](const Teuchos::ParameterList& list) -> std::unique_ptr<RefinementCriterion> {
        return std::make_unique<Criterion>(list);
      });
}

}  // namespace grainbridge::coupling
