#pragma once
/// \file WindowChangeTable.hpp
/// \brief The log of a run's DE window changes (issue 15): window_changes.csv.

#include <string>

#include <Teuchos_Comm.hpp>

#include "grainbridge/io/OutputFile.hpp"

namespace grainbridge::io {

/// \brief One row per change of the DE window (coupling::AdaptiveWindow), written by rank 0:
///
///   step,time,elements,particles_before,particles_after,nodes_before,nodes_after,front,
///   window_end_before,window_end_after,energy_before,energy_after
///
/// elements: whole elements the window grew by; front: the x of the criterion's front that asked
/// for it; window_end: the x of the window's particle nearest the continuum, before and after;
/// energy: T + U + D of the coupled system just before and just after, at the same state (their
/// difference is what energy.csv's window_energy adds up). Particles and bonds are numbered in
/// every other table as in the layout of each row's step. The file is created at the first
/// change: a run whose window never moves has none.
class WindowChangeTable {
 public:
  static constexpr const char* kFileName = "window_changes.csv";

  struct Row {
    long long step = 0;
    double time = 0.0;
    int elements = 0;
    long long particlesBefore = 0, particlesAfter = 0, nodesBefore = 0, nodesAfter = 0;
    double front = 0.0, windowEndBefore = 0.0, windowEndAfter = 0.0;
    double energyBefore = 0.0, energyAfter = 0.0;
  };

  WindowChangeTable(const std::string& directory, Teuchos::RCP<const Teuchos::Comm<int>> comm);
  /// Collective: appends \p row (RunError on every rank if rank 0 cannot write it).
  void write(const Row& row);
  /// Collective: closes the file, if any.
  void finish();

 private:
  std::string path_;
  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  OutputFile file_;
};

}  // namespace grainbridge::io
