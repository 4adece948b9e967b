#include "grainbridge/solvers/NoxConfiguration.hpp"

#include <NOX_Utils.H>

namespace grainbridge::solvers {

void configureNox(Teuchos::ParameterList& nox, const Teuchos::RCP<NewtonConvergenceTest>& test,
                  const Teuchos::RCP<NewtonLog>& log) {
  if (!nox.isParameter("Nonlinear Solver")) nox.set("Nonlinear Solver", "Line Search Based");
  if (!nox.sublist("Line Search").isParameter("Method"))
    nox.sublist("Line Search").set("Method", "Full Step");
  if (!nox.sublist("Printing").isParameter("Output Information"))
    nox.sublist("Printing").set("Output Information", static_cast<int>(NOX::Utils::Error));
  Teuchos::ParameterList& st = nox.sublist("Status Tests");
  st.set("Test Type", "User Defined");
  st.set("User Status Test", Teuchos::rcp_implicit_cast<NOX::StatusTest::Generic>(test));
  nox.sublist("Solver Options").set("Observer", Teuchos::rcp_implicit_cast<NOX::Observer>(log));
}

}  // namespace grainbridge::solvers
