#pragma once
/// \file PointSetWriter.hpp
/// \brief One output format of a module's points (CSV table, VTK files).

#include <string>
#include <vector>

#include <Teuchos_ArrayView.hpp>

namespace grainbridge {
class Checkpoint;
}

namespace grainbridge::io {

/// \brief Writes the written steps of one module, on rank 0, in one format.
///
/// ModuleOutput gathers each written step once and hands it to every writer of the module.
/// Files are created on the first write(), so that a run refused before its first step leaves
/// none.
class PointSetWriter {
 public:
  virtual ~PointSetWriter() = default;

  /// One step: \p displacement and \p force hold kDofsPerPoint values per point, point after
  /// point (x, y, rotation); views of ModuleOutput's gathered vectors, not copies (a std::vector
  /// converts). \p cellFailures is, for a set whose cells can fail (PointSet::cellsCanFail()),
  /// the failure mode code of every cell c (points c and c + 1; 0 intact), else empty. Throws
  /// RunError if the files cannot be written.
  virtual void write(long long step, double time, Teuchos::ArrayView<const double> displacement,
                     Teuchos::ArrayView<const double> force, Teuchos::ArrayView<const int> cellFailures) = 0;

  /// The module's points change from the next write() on (a DE window that grew: issue 15,
  /// docs/adaptivity.md): the files already written stay as they are, later steps describe
  /// \p points (same name and cells).
  virtual void setPoints(PointSet points) = 0;

  /// The run is over (completed if \p stopMessage is empty, else stopped for that reason):
  /// flush and close what the format needs closing.
  virtual void finish(const std::string& stopMessage) = 0;

  /// What a restart needs to continue the files, into records \p name.* (rank 0). Default:
  /// nothing (the files themselves are the state).
  virtual void save(Checkpoint& /*checkpoint*/, const std::string& /*name*/) const {}
  /// Continues the files of a restarted run: they end with step \p lastWritten (what an earlier
  /// run wrote after it, or only because it stopped there, is cut off).
  virtual void resume(const Checkpoint& checkpoint, const std::string& name, long long lastWritten) = 0;
};

}  // namespace grainbridge::io
