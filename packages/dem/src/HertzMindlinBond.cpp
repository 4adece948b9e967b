#include "grainbridge/dem/HertzMindlinBond.hpp"

#include <cmath>
#include <memory>

#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/dem/BondLawRegistry.hpp"
#include "grainbridge/dem/BondSweep.hpp"

namespace grainbridge::dem {

HertzMindlinBond::HertzMindlinBond(double Estar, double Gstar, double Rstar, double delta0)
    : Estar_(Estar), Gstar_(Gstar), Rstar_(Rstar), delta0_(delta0), sqrtR_(std::sqrt(Rstar)) {
  // Everything derives from delta0: nothing else to precompute.
}

double HertzMindlinBond::effectiveModulus(double Ea, double nua, double Eb, double nub) {
  return 1.0 / ((1.0 - nua * nua) / Ea + (1.0 - nub * nub) / Eb);
}

double HertzMindlinBond::effectiveShearModulus(double Ea, double nua, double Eb, double nub) {
  return 1.0 / (2.0 * (2.0 - nua) * (1.0 + nua) / Ea + 2.0 * (2.0 - nub) * (1.0 + nub) / Eb);
}

double HertzMindlinBond::normalForce(double delta) const {
  return 4.0 / 3.0 * Estar_ * sqrtR_ * delta * std::sqrt(delta);
}

double HertzMindlinBond::sectionRadius() const { return std::sqrt(Rstar_ * delta0_); }

void HertzMindlinBond::referenceStiffness(double k[3]) const {
  const double a = std::sqrt(Rstar_ * delta0_);
  k[0] = 2.0 * Estar_ * a;
  k[1] = 8.0 * Gstar_ * a;
  k[2] = 0.5 * Estar_ * a * a * a;
}

bool HertzMindlinBond::evaluate(double dn, double dt, double dw, Response& r) const {
  const double delta = delta0_ - dn;
  if (!(delta > 0.0)) return false;
  const double s = std::sqrt(delta);
  const double R32 = Rstar_ * sqrtR_;
  // Hertz part relative to the glued state, written without cancellation: with s = sqrt(delta),
  // s0 = sqrt(delta0) and s - s0 = -dn / (s + s0),
  //   V(delta) - V(delta0) + F_n(delta0) dn = 8/15 C (dn / (s + s0))^2 (s^3 + 2 s0 s^2 + 3 s0^2 s + 3/2 s0^3),
  //   F_n(delta0) - F_n(delta)             = 4/3 C dn / (s + s0) (s^2 + s s0 + s0^2),   C = E* sqrt(R*).
  // Forming V(delta) - V(delta0) directly would lose everything below eps * F_n(delta0) (the
  // preload) and make small load increments on a glued chain pure round-off.
  const double C = Estar_ * sqrtR_;
  const double s0 = std::sqrt(delta0_);
  const double ratio = dn / (s + s0);
  const double Un = 8.0 / 15.0 * C * ratio * ratio * (delta * s + 2 * s0 * delta + 3 * delta0_ * s + 1.5 * delta0_ * s0);
  const double dUn = 4.0 / 3.0 * C * ratio * (delta + s * s0 + delta0_);
  const double V2 = 2.0 * C * s;  // k_n = dF_n/ddelta = 2 E* a
  // k_t = 8 G* sqrt(R*) delta^(1/2) and k_b = 1/2 E* R*^(3/2) delta^(3/2), with derivatives.
  const double kt = 8.0 * Gstar_ * sqrtR_ * s;
  const double kt1 = 4.0 * Gstar_ * sqrtR_ / s;
  const double kt2 = -2.0 * Gstar_ * sqrtR_ / (delta * s);
  const double kb = 0.5 * Estar_ * R32 * delta * s;
  const double kb1 = 0.75 * Estar_ * R32 * s;
  const double kb2 = 0.375 * Estar_ * R32 / s;
  // U(dn, dt, dw) with d/d(dn) = -d/d(delta).
  r.energy = Un + 0.5 * kt * dt * dt + 0.5 * kb * dw * dw;
  r.gradient[0] = dUn - 0.5 * kt1 * dt * dt - 0.5 * kb1 * dw * dw;
  r.gradient[1] = kt * dt;
  r.gradient[2] = kb * dw;
  r.hessian[0] = V2 + 0.5 * kt2 * dt * dt + 0.5 * kb2 * dw * dw;
  r.hessian[1] = r.hessian[3] = -kt1 * dt;
  r.hessian[2] = r.hessian[6] = -kb1 * dw;
  r.hessian[4] = kt;
  r.hessian[5] = r.hessian[7] = 0.0;
  r.hessian[8] = kb;
  return true;
}

bool HertzMindlinBond::evaluateGradient(double dn, double dt, double dw, double gradient[3]) const {
  Response r;
  if (!HertzMindlinBond::evaluate(dn, dt, dw, r)) return false;
  for (int i = 0; i < 3; ++i) gradient[i] = r.gradient[i];
  return true;
}

void HertzMindlinBond::sweep(BondSweep& sweep) const { sweep.run(*this); }

void registerHertzMindlinBond(BondLawRegistry& registry) {
  registry.add(
      "Hertz-Mindlin", "glued Hertz-Mindlin contact (nonlinear, from E, nu and the radii)",
      [] { return Teuchos::RCP<const Teuchos::ParameterList>(Teuchos::rcp(new Teuchos::ParameterList("Bond"))); },
      [](const Teuchos::ParameterList& bond, const BondGeometry& g) -> std::shared_ptr<const BondLaw> {
        // A Hertz contact without overlap has no stiffness: 0 < delta0 <= min radius / 2.
        requireInRange(bond, "Initial Overlap", g.initialOverlap, 0.0, 0.5 * g.minimumRadius);
        // The pair's E*, G* and R* (Johnson 1985, eqs. 4.22-4.23; Mindlin 1949): per-pair values
        // of a heterogeneous chain (docs/theory/dem-bonds.md, section 7).
        const double Ea = g.youngsModulus, nua = g.poissonsRatio, Eb = g.youngsModulusB, nub = g.poissonsRatioB;
        return std::make_shared<HertzMindlinBond>(HertzMindlinBond::effectiveModulus(Ea, nua, Eb, nub),
                                                  HertzMindlinBond::effectiveShearModulus(Ea, nua, Eb, nub),
                                                  HertzMindlinBond::effectiveRadius(g.radiusA, g.radiusB),
                                                  g.initialOverlap);
      });
}

}  // namespace grainbridge::dem
