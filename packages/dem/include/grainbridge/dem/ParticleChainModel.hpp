#pragma once
/// \file ParticleChainModel.hpp
/// \brief The DE chain module as a Thyra::ModelEvaluator.

#include <memory>

#include <Teuchos_ParameterList.hpp>

#include "grainbridge/core/MechanicsModelEvaluator.hpp"
#include "grainbridge/dem/ParticleChain.hpp"

namespace grainbridge::dem {

/// \brief Model evaluator of a 1D glued DE chain (seed eqs. 1-4) built from a scene's
/// "Discrete Elements" sublist; distributed over the ranks of \p comm.
class ParticleChainModel final : public MechanicsModelEvaluator {
 public:
  /// Validates \p deList (InputError naming the parameter) and builds the model.
  ParticleChainModel(Teuchos::ParameterList& deList, const RCP<const Comm>& comm);
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters() {
    return ParticleChain::getValidParameters();
  }
  const ParticleChain& chain() const { return *chain_; }

 private:
  ParticleChainModel(std::shared_ptr<const ParticleChain> chain, Teuchos::ParameterList& deList,
                     const RCP<const Comm>& comm);
  std::shared_ptr<const ParticleChain> chain_;
};

}  // namespace grainbridge::dem
