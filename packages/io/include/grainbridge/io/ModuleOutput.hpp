#pragma once
/// \file ModuleOutput.hpp
/// \brief The outputs of one module: its written steps gathered on rank 0 and handed to every
/// format (the CSV point table, optionally the VTK files).

#include <memory>
#include <string>
#include <vector>

#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/io/PointSet.hpp"
#include "grainbridge/io/PointSetWriter.hpp"
#include "grainbridge/io/PointTableWriter.hpp"

namespace grainbridge::io {

/// \brief Gathers a written step's displacement and force onto rank 0 once and passes them to
/// each writer of the module (which run on rank 0 only; their outcome is every rank's).
///
/// The run's formats: always the point table (PointTableWriter, `<name>.csv` with the
/// description's displacement and force names as columns), and with \p vtk the VTK XML files
/// (VtkPointSetWriter, `<name>.pvd` and `vtk/<name>_NNNNNN.vtu`), the name being the module's
/// PointDescription::setName.
class ModuleOutput {
 public:
  /// \param roles one word per point (free, prescribed, ghost), needed on rank 0 only.
  ModuleOutput(const PhysicsModule& module, const std::string& directory,
               std::vector<std::string> roles, bool vtk);
  /// The point table's file name and columns for \p points.
  static PointTableLayout tableLayout(const PointDescription& points);

  /// Collective: writes \p fields' displacement q and internal force (on the module's owned
  /// all-dof map) and, if the module's cells can fail, which cells failed (ChainFields::failures,
  /// gathered to rank 0 as one code per cell). A writer that fails on rank 0 throws RunError on
  /// every rank (onRankZero()), naming the file.
  void write(long long step, double t, const ChainFields& fields);
  /// The module's points changed (a DE window that grew, docs/adaptivity.md): later steps are
  /// \p module's, with \p roles; the files continue.
  void changeModule(const PhysicsModule& module, std::vector<std::string> roles);
  /// Collective: rank 0 finishes every writer (see PointSetWriter::finish()); a failure there
  /// throws on every rank.
  void finish(const std::string& stopMessage);
  /// Each writer's state into records \p name.<k>.* (rank 0).
  void save(Checkpoint& checkpoint, const std::string& name) const;
  /// Collective: every writer continues its files after step \p lastWritten (a restart); a
  /// refusal on rank 0 (a missing table) is every rank's.
  void resume(const Checkpoint& checkpoint, const std::string& name, long long lastWritten);

 private:
  /// Collective: the failure code of every cell on rank 0 (empty elsewhere and if cells cannot
  /// fail).
  std::vector<int> rootCellFailures(const std::vector<CellFailure>& owned) const;

  const ChainTopology* topology_;
  bool cellsCanFail_ = false;
  std::vector<std::unique_ptr<PointSetWriter>> writers_;
};

/// Gathers a vector of the owned all-dof map of \p topology onto rank 0.
RCP<Vector> gatherToRoot(const ChainTopology& topology, const Vector& v);

}  // namespace grainbridge::io
