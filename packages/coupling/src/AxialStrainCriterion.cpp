/// \file AxialStrainCriterion.cpp
/// \brief Refinement criterion "Axial Strain": grains are needed where a bond or an element is
/// stretched or compressed beyond a threshold.

#include <algorithm>
#include <cmath>
#include <limits>

#include <Teuchos_CommHelpers.hpp>

#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/coupling/CellAxialStrains.hpp"
#include "grainbridge/coupling/RefinementCriterionRegistry.hpp"

namespace grainbridge::coupling {

namespace {

/// \brief |epsilon| >= Threshold, with epsilon = (u(c + 1) - u(c)) / (X(c + 1) - X(c)) the axial
/// strain of cell c (a bond of the chain, an element of the beam) from the axial displacements u
/// of its two points at reference positions X. Both modules are read: the ghost bonds of the
/// overlap carry the continuum's strain there (eqs. 25-27), and the elements beyond show it where
/// there are no grains yet, so the front can lie ahead of the window. The contact of a striking
/// body is not a bond and is left out. The front of a cell is its point nearer the continuum.
class AxialStrainCriterion final : public RefinementCriterion {
 public:
  explicit AxialStrainCriterion(const Teuchos::ParameterList& list) : threshold_(getGivenPositive(list, "Threshold")) {}

  double front(const CoupledModelEvaluator& model, const CoupledModelEvaluator::ModuleState& particles,
               const CoupledModelEvaluator::ModuleState& nodes, double) const override {
    const double sign = model.continuumSide().sign();
    double local = -std::numeric_limits<double>::infinity();
    for (const auto& [module, state] :
         {std::pair{&model.particleModule(), &particles}, {&model.continuumModule(), &nodes}})
      for (const CellAxialStrain& c : ownedCellAxialStrains(*module, *state->q))  // NaN (a contact) never holds
        if (std::abs(c.strain) >= threshold_) local = std::max({local, sign * c.xa, sign * c.xb});
    double global = local;
    Teuchos::reduceAll<int, double>(*model.particleModule().topology().comm(), Teuchos::REDUCE_MAX, local,
                                    Teuchos::outArg(global));
    return global;
  }

 private:
  double threshold_;
};

}  // namespace

void registerAxialStrainCriterion(RefinementCriterionRegistry& registry) {
  registry.add(
      "Axial Strain", "a bond or an element whose axial strain magnitude reaches Threshold",
      [] {
        auto valid = Teuchos::rcp(new Teuchos::ParameterList("Refinement"));
        valid->set("Threshold", 1.0e-3,
                   "Axial Strain: |strain| (> 0, required) from which a bond or an element needs grains");
        return Teuchos::RCP<const Teuchos::ParameterList>(valid);
      },
      [](const Teuchos::ParameterList& list) -> std::unique_ptr<RefinementCriterion> {
        return std::make_unique<AxialStrainCriterion>(list);
      });
}

}  // namespace grainbridge::coupling
