#include "grainbridge/dem/ParticleChainModel.hpp"

#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/dem/ParticleChainKernel.hpp"

namespace grainbridge::dem {
namespace {

std::shared_ptr<const ParticleChain> validatedChain(Teuchos::ParameterList& de) {
  validateAndSetDefaults(de, *ParticleChain::getValidParameters());
  return std::make_shared<const ParticleChain>(de);
}

}  // namespace

ParticleChainModel::ParticleChainModel(Teuchos::ParameterList& de, const RCP<const Comm>& comm)
    : ParticleChainModel(validatedChain(de), de, comm) {}

ParticleChainModel::ParticleChainModel(std::shared_ptr<const ParticleChain> chain,
                                       Teuchos::ParameterList& de, const RCP<const Comm>& comm)
    : MechanicsModelEvaluator(
          rcp(new ChainTopology(chain->numParticles(), comm)),
          std::make_shared<ParticleChainKernel>(chain),
          BoundaryConditionSet::create(de.sublist("Boundary Conditions"), chain->numParticles(),
                                       "Particles"),
          "DE chain"),
      chain_(std::move(chain)) {}

}  // namespace grainbridge::dem
