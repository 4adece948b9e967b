/// \file StrainGradientCriterion.cpp
/// \brief Refinement criterion "Strain Gradient": grains are needed where the axial strain
/// changes on the scale of a few cells (a steep wave front, a localizing band), which a
/// continuum of smooth fields cannot carry (issue 15, criterion (c)).

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Tpetra_Import.hpp>
#include <Tpetra_MultiVector.hpp>

#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/coupling/CellAxialStrains.hpp"
#include "grainbridge/coupling/RefinementCriterionRegistry.hpp"

namespace grainbridge::coupling {

namespace {

/// \brief |epsilon_c - epsilon_{c-1}| / ((L_{c-1} + L_c) / 2) >= Gradient Threshold (1/m), for
/// every two neighbouring cells c - 1, c of one module (bonds of the chain, ghost bonds included;
/// elements of the beam), epsilon the cells' axial strains (CellAxialStrain) and L their lengths:
/// the difference quotient of the strain at the point the two cells share. A uniform strain, of
/// any size, has no gradient: unlike "Axial Strain", the criterion asks for grains where the
/// strain varies, not where it is large. The front of a pair is its outer point nearer the
/// continuum. A pair with a striking body's contact is left out. Cells of one rank need their
/// neighbour's strain across the rank boundary: imported (one cell per rank boundary).
class StrainGradientCriterion final : public RefinementCriterion {
 public:
  explicit StrainGradientCriterion(const Teuchos::ParameterList& list)
      : threshold_(getGivenPositive(list, "Gradient Threshold")) {}

  double front(const CoupledModelEvaluator& model, const CoupledModelEvaluator::ModuleState& particles,
               const CoupledModelEvaluator::ModuleState& nodes, double) const override {
    const double sign = model.continuumSide().sign();
    return frontOverModules(model, particles, nodes,
                            [&](const PhysicsModule& module, const Vector& q) { return moduleFront(module, q, sign); });
  }

 private:
  /// Collective over \p module's communicator.
  double moduleFront(const PhysicsModule& module, const Vector& q, double sign) const {
    const std::vector<CellAxialStrain> cells = ownedCellAxialStrains(module, q);
    // Each rank's cells (strain, X_a, X_b) and, as well, the cell before its first one.
    std::vector<GO> owned, wanted;
    for (const CellAxialStrain& c : cells) owned.push_back(static_cast<GO>(c.cell));
    for (const CellAxialStrain& c : cells) {
      const GO before = static_cast<GO>(c.cell) - 1;
      if (before >= 0 && !std::binary_search(owned.begin(), owned.end(), before)) wanted.push_back(before);
      wanted.push_back(static_cast<GO>(c.cell));
    }
    const auto comm = module.topology().comm();
    const Tpetra::global_size_t invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
    const auto ownedMap = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(owned), 0, comm));
    const auto wantedMap = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(wanted), 0, comm));
    MultiVector mine(ownedMap, 3), all(wantedMap, 3);
    {
      auto m = mine.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (size_t i = 0; i < cells.size(); ++i) {
        m(i, 0) = cells[i].strain;
        m(i, 1) = cells[i].xa;
        m(i, 2) = cells[i].xb;
      }
    }
    all.doImport(mine, Import(ownedMap, wantedMap), Tpetra::INSERT);  // collective
    auto w = all.getLocalViewHost(Tpetra::Access::ReadOnly);
    double front = -std::numeric_limits<double>::infinity();
    for (const CellAxialStrain& c : cells) {
      const LO before = wantedMap->getLocalElement(static_cast<GO>(c.cell) - 1);
      if (before == Teuchos::OrdinalTraits<LO>::invalid()) continue;  // the module's first cell
      const double e0 = w(before, 0), x0 = w(before, 1), l0 = w(before, 2) - w(before, 1);
      const double gradient = std::abs(c.strain - e0) / (0.5 * (l0 + (c.xb - c.xa)));
      if (gradient >= threshold_) front = std::max({front, sign * x0, sign * c.xb});  // NaN never holds
    }
    return front;
  }

  double threshold_;
};

}  // namespace

void registerStrainGradientCriterion(RefinementCriterionRegistry& registry) {
  addSingleEntryCriterion<StrainGradientCriterion>(
      registry, "Strain Gradient", "two neighbouring bonds or elements whose axial strains differ by Gradient Threshold per metre", "Gradient Threshold", 1.0,
      "Strain Gradient: |strain difference| / mean length of two neighbouring cells, in 1/m (> 0, required), from which they need grains");
}

}  // namespace grainbridge::coupling
