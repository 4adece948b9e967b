#include "grainbridge/solvers/LinearSolverFactory.hpp"

#include <Stratimikos_DefaultLinearSolverBuilder.hpp>
#include <Teuchos_AbstractFactoryStd.hpp>
#include <Tpetra_CrsMatrix.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/solvers/ReusingIfpack2Factory.hpp"

namespace grainbridge::solvers {

Teuchos::ParameterList defaultStratimikosParameters(int numRanks) {
  Teuchos::ParameterList pl("Stratimikos");
  pl.set("Linear Solver Type", "Belos");
  pl.set("Preconditioner Type", "Ifpack2");
  Teuchos::ParameterList& ifpack2 = pl.sublist("Preconditioner Types").sublist("Ifpack2");
  // One default for every rank count (issue 16 asked for KLU2 on one rank; measured 2026-12-17,
  // docs/solvers.md: KLU2 alone, and Belos preconditioned by KLU2 through Ifpack2, both broke
  // tests that the banded incomplete LU passes, so the switch waits for that to be understood).
  (void)numRanks;
  ifpack2.set("Prec Type", "RILUK");
  // Level 4 covers the band of a block-tridiagonal chain matrix: exact LU on one rank.
  ifpack2.sublist("Ifpack2 Settings").set("fact: iluk level-of-fill", 4);
  Teuchos::ParameterList& belos = pl.sublist("Linear Solver Types").sublist("Belos");
  belos.set("Solver Type", "Block GMRES");
  Teuchos::ParameterList& gmres = belos.sublist("Solver Types").sublist("Block GMRES");
  gmres.set("Convergence Tolerance", 1.0e-14);
  gmres.set("Num Blocks", 200);
  gmres.set("Maximum Iterations", 2000);
  return pl;
}

Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> createLinearSolveFactory(
    Teuchos::ParameterList& pl, int numRanks) {
  Stratimikos::DefaultLinearSolverBuilder builder;
  // Thyra's Ifpack2 factory, keeping the symbolic set-up while W keeps its pattern.
  builder.setPreconditioningStrategyFactory(
      Teuchos::abstractFactoryStd<Thyra::PreconditionerFactoryBase<double>, ReusingIfpack2Factory>(), "Ifpack2");
  if (!pl.isParameter("Linear Solver Type")) {
    Teuchos::ParameterList defaults = defaultStratimikosParameters(numRanks);
    defaults.setParameters(pl);
    pl.setParameters(defaults);
  }
  // Stratimikos also offers Amesos and AztecOO, but they take Epetra operators only, and every
  // grainbridge model is Tpetra: they failed on every run with raw Trilinos text (issue 17).
  const std::string type = pl.get<std::string>("Linear Solver Type");
  if (type == "Amesos" || type == "AztecOO")
    throw InputError("\"" + pl.name() + "->Linear Solver Type\" = " + type +
                     " is not allowed: it solves Epetra matrices only and grainbridge's are Tpetra; "
                     "allowed: Belos (the default, iterative, any number of ranks) or Amesos2 (direct, 1 rank)");
  if (numRanks > 1 && type == "Amesos2")
    throw InputError("\"" + pl.name() + "->Linear Solver Type\" = Amesos2 is not allowed on " +
                     std::to_string(numRanks) +
                     " ranks: Debian's Trilinos 13.2 Amesos2 (KLU2) returns wrong solutions for "
                     "distributed matrices (docs/solvers.md); use Belos (the default) or 1 rank");
  if (pl.get<std::string>("Linear Solver Type") == "Amesos2") {
    // Our W keeps its sparsity pattern for the whole run, so the symbolic factorization (the
    // fill-reducing ordering) of the first Newton iteration serves every later one; KLU2 still
    // pivots in each numeric factorization. Thyra's default repeats the symbolic phase each time.
    Teuchos::ParameterList& amesos2 = pl.sublist("Linear Solver Types").sublist("Amesos2");
    if (!amesos2.isParameter("Refactorization Policy"))
      amesos2.set("Refactorization Policy", "NoPivotOnRefactorization");
  }
  try {
    builder.setParameterList(Teuchos::rcp(new Teuchos::ParameterList(pl)));
    return builder.createLinearSolveStrategy("");
  } catch (const std::exception& e) {
    throw InputError("invalid \"" + pl.name() + "\" sublist:\n" + e.what());
  }
}

}  // namespace grainbridge::solvers
