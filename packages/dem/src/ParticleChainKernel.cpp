#include "grainbridge/dem/ParticleChainKernel.hpp"

#include <algorithm>
#include <sstream>
#include <typeinfo>
#include <vector>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/dem/BondKinematics.hpp"
#include "grainbridge/dem/BondSweep.hpp"

namespace grainbridge::dem {

void throwSeparatedBond(const ParticleChain& chain, long long cell, double dn) {
  std::ostringstream os;
  os << "bond " << cell << " between particles " << cell << " and " << cell + 1
     << " has separated (normal opening dn = " << dn << " m exceeds the glued overlap); "
     << (chain.failure() ? "its strength was not reached first (Bond -> Tensile Strength)"
                         : "bond failure is not modelled (Bond -> Breakable)");
  throw RunError(os.str());
}

namespace {

/// Runs of consecutive bonds [first, end) whose laws have one dynamic type; shared: one object.
std::vector<ParticleChainKernel::LawRun> lawRuns(const ParticleChain& chain) {
  std::vector<ParticleChainKernel::LawRun> runs;
  for (long long b = 0; b + 1 < chain.numParticles(); ++b) {
    const BondLaw& law = chain.bond(b);
    if (!runs.empty() && typeid(law) == typeid(chain.bond(runs.back().first))) {
      runs.back().end = b + 1;
      runs.back().shared = runs.back().shared && &law == &chain.bond(runs.back().first);
      continue;
    }
    runs.push_back({b, b + 1, true});
  }
  return runs;
}

}  // namespace

ParticleChainKernel::ParticleChainKernel(std::shared_ptr<const ParticleChain> chain,
                                         std::shared_ptr<const Striker> striker)
    : chain_(std::move(chain)), striker_(std::move(striker)), runs_(lawRuns(*chain_)) {}

void ParticleChainKernel::evaluateContact(const double* q, double* energy, double* gradient,
                                          double* hessian) const {
  // Normal opening dn = -delta = q_s - q_p + g0; frictionless, no tangential displacement: only
  // V(delta) and its derivatives along the axis (the contact's tangential terms vanish with dt = 0
  // and are dropped from the tangent, which has no y or rotation entries).
  FrictionalContact::Result c;
  striker_->contact().evaluate(-striker_->overlap(q[0], q[kDofsPerPoint]), 0.0, 0.0, c);
  BondLaw::Response r;
  r.energy = c.response.energy;
  r.gradient[0] = c.response.gradient[0];
  r.hessian[0] = c.response.hessian[0];
  writeBondOutputs(BondKinematics{0.0, 0.0}, r, energy, gradient, hessian);
}

void ParticleChainKernel::evaluateCell(long long cell, const double* q, double* energy,
                                       double* gradient, double* hessian) const {
  if (isContact(cell)) {
    evaluateContact(q, energy, gradient, hessian);
    return;
  }
  if (chain_->failure()) {
    // With history: the response from the initial history, the trial discarded.
    double h0[kHistorySize], trial[kHistorySize];
    initialHistory(cell, h0);
    evaluateCellWithHistory(cell, q, h0, trial, energy, gradient, hessian);
    return;
  }
  const BondKinematics kin = bondKinematics(*chain_, cell);
  double d[3];
  kin.displacements(q, d);
  BondLaw::Response r;
  evaluateBondLaw(chain_->bond(cell), *chain_, cell, d, energy || hessian, r);
  writeBondOutputs(kin, r, energy, gradient, hessian);
}

void ParticleChainKernel::internalForces(CellForceSweep& sweep) const {
  // The bonds, run by run: one virtual call per run of one law type (BondLaw::sweep), which
  // runs the bond loop compiled for that type. Then the striker's contact, the last cell.
  const long long first = sweep.firstCell(), end = sweep.endCell();
  const long long bondsEnd = std::min(end, chain_->numParticles() - 1);
  for (const LawRun& run : runs_) {
    const long long a = std::max(first, run.first), b = std::min(bondsEnd, run.end);
    if (a >= b) continue;
    BondSweep bonds(*chain_, sweep, a, b, run.shared);
    chain_->bond(a).sweep(bonds);
  }
  if (end > std::max(first, bondsEnd))
    sweep.cells(std::max(first, bondsEnd), end,
                [this](long long, const double* q, const double* committed, double* trial, double* g) {
                  if (trial)  // elastic, its history stays as committed
                    for (int i = 0; i < kHistorySize; ++i) trial[i] = committed[i];
                  evaluateContact(q, nullptr, g, nullptr);
                });
  sweep.finish();
}

std::vector<std::string> ParticleChainKernel::historyNames() const {
  if (!chain_->failure()) return {};
  return {"bond_state", "slip", "friction_work", "break_energy"};
}

std::vector<int> ParticleChainKernel::dissipationVariables() const {
  if (!chain_->failure()) return {};
  return {kFrictionWork, kBreakEnergy};
}

void ParticleChainKernel::initialHistory(long long cell, double* h) const {
  for (int i = 0; i < historySize(); ++i) h[i] = 0.0;
  if (chain_->failure() && !isContact(cell) && chain_->failure()->startsBroken(cell)) h[kState] = kUnbonded;
}

void ParticleChainKernel::evaluateCellWithHistory(long long cell, const double* q, const double* committed,
                                                  double* trial, double* energy, double* gradient,
                                                  double* hessian) const {
  if (isContact(cell)) {  // elastic, no history of its own
    for (int i = 0; i < kHistorySize; ++i) trial[i] = committed[i];
    evaluateContact(q, energy, gradient, hessian);
    return;
  }
  breakableBondResponse(chain_->bond(cell), *chain_, cell, q, committed, trial, energy, gradient, hessian);
}

void ParticleChainKernel::committedBranchGradient(long long cell, const double* q, const double* committed,
                                                  double* gradient) const {
  if (!isContact(cell) && committed[kState] == kIntact) {
    bondGradient(chain_->bond(cell), *chain_, cell, q, gradient);
    return;
  }
  double trial[kHistorySize];
  evaluateCellWithHistory(cell, q, committed, trial, nullptr, gradient, nullptr);
}

void ParticleChainKernel::pointMass(long long point, double* m) const {
  if (point == chain_->numParticles()) {  // the striker
    m[0] = m[1] = striker_->mass();
    m[2] = striker_->rotationalInertia();
    return;
  }
  m[0] = m[1] = chain_->mass(point);
  m[2] = chain_->rotationalInertia(point);
}

}  // namespace grainbridge::dem
