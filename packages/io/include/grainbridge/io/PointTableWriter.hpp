#pragma once
/// \file PointTableWriter.hpp
/// \brief The point table of one module (particles.csv or nodes.csv), written on rank 0.

#include <fstream>
#include <string>
#include <vector>

#include "grainbridge/core/CellKernel.hpp"
#include "grainbridge/core/ChainTopology.hpp"

namespace grainbridge::io {

/// \brief Names of a module's output table.
struct PointTableLayout {
  std::string fileName;                 ///< "particles.csv" or "nodes.csv"
  std::string displacementColumns[3];  ///< e.g. qx, qy, omega
  std::string forceColumns[3];         ///< e.g. fx, fy, moment
};

/// \brief Appends step,time,id,x0,<displacements>,<forces>,role rows for every point.
///
/// The file is opened on the first write, so that a run refused before its first step leaves
/// none. Vectors are on the module's owned all-dof map and gathered to rank 0.
class PointTableWriter {
 public:
  /// \param roles one word per point (free, prescribed, ghost), needed on rank 0 only.
  PointTableWriter(const ChainTopology& topology, const CellKernel& kernel, std::string directory,
                   PointTableLayout layout, std::vector<std::string> roles);

  void write(long long step, double t, const Vector& displacement, const Vector& force);
  void flush();
  const PointTableLayout& layout() const { return layout_; }

 private:
  const ChainTopology& topology_;
  const CellKernel& kernel_;
  std::string directory_;
  PointTableLayout layout_;
  std::vector<std::string> roles_;
  std::ofstream file_;
};

/// Gathers a vector of the owned all-dof map of \p topology onto rank 0.
RCP<Vector> gatherToRoot(const ChainTopology& topology, const Vector& v);

}  // namespace grainbridge::io
