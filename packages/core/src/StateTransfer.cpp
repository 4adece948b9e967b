#include "grainbridge/core/StateTransfer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Teuchos_CommHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

namespace grainbridge {

StateTransfer::StateTransfer(const MechanicsModelEvaluator& from, const MechanicsModelEvaluator& to)
    : from_(from), to_(to) {
  if (!from.dofSplit().allMap()->isSameAs(*to.dofSplit().allMap()))
    throw std::invalid_argument("StateTransfer: " + from.moduleName() + " and " + to.moduleName() +
                                " do not share their dof map (same ChainTopology required)");
}

Teuchos::RCP<Thyra::VectorBase<double>> StateTransfer::transfer(const Thyra::VectorBase<double>& fromFree,
                                                                double t, double lambda, int derivative,
                                                                double* jump) const {
  const RCP<const Map>& allMap = from_.dofSplit().allMap();
  Vector all(allMap);
  from_.allDofValues(&fromFree, t, lambda, derivative, all);
  auto free = rcp(new Vector(to_.dofSplit().freeMap()));
  to_.dofSplit().gatherFree(all, *free);
  if (jump) {
    Vector allNew(allMap);
    to_.allDofValues(nullptr, t, lambda, derivative, allNew);  // new prescribed values, 0 elsewhere
    auto a = all.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto b = allNew.getLocalViewHost(Tpetra::Access::ReadOnly);
    double local = 0.0;
    for (LO i : to_.dofSplit().prescribedToAll()) local = std::max(local, std::abs(b(i, 0) - a(i, 0)));
    Teuchos::reduceAll<int, double>(*allMap->getComm(), Teuchos::REDUCE_MAX, local, Teuchos::outArg(*jump));
  }
  return Thyra::createVector<double, LO, GO, Node>(free, to_.get_x_space());
}

}  // namespace grainbridge
