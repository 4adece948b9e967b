#include "grainbridge/coupling/InterfaceCoupling.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/CouplingStrategyRegistry.hpp"
#include "grainbridge/coupling/PartitionWeights.hpp"
#include "grainbridge/coupling/SparseOperators.hpp"

namespace grainbridge::coupling {

CouplingLayout InterfaceCoupling::layout(const CoupledGeometry& g) const {
  if (g.particleX.empty() || g.nodeX.size() < 2)
    throw InputError("Coupling -> Strategy \"Interface\" needs particles and at least one element");
  // On the Right the mesh starts at the last particle; on the Left (ContinuumSide) it ends at the
  // first one: the particle at the chain's end and the node at the mesh's start in s = sign x.
  const bool right = side_.sign() > 0;
  const size_t np = g.particleX.size(), nn = g.nodeX.size();
  const size_t tip = right ? np - 1 : 0, node = right ? 0 : nn - 1;
  const double xLast = g.particleX[tip], x0 = g.nodeX[node];
  const double spacing = np > 1 ? std::abs(xLast - g.particleX[right ? np - 2 : 1]) : std::abs(g.nodeX[1] - g.nodeX[0]);
  if (std::abs(x0 - xLast) > 1e-9 * std::abs(spacing)) {
    std::ostringstream os;
    os << "Coupling -> Strategy \"Interface\": the mesh must " << (right ? "start" : "end") << " at the "
       << (right ? "last" : "first") << " particle (x = " << xLast << " m), but node " << node << " is at x = " << x0
       << " m; set \"Micropolar Continuum -> Mesh -> " << (right ? "Start" : "End") << "\" (or the "
       << (right ? "first" : "last") << " of its \"Node Coordinates\") to " << xLast << " m";
    throw InputError(os.str());
  }
  CouplingLayout layout;
  layout.ghostParticle.assign(g.particleX.size(), 0);
  layout.drivenNode.assign(g.nodeX.size(), 0);
  layout.drivenNode[node] = 1;
  const RCP<const Map> rows = selectedPointDofs(*g.nodeDofMap, layout.drivenNode);
  auto tie = rcp(new CrsMatrix(rows, 1));
  const GO last = static_cast<GO>(tip) * kDofsPerPoint;
  for (size_t i = 0; i < rows->getNodeNumElements(); ++i) {
    const GO row = rows->getGlobalElement(static_cast<LO>(i));
    const GO col = last + row % kDofsPerPoint;
    const double one = 1.0;
    tie->insertGlobalValues(row, Teuchos::ArrayView<const GO>(&col, 1),
                            Teuchos::ArrayView<const double>(&one, 1));
  }
  tie->fillComplete(g.particleDofMap, rows);
  layout.nodeOperator = tie;
  layout.weights = PartitionWeights::unweighted(g.particleX.size(), g.nodeX.size());
  return layout;
}

void registerInterfaceCoupling(CouplingStrategyRegistry& registry) {
  registry.add(
      "Interface", "the last particle is the first node: no overlap",
      [] { return Teuchos::RCP<const Teuchos::ParameterList>(Teuchos::rcp(new Teuchos::ParameterList("Coupling"))); },
      [](Teuchos::ParameterList& coupling) -> std::unique_ptr<CouplingStrategy> {
        return std::make_unique<InterfaceCoupling>(ContinuumSide::read(coupling));
      });
}

}  // namespace grainbridge::coupling
