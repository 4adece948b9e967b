#include "grainbridge/io/PointSet.hpp"

#include <stdexcept>

namespace grainbridge::io {

PointSet PointSet::of(const PhysicsModule& module, std::vector<std::string> roles) {
  const PointDescription& description = module.points();
  // The tables and VTK files place points on the x axis.
  if (module.spatialDimension() != 1)
    throw std::logic_error("io: " + module.moduleName() + " has " + std::to_string(module.spatialDimension()) +
                           " coordinates per point; the point outputs write one");
  PointSet set;
  set.name = description.setName;
  set.roles = std::move(roles);
  set.radii = description.radii;
  set.cells = description.cells;
  const long long n = module.numPoints();
  set.x0.resize(static_cast<size_t>(n));
  for (long long p = 0; p < n; ++p) module.referencePosition(p, &set.x0[static_cast<size_t>(p)]);
  const CellKernel& kernel = module.kernel();
  if (module.hasHistory() && kernel.failureVariable() >= 0) {
    set.cellWord = kernel.cellWord();
    for (int code = 1; code <= kernel.failureModeCount(); ++code) set.failureModes.push_back(kernel.failureModeName(code));
  }
  return set;
}

}  // namespace grainbridge::io
