#include "grainbridge/solvers/ModelCommunicator.hpp"

#include <Teuchos_DefaultSerialComm.hpp>
#include <Thyra_SpmdVectorSpaceBase.hpp>

namespace grainbridge::solvers {

Teuchos::RCP<const Teuchos::Comm<Thyra::Ordinal>> communicatorOf(const Thyra::ModelEvaluator<double>& model) {
  auto spmd = Teuchos::rcp_dynamic_cast<const Thyra::SpmdVectorSpaceBase<double>>(model.get_x_space());
  if (nonnull(spmd) && nonnull(spmd->getComm())) return spmd->getComm();
  return Teuchos::rcp(new Teuchos::SerialComm<Thyra::Ordinal>());
}

int numRanksOf(const Thyra::ModelEvaluator<double>& model) { return communicatorOf(model)->getSize(); }

bool isModelRankZero(const Thyra::ModelEvaluator<double>& model) {
  return communicatorOf(model)->getRank() == 0;
}

}  // namespace grainbridge::solvers
