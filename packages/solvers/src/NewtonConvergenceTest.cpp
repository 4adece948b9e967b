#include "grainbridge/solvers/NewtonConvergenceTest.hpp"

#include <NOX_Abstract_Group.H>
#include <NOX_Abstract_Vector.H>
#include <NOX_Solver_Generic.H>

namespace grainbridge::solvers {

Teuchos::RCP<const Teuchos::ParameterList> NewtonConvergenceTest::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Newton"));
  valid->set("Relative Tolerance", 1.0e-10, "Converged when ||F|| <= this * ||F_0|| (in (0, 1])");
  valid->set("Step Tolerance", 1.0e-13,
             "Converged when the Newton update is below this * ||x|| (round-off; in (0, 1])");
  valid->set("Maximum Iterations", 25, "Newton iterations before the solve fails (>= 1)");
  valid->set("Print Iterations", false, "Print ||F|| of every Newton iteration");
  return valid;
}

NewtonConvergenceTest::NewtonConvergenceTest(const Teuchos::ParameterList& pl)
    : relTol_(pl.get<double>("Relative Tolerance")),
      stepTol_(pl.get<double>("Step Tolerance")),
      maxIters_(pl.get<int>("Maximum Iterations")) {}

NOX::StatusTest::StatusType NewtonConvergenceTest::checkStatus(const NOX::Solver::Generic& solver,
                                                               NOX::StatusTest::CheckType) {
  const NOX::Abstract::Group& g = solver.getSolutionGroup();
  const int k = solver.getNumIterations();
  const double normF = g.getNormF();
  if (k == 0) {
    normF0_ = normF;
    status_ = normF == 0.0 ? NOX::StatusTest::Converged : NOX::StatusTest::Unconverged;
    return status_;
  }
  bool converged = normF == 0.0 || normF <= relTol_ * normF0_;
  if (!converged) {
    auto dx = g.getX().clone(NOX::DeepCopy);
    dx->update(-1.0, solver.getPreviousSolutionGroup().getX(), 1.0);
    converged = dx->norm() <= stepTol_ * g.getX().norm();
  }
  status_ = converged ? NOX::StatusTest::Converged
            : k >= maxIters_ ? NOX::StatusTest::Failed
                             : NOX::StatusTest::Unconverged;
  return status_;
}

std::ostream& NewtonConvergenceTest::print(std::ostream& os, int indent) const {
  for (int i = 0; i < indent; ++i) os << ' ';
  os << status_ << " grainbridge Newton test: ||F|| <= " << relTol_ << " ||F_0|| or |dx| <= "
     << stepTol_ << " |x|, at most " << maxIters_ << " iterations\n";
  return os;
}

}  // namespace grainbridge::solvers
