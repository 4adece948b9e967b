#include "grainbridge/coupling/CellAxialStrains.hpp"

#include <algorithm>
#include <limits>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Import.hpp>

namespace grainbridge::coupling {

std::vector<CellAxialStrain> ownedCellAxialStrains(const PhysicsModule& module, const Vector& q) {
  std::vector<long long> bodies;
  for (const auto& body : module.points().bodies) bodies.push_back(body.point);
  const auto isBody = [&](long long p) { return std::find(bodies.begin(), bodies.end(), p) != bodies.end(); };
  const ChainTopology& topo = module.topology();
  // The weighted modules hold every dof free: the free map's local layout is the all-dof one.
  Vector owned(topo.ownedDofMap()), overlap(topo.overlapDofMap());
  Tpetra::deep_copy(owned, q);
  overlap.doImport(owned, *topo.overlapImporter(), Tpetra::INSERT);  // collective
  auto u = overlap.getLocalViewHost(Tpetra::Access::ReadOnly);
  std::vector<CellAxialStrain> cells;
  for (long long c = topo.firstCell(); c < topo.firstCell() + topo.numLocalCells(); ++c) {
    if (!topo.ownsCell(c)) continue;
    double a[3] = {0, 0, 0}, b[3] = {0, 0, 0};
    module.referencePosition(c, a);
    module.referencePosition(c + 1, b);
    const double strain = isBody(c) || isBody(c + 1)
                              ? std::numeric_limits<double>::quiet_NaN()
                              : (u(topo.overlapDof(c + 1, 0), 0) - u(topo.overlapDof(c, 0), 0)) / (b[0] - a[0]);
    cells.push_back({c, a[0], b[0], strain});
  }
  return cells;
}

double frontOverModules(const CoupledModelEvaluator& model, const CoupledModelEvaluator::ModuleState& particles,
                        const CoupledModelEvaluator::ModuleState& nodes,
                        const std::function<double(const PhysicsModule&, const Vector&)>& moduleFront) {
  double local = -std::numeric_limits<double>::infinity();
  for (const auto& [module, state] :
       {std::pair{&model.particleModule(), &particles}, {&model.continuumModule(), &nodes}})
    local = std::max(local, moduleFront(*module, *state->q));
  double global = local;
  Teuchos::reduceAll<int, double>(*model.particleModule().topology().comm(), Teuchos::REDUCE_MAX, local,
                                  Teuchos::outArg(global));
  return global;
}

}  // namespace grainbridge::coupling
