#include "grainbridge/solvers/LinearSolverFactory.hpp"

#include <Stratimikos_DefaultLinearSolverBuilder.hpp>
#include <Teuchos_AbstractFactoryStd.hpp>
#include <Thyra_Ifpack2PreconditionerFactory.hpp>
#include <Tpetra_CrsMatrix.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/Types.hpp"

namespace grainbridge::solvers {

Teuchos::ParameterList defaultStratimikosParameters() {
  Teuchos::ParameterList pl("Stratimikos");
  pl.set("Linear Solver Type", "Amesos2");
  pl.set("Preconditioner Type", "None");
  return pl;
}

Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> createLinearSolveFactory(
    Teuchos::ParameterList& pl) {
  Stratimikos::DefaultLinearSolverBuilder builder;
  using Ifpack2Factory = Thyra::Ifpack2PreconditionerFactory<CrsMatrix>;
  builder.setPreconditioningStrategyFactory(
      Teuchos::abstractFactoryStd<Thyra::PreconditionerFactoryBase<double>, Ifpack2Factory>(),
      "Ifpack2");
  if (!pl.isParameter("Linear Solver Type")) pl.set("Linear Solver Type", "Amesos2");
  if (!pl.isParameter("Preconditioner Type")) pl.set("Preconditioner Type", "None");
  try {
    builder.setParameterList(Teuchos::rcp(new Teuchos::ParameterList(pl)));
    return builder.createLinearSolveStrategy("");
  } catch (const std::exception& e) {
    throw InputError("invalid \"" + pl.name() + "\" sublist:\n" + e.what());
  }
}

}  // namespace grainbridge::solvers
