#pragma once
/// \file CellFailureTable.hpp
/// \brief The table of cells that failed during a run (broken DE bonds): which, when, how.

#include <fstream>
#include <string>
#include <vector>

#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/io/OutputFile.hpp"

namespace grainbridge::io {

/// \brief `<cell word>_failures.csv` (bond_failures.csv for the DE chain):
///   step,time,<cell>,<point>_a,<point>_b,mode,<dissipation variables>
/// one row per cell whose failure variable (CellKernel::failureVariable()) became > 0 in an
/// observed step (rows of one step sorted by cell), with the mode's name and the cell's
/// dissipation variables at that step (for a bond: friction work and the energy its break
/// released). Cells failed from the start (mode "unbonded") get a row at step 0.
class CellFailureTable {
 public:
  /// Only for a model whose kernel has a failure variable; rank 0 creates the file at the first
  /// observed step.
  CellFailureTable(const PhysicsModule& model, const std::string& directory);
  /// Collective: records the cells that failed since the last call, from the model's trial
  /// history of the observed state (MechanicsModelEvaluator::evaluateFields just computed it).
  void observe(long long step, double t);
  /// Collective: continues the table of a restarted run after step \p step, whose committed
  /// history the model holds: the cells failed by then count as written.
  void resume(long long step);
  /// Later steps are those of \p model's cells (a DE window that grew renumbers its bonds,
  /// docs/adaptivity.md), whose committed history holds the failures of the cells it kept: they
  /// count as written. The file continues; cells are numbered as in the model of each row's step.
  void changeModule(const PhysicsModule& model);
  /// Collective: flushes the file (RunError naming it if it cannot be written).
  void finish();

 private:
  /// \p model's cells that have failed by its committed history count as written.
  void recordFailed(const PhysicsModule& model);
  const PhysicsModule* model_;
  std::string path_;
  OutputFile file_;
  std::vector<char> recorded_;  ///< per owned cell: failure already written
  bool opened_ = false;
};

}  // namespace grainbridge::io
