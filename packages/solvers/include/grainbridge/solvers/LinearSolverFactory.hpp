#pragma once
/// \file LinearSolverFactory.hpp
/// \brief Stratimikos linear solvers for Tpetra matrices.

#include <Teuchos_ParameterList.hpp>
#include <Thyra_LinearOpWithSolveFactoryBase.hpp>

namespace grainbridge::solvers {

/// \brief Builds a linear-solve factory from a "Stratimikos" parameter list.
///
/// Debian's Stratimikos registers Amesos2, Belos, Amesos and AztecOO solvers and the Epetra-only
/// ML and Ifpack preconditioners; we add Thyra::Ifpack2PreconditionerFactory ("Ifpack2") so that
/// Belos can be preconditioned on Tpetra matrices. The default is a direct solve with Amesos2
/// (KLU2). Invalid entries are an InputError naming the parameter.
Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> createLinearSolveFactory(
    Teuchos::ParameterList& stratimikosList);

/// The default "Stratimikos" list: Amesos2 / KLU2, no preconditioner.
Teuchos::ParameterList defaultStratimikosParameters();

}  // namespace grainbridge::solvers
