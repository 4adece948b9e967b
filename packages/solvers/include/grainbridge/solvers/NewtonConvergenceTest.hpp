#pragma once
/// \file NewtonConvergenceTest.hpp
/// \brief The NOX status test grainbridge uses for every Newton solve.

#include <Teuchos_ParameterList.hpp>
#include <NOX_StatusTest_Generic.H>

namespace grainbridge::solvers {

/// \brief Converged when, after at least one iteration,
///   ||F_k|| <= Relative Tolerance * ||F_0||   (residual reduced), or
///   ||x_k - x_k-1|| <= Step Tolerance * ||x_k||  (update at round-off: the initial guess was
///   already the solution, so no relative reduction of ||F|| is possible), or ||F_k|| = 0;
/// failed after Maximum Iterations. The first criterion is scale free, which matters for
/// stiffnesses and radii spanning many orders of magnitude.
class NewtonConvergenceTest : public NOX::StatusTest::Generic {
 public:
  explicit NewtonConvergenceTest(const Teuchos::ParameterList& newtonList);
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic& solver,
                                          NOX::StatusTest::CheckType checkType) override;
  NOX::StatusTest::StatusType getStatus() const override { return status_; }
  std::ostream& print(std::ostream& stream, int indent = 0) const override;

 private:
  double relTol_, stepTol_;
  int maxIters_;
  double normF0_ = 0.0;
  NOX::StatusTest::StatusType status_ = NOX::StatusTest::Unevaluated;
};

}  // namespace grainbridge::solvers
