#include "grainbridge/coupling/BridgingScaleCoupling.hpp"

#include <algorithm>
#include <memory>

#include "grainbridge/coupling/BridgingScaleProjection.hpp"
#include "grainbridge/coupling/CouplingStrategyRegistry.hpp"
#include "grainbridge/coupling/GhostParticleInterpolation.hpp"
#include "grainbridge/coupling/PartitionWeights.hpp"

namespace grainbridge::coupling {

BridgingScaleCoupling::BridgingScaleCoupling(Teuchos::ParameterList& coupling)
    : regions_(coupling.sublist("Regions"), ContinuumSide::read(coupling)) {
  // Validated (and defaults filled in) here, instantiated once the nodes are known.
  // (The interval does not matter for validation; B-tilde may be empty, b = c.)
  EnergyPartition::create(coupling.sublist("Energy Partition"), 0.0, 1.0);
  partitionList_ = coupling.sublist("Energy Partition");
}

CouplingLayout BridgingScaleCoupling::layout(const CoupledGeometry& g) const {
  const OverlapRegions::Roles roles = regions_.classify(g.particleX, g.nodeX);
  CouplingLayout layout;
  layout.ghostParticle.assign(g.particleX.size(), 0);
  layout.drivenNode.assign(g.nodeX.size(), 0);
  for (long long p : roles.ghostParticles) layout.ghostParticle[static_cast<size_t>(p)] = 1;
  for (long long a : roles.prescribedNodes) layout.drivenNode[static_cast<size_t>(a)] = 1;
  // Eqs. (25)-(27): Q-hat = N_QD D + N_QD-hat D-hat, one operator on all FE dofs.
  layout.ghostOperator =
      GhostParticleInterpolation(roles.ghostParticles, g.particleX, g.particleDofMap, g.nodeX,
                                 g.nodeDofMap)
          .matrix();
  if (!roles.prescribedNodes.empty())
    layout.nodeOperator = BridgingScaleProjection(roles.prescribedNodes, roles.projectionParticles,
                                                  g.particleX, g.particleMass, g.particleDofMap,
                                                  g.nodeX, g.nodeDofMap)
                              .matrix();
  // The handshake damping's band (FineScaleDamping): the free particles of B-hat, whose motion
  // the prescribed nodes follow; its profile rises from a (DE side) to b (the first ghosts), in
  // either orientation.
  layout.dampingBand = {roles.projectionParticles, roles.prescribedNodes, regions_.prescribedStart(),
                        regions_.ghostStart()};
  if (roles.prescribedNodes.empty()) layout.dampingBand = {};
  // b' = the first node past b toward the continuum (or c): compared in s = sign x (ContinuumSide).
  const ContinuumSide& side = regions_.side();
  const long long nn = static_cast<long long>(g.nodeX.size());
  double bPrime = regions_.ghostStart();
  for (long long k = 0; k < nn; ++k) {
    const double x = g.nodeX[static_cast<size_t>(side.inSOrder(k, nn))];
    if (side.s(x) > side.s(regions_.ghostStart())) {
      bPrime = side.s(std::min(side.s(x), side.s(regions_.ghostEnd())));
      break;
    }
  }
  Teuchos::ParameterList partitionList = partitionList_;
  const double c = regions_.ghostEnd();
  // No free node inside the ghost overlap: the energy passes from particles to continuum at c.
  const EnergyPartition partition =
      side.s(c) > side.s(bPrime)
          ? EnergyPartition::create(partitionList, bPrime, c)
          : EnergyPartition(EnergyPartition::Ramp::Linear, c, c + side.sign() * 1e-12 * std::max(1e-3, std::abs(c)));
  layout.weights = PartitionWeights::compute(partition, g.particleX, g.nodeX);
  // The partition lives on [b', c]: B-hat^h (x <= b) is counted by the particles alone, its
  // nodes following them.
  return layout;
}

void registerBridgingScaleCoupling(CouplingStrategyRegistry& registry) {
  registry.add(
      "Bridging Scale", "ghost particles driven by the continuum, the bridging-scale projection and the energy partition (seed eqs. 23-29)",
      [] {
        auto valid = Teuchos::rcp(new Teuchos::ParameterList("Coupling"));
        valid->sublist("Regions", false, "Bridging Scale: the regions of Fig. 4")
            .setParameters(*OverlapRegions::getValidParameters());
        valid->sublist("Energy Partition", false, "Bridging Scale, Arlequin: w_DE across the overlap")
            .setParameters(*EnergyPartition::getValidParameters());
        return Teuchos::RCP<const Teuchos::ParameterList>(valid);
      },
      [](Teuchos::ParameterList& coupling) -> std::unique_ptr<CouplingStrategy> {
        return std::make_unique<BridgingScaleCoupling>(coupling);
      });
}

}  // namespace grainbridge::coupling
