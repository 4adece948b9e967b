#pragma once
/// \file PointSet.hpp
/// \brief What the output writers know of a module's points for the whole run.

#include <string>
#include <vector>

#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/core/PointDescription.hpp"

namespace grainbridge::io {

/// \brief The fixed description of one module's points, the same on every written step.
///
/// Built on every rank; roles are needed (and may be present) on rank 0 only, where the writers
/// run.
struct PointSet {
  /// How the points are joined: DE particles are separate points (VTK vertices), FE nodes are
  /// joined by the two-node elements, point c to c + 1 (VTK lines).
  using Cells = PointDescription::Cells;

  std::string name;                 ///< "particles" or "nodes": the base of the file names
  std::vector<double> x0;           ///< reference x of each point (m)
  std::vector<std::string> roles;   ///< free, prescribed or ghost, per point
  std::vector<double> radii;        ///< per particle (m); empty for FE nodes
  Cells cells = Cells::Vertices;
  /// For a module whose cells can fail (CellKernel::failureVariable() >= 0): the cell word
  /// ("bond") and the names of failure modes 1, 2, ... (failureModes[k - 1] names code k).
  /// Empty names: the cells cannot fail.
  std::string cellWord;
  std::vector<std::string> failureModes;

  long long numPoints() const { return static_cast<long long>(x0.size()); }
  /// Whether a written step says which cells failed (PointSetWriter::write()).
  bool cellsCanFail() const { return !failureModes.empty(); }

  /// The points of \p module with \p roles: name, radii and cells from its description
  /// (PhysicsModule::points()), positions from PhysicsModule::referencePosition(), failure
  /// modes from its kernel if it has history and a failure variable.
  static PointSet of(const PhysicsModule& module, std::vector<std::string> roles);
};

}  // namespace grainbridge::io
