#pragma once
/// \file WindowAdaptation.hpp
/// \brief A coupled run whose DE window moves (Coupling -> Refinement, issue 15): the
/// integrator's layout hook, the outputs carried across each change, the log and the summary.

#include <memory>
#include <ostream>
#include <string>

#include "grainbridge/coupling/AdaptiveWindow.hpp"
#include "grainbridge/io/CoupledOutputObserver.hpp"
#include "grainbridge/io/RunSummary.hpp"
#include "grainbridge/io/WindowChangeTable.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"

namespace grainbridge::app {

/// \brief Connects a coupling::AdaptiveWindow to a run: after every step the solver's integrator
/// asks it for a growth (solvers::PiroStyleSolver::setLayoutChange); on one, the observer
/// evaluates the state on the model being replaced (io::CoupledOutputObserver::leaveModel), the
/// state moves onto the grown model (AdaptiveWindow::apply), the stepper restarts there, and the
/// observer continues on the new model from the restarted state (enterModel); the change is a
/// row of window_changes.csv and a console line. Must outlive the solve (the hook refers to it).
class WindowAdaptation {
 public:
  /// \param console where rank 0 announces each change (null: nowhere)
  WindowAdaptation(std::unique_ptr<coupling::AdaptiveWindow> window, Teuchos::RCP<coupling::CoupledModelEvaluator> model,
                   Teuchos::RCP<io::CoupledOutputObserver> observer, const std::string& directory, std::ostream* console);

  /// Installs the hook (InputError if the solver or its stepper cannot continue on another model).
  void install(solvers::PiroStyleSolver& solver);
  /// Collective: closes the log.
  void finish() { table_.finish(); }
  /// The window's changes into the summary: their count, the elements grown, the largest jump of
  /// T + U + D at a change (absolute and relative to T + U + D before it), the final particle
  /// and node counts and, if the window could not grow as asked, why.
  void summarize(io::RunSummary& summary) const;
  /// The console line of the report.
  std::string describe() const;

 private:
  std::optional<solvers::LayoutChange> change(const solvers::SolutionState& state);

  std::unique_ptr<coupling::AdaptiveWindow> window_;
  Teuchos::RCP<coupling::CoupledModelEvaluator> model_;  ///< the model the run is on now
  Teuchos::RCP<io::CoupledOutputObserver> observer_;
  io::WindowChangeTable table_;
  std::ostream* console_;
  int changes_ = 0;
  double largestJump_ = 0.0, largestRelativeJump_ = 0.0;
  bool saturationSaid_ = false;
};

}  // namespace grainbridge::app
