#include "grainbridge/coupling/ArlequinCoupling.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/coupling/CouplingStrategyRegistry.hpp"
#include "grainbridge/coupling/EnergyPartition.hpp"
#include "grainbridge/coupling/GhostParticleInterpolation.hpp"
#include "grainbridge/coupling/PartitionWeights.hpp"
#include "grainbridge/coupling/SparseOperators.hpp"

namespace grainbridge::coupling {

Teuchos::RCP<const Teuchos::ParameterList> ArlequinCoupling::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Arlequin"));
  valid->set("Overlap Start", 0.0, "s in m: both models live on [s, e]; the mesh starts at s");
  valid->set("Overlap End", 0.0, "e in m (> s): the chain ends at or before e");
  Teuchos::setStringToIntegralParameter<int>(
      "Enforcement", "Lagrange Multipliers",
      "How q_alpha = u^h(x_alpha) is imposed in the overlap",
      Teuchos::tuple<std::string>("Lagrange Multipliers", "Penalty"), valid.get());
  valid->set("Penalty Factor", 1.0e3,
             "Penalty: constraint stiffness of each component over the largest DE stiffness diagonal of that component (> 0)");
  return valid;
}

ArlequinCoupling::ArlequinCoupling(Teuchos::ParameterList& coupling)
    : side_(ContinuumSide::read(coupling)), partition_(EnergyPartition::Ramp::Constant, 0.0, 1.0) {
  Teuchos::ParameterList& list = coupling.sublist("Arlequin");
  validateAndSetDefaults(list, *getValidParameters());
  start_ = list.get<double>("Overlap Start");
  end_ = list.get<double>("Overlap End");
  // In s = sign x (ContinuumSide) the overlap runs from s(start) up to s(end).
  if (!(side_.s(end_) > side_.s(start_))) {
    std::ostringstream os;
    os << parameterPath(list, "Overlap End") << " = " << end_ << " must be "
       << (side_.sign() > 0 ? "greater" : "less") << " than " << parameterPath(list, "Overlap Start") << " = "
       << start_;
    if (side_.sign() < 0) os << " (Coupling->Continuum Side = Left: the overlap runs right to left)";
    throw InputError(os.str());
  }
  enforcement_ = list.get<std::string>("Enforcement") == "Penalty"
                     ? CouplingLayout::Enforcement::Penalty
                     : CouplingLayout::Enforcement::LagrangeMultipliers;
  penaltyFactor_ = getPositive(list, "Penalty Factor");
  partition_ = EnergyPartition::create(coupling.sublist("Energy Partition"), start_, end_);
}

CouplingLayout ArlequinCoupling::layout(const CoupledGeometry& g) const {
  const double tol = 1e-9 * std::abs(end_ - start_);
  std::ostringstream os;
  // The mesh's and the chain's ends in s = sign x: where the mesh starts toward the particles,
  // where it ends toward the continuum, and the chain's end toward the continuum.
  const bool right = side_.sign() > 0;
  const size_t nn = g.nodeX.size(), np = g.particleX.size();
  const double meshStart = nn == 0 ? 0.0 : right ? g.nodeX.front() : g.nodeX.back();
  const double meshEnd = nn == 0 ? 0.0 : right ? g.nodeX.back() : g.nodeX.front();
  const size_t chainEnd = right ? np - 1 : 0;
  if (nn < 2 || std::abs(meshStart - start_) > tol) {
    os << "Coupling -> Arlequin -> Overlap Start = " << start_ << " m must be where the mesh "
       << (right ? "starts (node 0" : "ends (node " + std::to_string(nn == 0 ? 0 : nn - 1)) << " at x = "
       << meshStart << " m)";
    throw InputError(os.str());
  }
  if (side_.s(g.particleX[chainEnd]) > side_.s(end_) + tol) {
    os << "Coupling -> Arlequin -> Overlap End = " << end_ << " m: particle " << chainEnd << " at x = "
       << g.particleX[chainEnd] << " m lies beyond the overlap, in the pure continuum";
    throw InputError(os.str());
  }
  if (side_.s(meshEnd) < side_.s(end_) - tol) {
    os << "Coupling -> Arlequin -> Overlap End = " << end_ << " m lies beyond the mesh (" << (right ? "last" : "first")
       << " node at x = " << meshEnd << " m)";
    throw InputError(os.str());
  }
  std::vector<long long> overlap;
  for (size_t p = 0; p < np; ++p)
    if (side_.s(g.particleX[p]) >= side_.s(start_) - tol) overlap.push_back(static_cast<long long>(p));
  if (overlap.empty()) throw InputError("Coupling -> Arlequin: no particle lies in the overlap");

  CouplingLayout layout;
  layout.ghostParticle.assign(g.particleX.size(), 0);
  layout.drivenNode.assign(g.nodeX.size(), 0);
  // N at the overlap particles; the multipliers live on the nodes whose shape functions see them.
  const RCP<const CrsMatrix> N =
      GhostParticleInterpolation(overlap, g.particleX, g.particleDofMap, g.nodeX, g.nodeDofMap).matrix();
  const RCP<CrsMatrix> Nt = transposeOf(*N);  // rows: FE dofs (owned), cols: particle dofs
  std::vector<char> constrainedNode(g.nodeX.size(), 0);
  for (long long p : overlap) {
    long long e;
    double wl, wr;
    GhostParticleInterpolation::locate(g.nodeX, g.particleX[static_cast<size_t>(p)], e, wl, wr);
    if (wl > 0.0) constrainedNode[static_cast<size_t>(e)] = 1;
    if (wr > 0.0) constrainedNode[static_cast<size_t>(e + 1)] = 1;
  }
  const RCP<const Map> rows = selectedPointDofs(*g.nodeDofMap, constrainedNode);
  // C_DE = N^T (restricted to the constrained nodes), C_FE = -N^T N.
  layout.constraintParticles = restrictRows(*Nt, rows, g.particleDofMap);
  const RCP<CrsMatrix> NtN = product(*N, true, *N);
  NtN->resumeFill();
  NtN->scale(-1.0);
  NtN->fillComplete(NtN->getDomainMap(), NtN->getRangeMap());
  layout.constraintNodes = restrictRows(*NtN, rows, g.nodeDofMap);
  layout.enforcement = enforcement_;
  layout.penaltyFactor = penaltyFactor_;

  layout.weights = PartitionWeights::compute(partition_, g.particleX, g.nodeX);
  return layout;
}

void registerArlequinCoupling(CouplingStrategyRegistry& registry) {
  registry.add(
      "Arlequin", "both models on the overlap, glued by Lagrange multipliers or a penalty",
      [] {
        auto valid = Teuchos::rcp(new Teuchos::ParameterList("Coupling"));
        valid->sublist("Energy Partition", false, "Bridging Scale, Arlequin: w_DE across the overlap")
            .setParameters(*EnergyPartition::getValidParameters());
        valid->sublist("Arlequin", false, "Arlequin: the overlap and the constraint")
            .setParameters(*ArlequinCoupling::getValidParameters());
        return Teuchos::RCP<const Teuchos::ParameterList>(valid);
      },
      [](Teuchos::ParameterList& coupling) -> std::unique_ptr<CouplingStrategy> {
        return std::make_unique<ArlequinCoupling>(coupling);
      });
}

}  // namespace grainbridge::coupling
