#pragma once
/// \file ModelCommunicator.hpp
/// \brief The communicator a model evaluator's unknowns live on (not the world's: a model may
/// be built on a sub-communicator).

#include <Teuchos_Comm.hpp>
#include <Thyra_OperatorVectorTypes.hpp>
#include <Teuchos_RCP.hpp>
#include <Thyra_ModelEvaluator.hpp>

namespace grainbridge::solvers {

/// The communicator of \p model's x space (an SPMD space), or a serial one if it has none.
Teuchos::RCP<const Teuchos::Comm<Thyra::Ordinal>> communicatorOf(const Thyra::ModelEvaluator<double>& model);
/// This process's rank in communicatorOf(model).
int rankOf(const Thyra::ModelEvaluator<double>& model);
/// The size of communicatorOf(model).
int numRanksOf(const Thyra::ModelEvaluator<double>& model);

}  // namespace grainbridge::solvers
