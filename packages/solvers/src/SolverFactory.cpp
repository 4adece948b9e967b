#include "grainbridge/solvers/SolverFactory.hpp"

#include <Piro_SolverFactory.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/solvers/CentralDifferenceSolver.hpp"
#include "grainbridge/solvers/LinearSolverFactory.hpp"
#include "grainbridge/solvers/LoadSteppingSolver.hpp"
#include "grainbridge/solvers/ModelCommunicator.hpp"
#include "grainbridge/solvers/NewmarkSolver.hpp"
#include "grainbridge/solvers/NewtonConvergenceTest.hpp"

namespace grainbridge::solvers {

Teuchos::RCP<const Teuchos::ParameterList> SolverFactory::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Piro"));
  Teuchos::setStringToIntegralParameter<int>(
      "Solver Type", "NOX", "Static (NOX) or transient solver",
      Teuchos::tuple<std::string>("NOX", "Central Difference", "Velocity Verlet", "Newmark",
                                  "Trapezoid Rule", "LOCA", "Rythmos"),
      valid.get());
  valid->sublist("NOX", false, "NOX parameters (passed to NOX)").disableRecursiveValidation();
  valid->sublist("LOCA", false, "LOCA parameters (passed to Piro)").disableRecursiveValidation();
  valid->sublist("Rythmos", false, "Rythmos parameters (passed to Piro)").disableRecursiveValidation();
  valid->sublist("Stratimikos", false, "Linear solver (validated by Stratimikos)").disableRecursiveValidation();
  valid->sublist("Newton", false, "Convergence test of every Newton solve")
      .setParameters(*NewtonConvergenceTest::getValidParameters());
  valid->sublist("Load Stepping").setParameters(*LoadSteppingSolver::getValidParameters());
  valid->sublist("Central Difference").setParameters(*CentralDifferenceSolver::getValidParameters());
  valid->sublist("Velocity Verlet").setParameters(*CentralDifferenceSolver::getValidParameters());
  valid->sublist("Newmark").setParameters(*NewmarkSolver::getValidParameters());
  valid->sublist("Trapezoid Rule").setParameters(*NewmarkSolver::getValidParameters());
  return valid;
}

bool SolverFactory::isOwnSolver(const std::string& type) {
  return type == "NOX" || type == "Central Difference" || type == "Velocity Verlet" ||
         type == "Newmark" || type == "Trapezoid Rule";
}

Teuchos::RCP<Thyra::ResponseOnlyModelEvaluatorBase<double>> SolverFactory::createSolver(
    const Teuchos::RCP<Teuchos::ParameterList>& piro,
    const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
    const Teuchos::RCP<Piro::ObserverBase<double>>& observer) const {
  // Validate only the entries this level owns; solvers validate their sublists.
  validateAndSetDefaults(*piro, *getValidParameters());
  Teuchos::ParameterList& newton = piro->sublist("Newton");
  requireInRange(newton, "Relative Tolerance", newton.get<double>("Relative Tolerance"), 0.0, 1.0);
  requireInRange(newton, "Step Tolerance", newton.get<double>("Step Tolerance"), 0.0, 1.0);
  getIntInRange(newton, "Maximum Iterations", 1, 1000);

  const std::string type = piro->get<std::string>("Solver Type");
  if (!isOwnSolver(type)) {
    Piro::SolverFactory piroFactory;
    return piroFactory.createSolver<double>(piro, model, Teuchos::null, observer);
  }
  auto lows = createLinearSolveFactory(piro->sublist("Stratimikos"),
                                       numRanksOf(*model));
  if (type == "NOX") return Teuchos::rcp(new LoadSteppingSolver(piro, model, lows, observer));
  if (type == "Central Difference" || type == "Velocity Verlet")
    return Teuchos::rcp(new CentralDifferenceSolver(piro->sublist(type), model, lows, observer, type));
  return Teuchos::rcp(new NewmarkSolver(piro->sublist(type), piro->sublist("NOX"), newton, model, lows,
                                        observer, type));
}

}  // namespace grainbridge::solvers
