#pragma once
/// \file PointTableWriter.hpp
/// \brief The point table of one module (particles.csv or nodes.csv), written on rank 0.

#include <string>
#include <vector>

#include "grainbridge/io/OutputFile.hpp"
#include "grainbridge/io/PointSet.hpp"
#include "grainbridge/io/PointSetWriter.hpp"

namespace grainbridge::io {

/// \brief Names of a module's output table.
struct PointTableLayout {
  std::string fileName;                 ///< "particles.csv" or "nodes.csv"
  std::string displacementColumns[3];  ///< e.g. qx, qy, omega
  std::string forceColumns[3];         ///< e.g. fx, fy, moment
};

/// \brief Appends step,time,id,x0,<displacements>,<forces>,role rows for every point
/// (17 significant digits).
///
/// The file is opened on the first write, so that a run refused before its first step leaves
/// none. The rows of a step go to the file in writes of whole rows, about 1 MiB each
/// (OutputFile), so a killed run leaves whole rows (but for the torn row of a kill during a
/// write, which a restart cuts off with the steps after its checkpoint).
class PointTableWriter final : public PointSetWriter {
 public:
  PointTableWriter(std::string directory, PointTableLayout layout, PointSet points);

  /// The failed cells are not columns of the point table: `<cell word>_failures.csv`
  /// (CellFailureTable) lists them.
  void write(long long step, double time, Teuchos::ArrayView<const double> displacement,
             Teuchos::ArrayView<const double> force, Teuchos::ArrayView<const int> cellFailures) override;
  /// Flushes the table (it is the same for a stopped run: the steps up to the last good state).
  void setPoints(PointSet points) override { points_ = std::move(points); }
  void finish(const std::string& stopMessage) override;
  /// Reopens the table, cut after the rows of \p lastWritten (OutputFile::resume()).
  void resume(const Checkpoint& checkpoint, const std::string& name, long long lastWritten) override;
  const PointTableLayout& layout() const { return layout_; }

 private:
  std::string directory_;
  PointTableLayout layout_;
  PointSet points_;
  OutputFile file_;
};

}  // namespace grainbridge::io
