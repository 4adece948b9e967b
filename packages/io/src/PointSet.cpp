#include "grainbridge/io/PointSet.hpp"

#include "grainbridge/coupling/WeightedCellKernel.hpp"
#include "grainbridge/dem/ParticleChainKernel.hpp"

namespace grainbridge::io {

PointSet PointSet::of(const MechanicsModelEvaluator& module, std::string name,
                      std::vector<std::string> roles) {
  PointSet set;
  set.name = std::move(name);
  set.roles = std::move(roles);
  const CellKernel& kernel = module.kernel();
  const long long n = module.topology().numPoints();
  set.x0.resize(static_cast<size_t>(n));
  for (long long p = 0; p < n; ++p) set.x0[static_cast<size_t>(p)] = kernel.pointPosition(p);
  // A coupled run's modules carry the energy partition around their physical kernel.
  const auto* weighted = dynamic_cast<const coupling::WeightedCellKernel*>(&kernel);
  const auto* chain = dynamic_cast<const dem::ParticleChainKernel*>(weighted ? &weighted->unweighted() : &kernel);
  if (chain) {
    set.cells = Cells::Vertices;
    set.radii.resize(static_cast<size_t>(n));
    for (long long p = 0; p < n; ++p) set.radii[static_cast<size_t>(p)] = chain->chain().radius(p);
  } else {
    set.cells = Cells::Lines;
  }
  return set;
}

}  // namespace grainbridge::io
