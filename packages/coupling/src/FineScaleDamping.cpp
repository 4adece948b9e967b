#include "grainbridge/coupling/FineScaleDamping.hpp"

#include <algorithm>
#include <cmath>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/coupling/BridgingScaleProjection.hpp"
#include "grainbridge/coupling/GhostParticleInterpolation.hpp"
#include "grainbridge/coupling/SparseOperators.hpp"

namespace grainbridge::coupling {
namespace {

const char* const kTypeNone = "None";
const char* const kTypeFineScale = "Fine Scale";

using ProfileValidator = Teuchos::StringToIntegralParameterEntryValidator<FineScaleDamping::Profile>;

}  // namespace

const std::string& FineScaleDamping::listName() {
  static const std::string name = "Handshake Damping";
  return name;
}

void FineScaleDamping::addValidParameters(Teuchos::ParameterList& coupling) {
  Teuchos::ParameterList& d = coupling.sublist(
      listName(), false,
      "Bridging Scale: a damping band on the fine-scale part of the particle motion in B-hat = [a, b] "
      "(docs/theory/coupling.md, \"A non-reflecting handshake\")");
  Teuchos::setStringToIntegralParameter<int>(
      "Type", kTypeNone,
      "None, or Fine Scale: the band's particles feel g = F^T C F v, F = I - N P (the bridging-scale "
      "fine scale); refused by strategies without such a band (Interface, Arlequin)",
      Teuchos::tuple<std::string>(kTypeNone, kTypeFineScale), &d);
  d.set("Coefficient", 1.0,
        "c_max / sqrt(k m): the dashpot per particle at the continuum side of the band, relative to the "
        "chain's impedance sqrt(k m) (k the axial bond stiffness, m the particle mass); > 0");
  Teuchos::setStringToIntegralParameter<Profile>(
      "Profile", "Quadratic",
      "phi(xi) of the dashpots across the band, xi = (x - a) / (b - a): Quadratic xi^2, Cosine "
      "(1 - cos(pi xi)) / 2, Linear xi, Constant 1",
      Teuchos::tuple<std::string>("Quadratic", "Cosine", "Linear", "Constant"),
      Teuchos::tuple<Profile>(Profile::Quadratic, Profile::Cosine, Profile::Linear, Profile::Constant), &d);
}

bool FineScaleDamping::requested(const Teuchos::ParameterList& coupling) {
  return coupling.sublist(listName()).get<std::string>("Type") != kTypeNone;
}

std::unique_ptr<FineScaleDamping> FineScaleDamping::create(Teuchos::ParameterList& coupling,
                                                           const std::string& strategyName,
                                                           const CoupledGeometry& geometry, const DampingBand& band,
                                                           double bondStiffness) {
  Teuchos::ParameterList& d = coupling.sublist(listName());
  const double coefficient = getPositive(d, "Coefficient");  // checked with Type = None too
  if (!requested(coupling)) return nullptr;
  if (band.empty())
    throw InputError(parameterPath(d, "Type") + " = \"" + kTypeFineScale + "\": Coupling->Strategy \"" +
                     strategyName +
                     "\" has no band of free particles whose motion drives the continuum's nodes to damp "
                     "(allowed for it: \"" + kTypeNone + "\"; the fine-scale damping needs Strategy \"Bridging Scale\" "
                     "with a prescribed overlap, a != b)");
  const auto validator = Teuchos::rcp_dynamic_cast<const ProfileValidator>(d.getEntry("Profile").validator(), true);
  return std::make_unique<FineScaleDamping>(geometry, band, validator->getIntegralValue(d.get<std::string>("Profile")),
                                            coefficient, bondStiffness);
}

double FineScaleDamping::profileValue(Profile profile, double xi) {
  xi = std::clamp(xi, 0.0, 1.0);
  switch (profile) {
    case Profile::Constant: return 1.0;
    case Profile::Linear: return xi;
    case Profile::Quadratic: return xi * xi;
    case Profile::Cosine: return 0.5 * (1.0 - std::cos(M_PI * xi));
  }
  return 0.0;
}

FineScaleDamping::FineScaleDamping(const CoupledGeometry& g, const DampingBand& band, Profile profile,
                                   double coefficient, double bondStiffness) {
  const RCP<const Map>& dofs = g.particleDofMap;
  std::vector<char> inBand(g.particleX.size(), 0);
  for (long long p : band.particles) inBand[static_cast<size_t>(p)] = 1;
  // C = diag(gamma(x_p) M_p), gamma = Coefficient sqrt(k / m_p) phi(xi_p).
  auto C = rcp(new Vector(dofs));
  double localMax = 0.0;
  {
    auto c = C->getLocalViewHost(Tpetra::Access::OverwriteAll);
    const double width = band.end - band.start;
    for (size_t i = 0; i < dofs->getNodeNumElements(); ++i) {
      const GO dof = dofs->getGlobalElement(static_cast<LO>(i));
      const size_t p = static_cast<size_t>(dof / kDofsPerPoint);
      c(i, 0) = 0.0;
      if (!inBand[p]) continue;
      const double m = g.particleMass[kDofsPerPoint * p];
      const double rate = coefficient * std::sqrt(bondStiffness / m);
      localMax = std::max(localMax, rate);
      // xi runs from 0 at start to 1 at end in either direction (width < 0: Continuum Side = Left).
      const double xi = width != 0.0 ? (g.particleX[p] - band.start) / width : 1.0;
      c(i, 0) = rate * profileValue(profile, xi) * g.particleMass[static_cast<size_t>(dof)];
    }
  }
  Teuchos::reduceAll<int, double>(*dofs->getComm(), Teuchos::REDUCE_MAX, localMax, Teuchos::outArg(maxRate_));
  C_ = C;

  // F = I_S - N P: the projection D-hat = P Q onto the band's nodes (rows: their dofs), embedded
  // in the FE all-dof map so that N (domain: FE all dofs) can follow it.
  const BridgingScaleProjection projection(band.nodes, band.particles, g.particleX, g.particleMass, dofs, g.nodeX,
                                           g.nodeDofMap);
  MatrixBuilder pAll;
  pAll.addRows(*projection.matrix());
  const RCP<CrsMatrix> P = pAll.build(g.nodeDofMap, dofs, g.nodeDofMap);
  const GhostParticleInterpolation N(band.particles, g.particleX, dofs, g.nodeX, g.nodeDofMap);
  MatrixBuilder f;
  for (size_t i = 0; i < dofs->getNodeNumElements(); ++i) {
    const GO dof = dofs->getGlobalElement(static_cast<LO>(i));
    if (inBand[static_cast<size_t>(dof / kDofsPerPoint)]) f.add(dof, dof, 1.0);
  }
  f.addRows(*product(*N.matrix(), false, *P), -1.0);
  const RCP<CrsMatrix> F = f.build(dofs, dofs, dofs);
  F_ = F;
  // K_d = F^T (C F).
  auto CF = rcp(new CrsMatrix(*F, Teuchos::Copy));
  CF->leftScale(*C);
  Kd_ = product(*F, true, *CF);
}

void FineScaleDamping::force(const Vector& v, Vector& g) const { Kd_->apply(v, g); }

}  // namespace grainbridge::coupling
