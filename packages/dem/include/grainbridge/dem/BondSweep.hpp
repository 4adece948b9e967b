#pragma once
/// \file BondSweep.hpp
/// \brief A run of bonds of one law type in a CellForceSweep, evaluated by a loop compiled for
/// that type, and the bond evaluations it shares with ParticleChainKernel's per-cell path.

#include "grainbridge/core/CellForceSweep.hpp"
#include "grainbridge/dem/BondKinematics.hpp"
#include "grainbridge/dem/BondLaw.hpp"
#include "grainbridge/dem/ParticleChain.hpp"
#include "grainbridge/dem/ParticleChainKernel.hpp"

namespace grainbridge::dem {

/// RunError naming bond \p cell, whose Hertz law refused the normal opening \p dn (separated).
[[noreturn]] void throwSeparatedBond(const ParticleChain& chain, long long cell, double dn);

/// The law of bond \p cell at d = (dn, dt, dw): everything, or only the gradient when \p full is
/// false (explicit dynamics needs neither energy nor Hessian). \p Law is the law's concrete type
/// (its calls are then direct, and inlined where its definition is visible) or BondLaw itself
/// (virtual calls).
template <class Law>
inline void evaluateBondLaw(const Law& law, const ParticleChain& chain, long long cell, const double d[3], bool full,
                            BondLaw::Response& r) {
  const bool ok = full ? law.evaluate(d[0], d[1], d[2], r) : law.evaluateGradient(d[0], d[1], d[2], r.gradient);
  if (!ok) throwSeparatedBond(chain, cell, d[0]);
}

/// The cell's outputs from the bond response \p r: f = B^T g, K = B^T H B (seed eqs. 1-4).
inline void writeBondOutputs(const BondKinematics& kin, const BondLaw::Response& r, double* energy, double* gradient,
                             double* hessian) {
  if (energy) *energy = r.energy;
  if (gradient) kin.forces(r.gradient, gradient);
  if (hessian) kin.stiffness(r.hessian, hessian);
}

/// The kinematics (lever arms) of bond \p cell.
inline BondKinematics bondKinematics(const ParticleChain& chain, long long cell) {
  BondKinematics k{};
  chain.leverArms(cell, k.la, k.lb);
  return k;
}

/// f = B^T dU/d(dn, dt, dw) of an unbreakable bond at its particles' dofs \p q (6 values).
template <class Law>
inline void bondGradient(const Law& law, const ParticleChain& chain, long long cell, const double* q,
                         double* gradient) {
  const BondKinematics kin = bondKinematics(chain, cell);
  double d[3];
  kin.displacements(q, d);
  // The gradient alone, not a whole Response, whose energy and Hessian would be zeroed per bond
  // for nothing (13 stores the compiler keeps wherever the law is not inlined).
  double g[3];
  if (!law.evaluateGradient(d[0], d[1], d[2], g)) throwSeparatedBond(chain, cell, d[0]);
  kin.forces(g, gradient);
}

/// A breakable bond from its \p committed history (ParticleChainKernel's four variables) to its
/// \p trial one: intact, it responds with \p law and breaks when its forces exceed its strength
/// (BondFailureModel), its particles then responding, in the same evaluation, as a
/// FrictionalContact whose tangential spring starts unloaded; broken, it is that contact.
/// docs/theory/dem-bonds.md, section 6. Any output may be null.
template <class Law>
void breakableBondResponse(const Law& law, const ParticleChain& chain, long long cell, const double* q,
                           const double* committed, double* trial, double* energy, double* gradient,
                           double* hessian) {
  using K = ParticleChainKernel;
  for (int i = 0; i < K::kHistorySize; ++i) trial[i] = committed[i];
  const BondFailureModel& failure = *chain.failure();
  const BondKinematics kin = bondKinematics(chain, cell);
  double d[3];
  kin.displacements(q, d);
  const FrictionalContact& contact = failure.contact(cell);
  FrictionalContact::Result c;
  if (committed[K::kState] == kIntact) {
    BondLaw::Response r;
    evaluateBondLaw(law, chain, cell, d, energy || hessian, r);
    const int mode = failure.failureMode(cell, r.gradient);
    if (mode == kIntact) {
      writeBondOutputs(kin, r, energy, gradient, hessian);
      return;
    }
    // Breaks at this state: the bond's stored energy less the contact's (whose tangential spring
    // starts unloaded, slip = dt) is released.
    if (!(energy || hessian)) evaluateBondLaw(law, chain, cell, d, true, r);
    trial[K::kState] = mode;
    contact.evaluate(d[0], d[1], d[1], c);
    trial[K::kSlip] = c.slip;
    trial[K::kBreakEnergy] = r.energy - c.response.energy;
  } else {
    contact.evaluate(d[0], d[1], committed[K::kSlip], c);
    trial[K::kSlip] = c.slip;
    trial[K::kFrictionWork] = committed[K::kFrictionWork] + c.frictionWork;
  }
  writeBondOutputs(kin, c.response, energy, gradient, hessian);
}

/// \brief Bonds [first, end) of a CellForceSweep whose laws all have one concrete type: the
/// kernel finds the runs once per chain (ParticleChainKernel) and hands each to its first law's
/// BondLaw::sweep, one virtual call per run, which calls run() with its own type. The loop is
/// then compiled for that type: no virtual call per bond, the law's evaluation inlined where
/// its definition is visible (the law's own file). With \p sharedLaw every bond of the run is the
/// one law object (a uniform chain), whose constants the loop then keeps; otherwise each bond's
/// object is read (a heterogeneous chain: same type, other constants).
class BondSweep {
 public:
  BondSweep(const ParticleChain& chain, CellForceSweep& cells, long long first, long long end, bool sharedLaw)
      : chain_(chain), cells_(cells), first_(first), end_(end), shared_(sharedLaw) {}

  /// Evaluates the run with every bond's law taken as a \p Law (the dynamic type of each; BondLaw
  /// itself for the generic path, one virtual call per bond). \p law is the first bond's.
  template <class Law>
  void run(const Law& law) {
    if (shared_)
      runWith<Law>([&law](long long) -> const Law& { return law; });
    else
      runWith<Law>([this](long long c) -> const Law& { return static_cast<const Law&>(chain_.bond(c)); });
  }

 private:
  template <class Law, class LawOf>
  void runWith(LawOf lawOf) {
    const ParticleChain& chain = chain_;
    if (cells_.hasHistory())
      cells_.cells(first_, end_, [&](long long c, const double* q, const double* committed, double* trial, double* g) {
        breakableBondResponse(lawOf(c), chain, c, q, committed, trial, nullptr, g, nullptr);
      });
    else
      cells_.cells(first_, end_, [&](long long c, const double* q, const double*, double*, double* g) {
        bondGradient(lawOf(c), chain, c, q, g);
      });
  }

  const ParticleChain& chain_;
  CellForceSweep& cells_;
  long long first_, end_;
  bool shared_;
};

}  // namespace grainbridge::dem
