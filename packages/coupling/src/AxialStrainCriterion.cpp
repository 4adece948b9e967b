/// \file AxialStrainCriterion.cpp
/// \brief Refinement criterion "Axial Strain": grains are needed where a bond or an element is
/// stretched or compressed beyond a threshold.

#include <algorithm>
#include <cmath>
#include <limits>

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
    return frontOverModules(model, particles, nodes, [&](const PhysicsModule& module, const Vector& q) {
      double front = -std::numeric_limits<double>::infinity();
      for (const CellAxialStrain& c : ownedCellAxialStrains(module, q))  // NaN (a contact) never holds
        if (std::abs(c.strain) >= threshold_) front = std::max({front, sign * c.xa, sign * c.xb});
      return front;
    });
  }

 private:
  double threshold_;
};

}  // namespace

void registerAxialStrainCriterion(RefinementCriterionRegistry& registry) {
  addSingleEntryCriterion<AxialStrainCriterion>(
      registry, "Axial Strain", "a bond or an element whose axial strain magnitude reaches Threshold", "Threshold", 1.0e-3,
      "Axial Strain: |strain| (> 0, required) from which a bond or an element needs grains");
}

}  // namespace grainbridge::coupling
