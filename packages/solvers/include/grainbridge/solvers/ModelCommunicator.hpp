#pragma once
/// \file ModelCommunicator.hpp
/// \brief The ranks a model lives on: the communicator of its x space, which need not be
/// MPI_COMM_WORLD (e.g. one model per rank on communicators split from it).

#include <Teuchos_Comm.hpp>
#include <Thyra_ModelEvaluator.hpp>

namespace grainbridge::solvers {

/// The communicator of \p model's x space (Thyra::SpmdVectorSpaceBase::getComm(), as for
/// Tpetra's spaces); a one-rank serial communicator if the space is not SPMD.
Teuchos::RCP<const Teuchos::Comm<Thyra::Ordinal>> communicatorOf(const Thyra::ModelEvaluator<double>& model);

/// The number of ranks of communicatorOf(\p model).
int numRanksOf(const Thyra::ModelEvaluator<double>& model);

/// Is this rank rank 0 of communicatorOf(\p model)? (The rank that prints for the model.)
bool isModelRankZero(const Thyra::ModelEvaluator<double>& model);

}  // namespace grainbridge::solvers
