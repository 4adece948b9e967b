#include "grainbridge/dem/HertzMindlinBond.hpp"

#include <cmath>
#include <memory>

#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/dem/BondLawRegistry.hpp"
#include "grainbridge/dem/BondSweep.hpp"

namespace grainbridge::dem {

HertzMindlinBond::HertzMindlinBond(double Estar, double Gstar, double Rstar, double delta0)
    : Estar_(Estar),
      Gstar_(Gstar),
      Rstar_(Rstar),
      delta0_(delta0),
      sqrtR_(std::sqrt(Rstar)),
      s0_(std::sqrt(delta0)),
      C_(Estar * sqrtR_),
      R32_(Rstar * sqrtR_) {}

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

inline bool HertzMindlinBond::gradientTerms(double dn, GradientTerms& t) const {
  t.delta = delta0_ - dn;
  if (!(t.delta > 0.0)) return false;
  t.s = std::sqrt(t.delta);
  // Hertz part relative to the glued state, written without cancellation: with s = sqrt(delta),
  // s0 = sqrt(delta0) and s - s0 = -dn / (s + s0),
  //   V(delta) - V(delta0) + F_n(delta0) dn = 8/15 C (dn / (s + s0))^2 (s^3 + 2 s0 s^2 + 3 s0^2 s + 3/2 s0^3),
  //   F_n(delta0) - F_n(delta)             = 4/3 C dn / (s + s0) (s^2 + s s0 + s0^2),   C = E* sqrt(R*).
  // Forming V(delta) - V(delta0) directly would lose everything below eps * F_n(delta0) (the
  // preload) and make small load increments on a glued chain pure round-off.
  t.ratio = dn / (t.s + s0_);
  t.dUn = 4.0 / 3.0 * C_ * t.ratio * (t.delta + t.s * s0_ + delta0_);
  // k_t = 8 G* sqrt(R*) delta^(1/2) and k_b = 1/2 E* R*^(3/2) delta^(3/2), with first derivatives.
  t.kt = 8.0 * Gstar_ * sqrtR_ * t.s;
  t.kt1 = 4.0 * Gstar_ * sqrtR_ / t.s;
  t.kb = 0.5 * Estar_ * R32_ * t.delta * t.s;
  t.kb1 = 0.75 * Estar_ * R32_ * t.s;
  return true;
}

inline void HertzMindlinBond::gradientOf(const GradientTerms& t, double dt, double dw, double gradient[3]) {
  // d/d(dn) = -d/d(delta)
  gradient[0] = t.dUn - 0.5 * t.kt1 * dt * dt - 0.5 * t.kb1 * dw * dw;
  gradient[1] = t.kt * dt;
  gradient[2] = t.kb * dw;
}

bool HertzMindlinBond::evaluate(double dn, double dt, double dw, Response& r) const {
  GradientTerms t;
  if (!gradientTerms(dn, t)) return false;
  const double delta = t.delta, s = t.s;
  const double Un = 8.0 / 15.0 * C_ * t.ratio * t.ratio * (delta * s + 2 * s0_ * delta + 3 * delta0_ * s + 1.5 * delta0_ * s0_);
  const double V2 = 2.0 * C_ * s;  // k_n = dF_n/ddelta = 2 E* a
  const double kt2 = -2.0 * Gstar_ * sqrtR_ / (delta * s);
  const double kb2 = 0.375 * Estar_ * R32_ / s;
  r.energy = Un + 0.5 * t.kt * dt * dt + 0.5 * t.kb * dw * dw;
  gradientOf(t, dt, dw, r.gradient);
  r.hessian[0] = V2 + 0.5 * kt2 * dt * dt + 0.5 * kb2 * dw * dw;
  r.hessian[1] = r.hessian[3] = -t.kt1 * dt;
  r.hessian[2] = r.hessian[6] = -t.kb1 * dw;
  r.hessian[4] = t.kt;
  r.hessian[5] = r.hessian[7] = 0.0;
  r.hessian[8] = t.kb;
  return true;
}

bool HertzMindlinBond::evaluateGradient(double dn, double dt, double dw, double gradient[3]) const {
  // Only what the gradient needs: the explicit force loop's call, without the energy and the
  // Hessian's two further divisions (the same expressions as evaluate(), so the same numbers).
  GradientTerms t;
  if (!gradientTerms(dn, t)) return false;
  gradientOf(t, dt, dw, gradient);
  return true;
}

// flatten: the loop inlines the law (GCC keeps evaluateGradient out of line otherwise, a call per bond).
[[gnu::flatten]] void HertzMindlinBond::sweep(BondSweep& sweep) const { sweep.run(*this); }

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
