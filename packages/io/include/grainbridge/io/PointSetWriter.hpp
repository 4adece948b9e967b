#pragma once
/// \file PointSetWriter.hpp
/// \brief One output format of a module's points (CSV table, VTK files).

#include <string>
#include <vector>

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
  /// point (x, y, rotation). Throws RunError if the files cannot be written.
  virtual void write(long long step, double time, const std::vector<double>& displacement,
                     const std::vector<double>& force) = 0;

  /// The run is over (completed if \p stopMessage is empty, else stopped for that reason):
  /// flush and close what the format needs closing.
  virtual void finish(const std::string& stopMessage) = 0;
};

}  // namespace grainbridge::io
