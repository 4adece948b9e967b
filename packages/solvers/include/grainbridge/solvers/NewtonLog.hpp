#pragma once
/// \file NewtonLog.hpp
/// \brief A NOX observer that records the residual norm of every Newton iteration.

#include <ostream>
#include <vector>

#include <NOX_Observer.hpp>

namespace grainbridge::solvers {

/// \brief Records ||F|| at the start of a NOX solve and after every iteration, and can print
/// the iteration log (iteration, ||F||, ratio log||F_k+1|| / log||F_k|| that tends to 2 for
/// quadratic convergence). Registered in "NOX -> Solver Options -> Observer".
class NewtonLog : public NOX::Observer {
 public:
  explicit NewtonLog(std::ostream* log = nullptr) : log_(log) {}
  void runPreSolve(const NOX::Solver::Generic& solver) override;
  void runPostIterate(const NOX::Solver::Generic& solver) override;

  /// Norms of the last solve: entry 0 before the first iteration.
  const std::vector<double>& history() const { return history_; }
  /// Iterations of the last solve.
  int iterations() const { return history_.empty() ? 0 : static_cast<int>(history_.size()) - 1; }

 private:
  std::ostream* log_;
  std::vector<double> history_;
};

}  // namespace grainbridge::solvers
