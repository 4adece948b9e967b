#include "grainbridge/solvers/NewtonLog.hpp"

#include <cmath>
#include <iomanip>

#include <NOX_Abstract_Group.H>
#include <NOX_Solver_Generic.H>

namespace grainbridge::solvers {

void NewtonLog::runPreSolve(const NOX::Solver::Generic& solver) {
  history_.clear();
  const NOX::Abstract::Group& g = solver.getSolutionGroup();
  if (!g.isF()) const_cast<NOX::Abstract::Group&>(g).computeF();
  history_.push_back(g.getNormF());
  if (log_) *log_ << "  Newton 0  ||F|| = " << std::scientific << std::setprecision(6) << history_.back() << "\n";
}

void NewtonLog::runPostIterate(const NOX::Solver::Generic& solver) {
  history_.push_back(solver.getSolutionGroup().getNormF());
  if (log_) {
    const size_t k = history_.size() - 1;
    *log_ << "  Newton " << k << "  ||F|| = " << std::scientific << std::setprecision(6)
          << history_[k];
    if (k >= 2 && history_[k] > 0 && history_[k - 1] < 1 && history_[k - 2] < 1 && history_[k-1] > 0)
      *log_ << "  order ~ " << std::fixed << std::setprecision(2)
            << std::log(history_[k] / history_[k - 1]) / std::log(history_[k - 1] / history_[k - 2]);
    *log_ << "\n";
  }
}

}  // namespace grainbridge::solvers
