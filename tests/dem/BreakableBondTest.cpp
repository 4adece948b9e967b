// Breakable bonds and the frictional contact of broken ones (issue 14, item 1), on one bond
// through ParticleChainKernel's history interface, committed by hand after every load step of
// a displacement ramp: the bond breaks exactly at its strength (tension, shear, bending, and
// tension with bending), a Coulomb contact starts to slide exactly at mu F_n and its friction
// work is mu F_n times the slip distance, the contact's tangent is its derivative, bad input is
// refused naming the parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Teuchos_Array.hpp>

#include "ChainFixtures.hpp"
#include "InputErrorOf.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/dem/BondFailureModel.hpp"
#include "grainbridge/dem/FrictionalContact.hpp"
#include "grainbridge/dem/HertzMindlinBond.hpp"
#include "grainbridge/dem/ParticleChain.hpp"
#include "grainbridge/dem/ParticleChainKernel.hpp"

using namespace grainbridge;
using dem::ParticleChainKernel;

namespace {

constexpr double E = 2.9e10, nu = 0.25, R = 5.0e-4;

/// Two particles of radius R with a breakable bond of law \p law (Parallel Bond: delta0 = 0;
/// Hertz-Mindlin: delta0 = 1e-3 R).
Teuchos::ParameterList pairList(const std::string& law, double sigmaC, double tauC, double mu = 0.5,
                                bool unbonded = false) {
  auto de = test::chainList(2, law, R);
  Teuchos::ParameterList& bond = de.sublist("Bond");
  if (law == "Parallel Bond") bond.set("Initial Overlap", 0.0);
  bond.set("Breakable", true);
  bond.set("Tensile Strength", sigmaC);
  bond.set("Shear Strength", tauC);
  bond.set("Friction Coefficient", mu);
  if (unbonded) bond.set("Unbonded Pairs", Teuchos::Array<int>(1, 0));
  return de;
}

std::shared_ptr<const dem::ParticleChain> chainOf(Teuchos::ParameterList de) {
  validateAndSetDefaults(de, *dem::ParticleChain::getValidParameters());
  return std::make_shared<const dem::ParticleChain>(de);
}

/// Bond 0 of a two-particle chain, loaded by (dn, dt, dw) with particle 0 at rest; commit()
/// accepts the last evaluation.
struct Bond {
  explicit Bond(const Teuchos::ParameterList& de) : chain(chainOf(de)), kernel(chain) {
    kernel.initialHistory(0, committed);
    kernel.initialHistory(0, trial);
    chain->leverArms(0, la, lb);
  }
  /// Evaluates at (dn, dt, dw); g = (F_n, F_t, M), the bond forces on particle 1.
  void evaluate(double dn, double dt, double dw) {
    const double q[6] = {0, 0, 0, dn, dt + lb * dw, dw};  // dt = q_y^b - l_b omega^b
    double f[6];
    kernel.evaluateCellWithHistory(0, q, committed, trial, &energy, f, nullptr);
    g[0] = f[3];
    g[1] = f[4];
    g[2] = f[5] + lb * f[4];
  }
  void commit() {
    for (int i = 0; i < ParticleChainKernel::kHistorySize; ++i) committed[i] = trial[i];
  }
  int state() const { return static_cast<int>(trial[ParticleChainKernel::kState]); }

  std::shared_ptr<const dem::ParticleChain> chain;
  ParticleChainKernel kernel;
  double la = 0, lb = 0;
  double committed[ParticleChainKernel::kHistorySize], trial[ParticleChainKernel::kHistorySize];
  double g[3] = {0, 0, 0}, energy = 0.0;
};

/// Parallel bond constants (docs/theory/dem-bonds.md): R_bar = R, L = 2R, A = pi R^2,
/// I = pi R^4 / 4, k_n = E A / L, k_t = k_n / 2.5, k_b = E I / L.
struct Parallel {
  double A = kPi * R * R, I = 0.25 * kPi * R * R * R * R, L = 2 * R;
  double kn = E * A / L, kt = kn / 2.5, kb = E * I / L;
};

// The ramp's increment is chosen incommensurate with the breaking value (x* / h = 37.3), so
// the bracket x_{k-1} <= x* < x_k is strict and decided by the criterion, not by rounding.
constexpr double kStepsToBreak = 37.3;

/// Ramps one relative displacement x in steps of h = x* / 37.3 (\p at(x) evaluates the bond,
/// the other two displacements fixed), committing every step the bond survives, until it breaks;
/// expects the break in step 38, the one that brackets \p xStar (x_37 <= x* < x_38). Returns h.
template <class At>
double rampUntilBroken(Bond& b, double xStar, const At& at) {
  const double h = xStar / kStepsToBreak;
  int k = 1;
  for (; k <= 100; ++k) {
    at(k * h);
    if (b.state() != dem::kIntact) break;
    b.commit();
  }
  EXPECT_EQ(k, 38);
  EXPECT_LE((k - 1) * h, xStar);
  EXPECT_GT(k * h, xStar);
  return h;
}

}  // namespace

TEST(BreakableBond, BreaksInTensionExactlyAtItsStrength) {
  const double sigmaC = 1.0e6;
  Bond b(pairList("Parallel Bond", sigmaC, 1.0e12));
  const Parallel p;
  const double dnStar = sigmaC * p.A / p.kn;  // F_n / A = sigma_c
  const double h = rampUntilBroken(b, dnStar, [&](double x) { b.evaluate(x, 0.0, 0.0); });
  const int k = 38;
  EXPECT_EQ(b.state(), dem::kBrokenInTension);
  // Broken and open: no force, no energy; the bond's stored energy 1/2 k_n dn^2 was released.
  EXPECT_EQ(b.g[0], 0.0);
  EXPECT_EQ(b.energy, 0.0);
  const double released = 0.5 * p.kn * (k * h) * (k * h);
  EXPECT_NEAR(b.trial[ParticleChainKernel::kBreakEnergy], released, 1e-12 * released);
  // Irreversible: back at the reference state the pair stays broken (touching, no force).
  b.commit();
  b.evaluate(0.0, 0.0, 0.0);
  EXPECT_EQ(b.state(), dem::kBrokenInTension);
  EXPECT_EQ(b.g[0], 0.0);
}

TEST(BreakableBond, BreaksInShearExactlyAtItsStrength) {
  const double tauC = 2.0e6, c = 1.0e-8;  // sheared under a compression c
  Bond b(pairList("Parallel Bond", 1.0e12, tauC));
  const Parallel p;
  const double dtStar = tauC * p.A / p.kt;  // |F_t| / A = tau_c
  const double h = rampUntilBroken(b, dtStar, [&](double x) { b.evaluate(-c, x, 0.0); });
  const int k = 38;
  EXPECT_EQ(b.state(), dem::kBrokenInShear);
  // Now a Hertz contact at overlap c whose tangential spring starts unloaded: F_t = 0,
  // F_n = -4/3 E* sqrt(R*) c^(3/2) (repulsive), U = 8/15 E* sqrt(R*) c^(5/2).
  const double Cs = dem::HertzMindlinBond::effectiveModulus(E, nu, E, nu) * std::sqrt(0.5 * R);
  EXPECT_EQ(b.g[1], 0.0);
  EXPECT_NEAR(b.g[0], -4.0 / 3.0 * Cs * c * std::sqrt(c), 1e-13 * 4.0 / 3.0 * Cs * c * std::sqrt(c));
  const double contactEnergy = 8.0 / 15.0 * Cs * c * c * std::sqrt(c);
  EXPECT_NEAR(b.energy, contactEnergy, 1e-13 * contactEnergy);
  const double bondEnergy = 0.5 * p.kn * c * c + 0.5 * p.kt * (k * h) * (k * h);
  EXPECT_NEAR(b.trial[ParticleChainKernel::kBreakEnergy], bondEnergy - contactEnergy, 1e-12 * bondEnergy);
}

TEST(BreakableBond, BreaksInBendingExactlyAtItsStrength) {
  const double sigmaC = 1.0e6;
  Bond b(pairList("Parallel Bond", sigmaC, 1.0e12));
  const Parallel p;
  const double dwStar = sigmaC * p.I / (R * p.kb);  // |M| R_bar / I = sigma_c
  const double h = rampUntilBroken(b, dwStar, [&](double x) { b.evaluate(0.0, 0.0, x); });
  const int k = 38;
  EXPECT_EQ(b.state(), dem::kBrokenInBending);
  EXPECT_EQ(b.g[2], 0.0);  // no rolling resistance
  const double released = 0.5 * p.kb * (k * h) * (k * h);
  EXPECT_NEAR(b.trial[ParticleChainKernel::kBreakEnergy], released, 1e-12 * released);
}

TEST(BreakableBond, TensionAndBendingAddOnTheRim) {
  // Potyondy & Cundall's sigma = F_n / A + |M| R / I: under a tension of 0.4 sigma_c A the bond
  // breaks when the bending stress reaches 0.6 sigma_c (bending-dominated).
  const double sigmaC = 1.0e6;
  Bond b(pairList("Parallel Bond", sigmaC, 1.0e12));
  const Parallel p;
  const double dn = 0.4 * sigmaC * p.A / p.kn, dwStar = 0.6 * sigmaC * p.I / (R * p.kb);
  rampUntilBroken(b, dwStar, [&](double x) { b.evaluate(dn, 0.0, x); });
  EXPECT_EQ(b.state(), dem::kBrokenInBending);
}

TEST(BreakableBond, HertzBondBreaksInTensionAtItsStrength) {
  // Glued Hertz bond: tension F(dn) = F_n(delta0) - F_n(delta0 - dn) on the glued contact disc
  // a0 = sqrt(R* delta0); F = sigma_c pi a0^2 at delta* = ((F_n(delta0) - F*) / (4/3 C))^(2/3).
  const double sigmaC = 1.0e8;
  Bond b(pairList("Hertz-Mindlin", sigmaC, 1.0e12));
  const double Rs = 0.5 * R, delta0 = 1.0e-3 * R;
  const double C = dem::HertzMindlinBond::effectiveModulus(E, nu, E, nu) * std::sqrt(Rs);
  const double Fstar = sigmaC * kPi * Rs * delta0, F0 = 4.0 / 3.0 * C * std::pow(delta0, 1.5);
  ASSERT_LT(Fstar, F0);  // breaks before the glued spheres separate
  const double dnStar = delta0 - std::pow((F0 - Fstar) / (4.0 / 3.0 * C), 2.0 / 3.0);
  rampUntilBroken(b, dnStar, [&](double x) { b.evaluate(x, 0.0, 0.0); });
  EXPECT_EQ(b.state(), dem::kBrokenInTension);
}

TEST(FrictionalContact, StickSlipStartsAtMuFnAndDissipatesMuFnTimesTheSlip) {
  // An unbonded pair pressed together by a fixed overlap c and sheared back and forth: the
  // tangential spring k_t = 8 G* sqrt(R* c) sticks while k_t u <= mu F_n, F_n = 4/3 C c^(3/2),
  // then slides at |F_t| = mu F_n. Slip onset u* = mu F_n / k_t; out to +60 h (slip 60 h - u*),
  // back to -60 h (slip 120 h - 2 u*): friction work mu F_n (180 h - 3 u*).
  const double mu = 0.3, c = 1.0e-7;
  Bond b(pairList("Parallel Bond", 1.0, 1.0, mu, true));
  ASSERT_EQ(b.state(), dem::kUnbonded);
  const double Rs = 0.5 * R;
  const double Fn = 4.0 / 3.0 * dem::HertzMindlinBond::effectiveModulus(E, nu, E, nu) * std::sqrt(Rs) * c * std::sqrt(c);
  const double kt = 8.0 * dem::HertzMindlinBond::effectiveShearModulus(E, nu, E, nu) * std::sqrt(Rs * c);
  const double uStar = mu * Fn / kt, h = uStar / 23.7;
  int firstSlide = -1;
  for (int k = 1; k <= 60; ++k) {
    b.evaluate(-c, k * h, 0.0);
    const bool sliding = b.trial[ParticleChainKernel::kSlip] != b.committed[ParticleChainKernel::kSlip];
    if (sliding && firstSlide < 0) firstSlide = k;
    if (sliding) {
      EXPECT_NEAR(b.g[1], mu * Fn, 1e-14 * mu * Fn) << "slide at step " << k;
    } else {
      EXPECT_NEAR(b.g[1], kt * k * h, 1e-13 * mu * Fn) << "stick at step " << k;
    }
    EXPECT_LE(std::abs(b.g[1]), mu * Fn * (1 + 1e-15));
    b.commit();
  }
  ASSERT_EQ(firstSlide, 24);  // bracket: 23 h <= u* < 24 h
  EXPECT_LE((firstSlide - 1) * h, uStar);
  EXPECT_GT(firstSlide * h, uStar);
  const double out = mu * Fn * (60 * h - uStar);
  EXPECT_NEAR(b.committed[ParticleChainKernel::kFrictionWork], out, 1e-10 * out);
  for (int k = 59; k >= -60; --k) {
    b.evaluate(-c, k * h, 0.0);
    EXPECT_LE(std::abs(b.g[1]), mu * Fn * (1 + 1e-15));
    b.commit();
  }
  EXPECT_NEAR(b.g[1], -mu * Fn, 1e-14 * mu * Fn);
  const double total = mu * Fn * (180 * h - 3 * uStar);
  EXPECT_NEAR(b.committed[ParticleChainKernel::kFrictionWork], total, 1e-10 * total);
  // Pulled apart: no force, the spring unloads, nothing more is dissipated.
  b.evaluate(1.0e-9, -60 * h, 0.0);
  EXPECT_EQ(b.g[0], 0.0);
  EXPECT_EQ(b.g[1], 0.0);
  EXPECT_EQ(b.trial[ParticleChainKernel::kFrictionWork], b.committed[ParticleChainKernel::kFrictionWork]);
}

TEST(FrictionalContact, TangentIsTheDerivativeOfTheForceInStickAndSlide) {
  // Central differences of the gradient at a fixed committed slip, step 1e-6 of the state
  // scale: truncation O(1e-12) and round-off O(1e-10) relative, so 1e-7 fails only for a wrong
  // derivative. The slide tangent is not symmetric (dF_t/d(dn) = -mu dF_n/d(delta), dF_n/d(dt) = 0).
  const double Estar = dem::HertzMindlinBond::effectiveModulus(E, nu, E, nu);
  const double Gstar = dem::HertzMindlinBond::effectiveShearModulus(E, nu, E, nu);
  const dem::FrictionalContact contact(Estar, Gstar, 0.5 * R, 0.4);
  const double c = 2.0e-7;
  for (const double dt : {1.0e-9, 4.0e-7}) {  // stick, slide
    dem::FrictionalContact::Result r, rp, rm;
    contact.evaluate(-c, dt, 0.0, r);
    EXPECT_EQ(r.sliding, dt > 1.0e-8);
    const double scale[2] = {c, dt};
    double hmax = 0.0;
    for (int i = 0; i < 4; ++i) hmax = std::max(hmax, std::abs(r.response.hessian[3 * (i / 2) + i % 2]) * scale[i / 2] * scale[i % 2]);
    for (int j = 0; j < 2; ++j) {
      const double h = 1e-6 * scale[j];
      double p[2] = {-c, dt}, m[2] = {-c, dt};
      p[j] += h;
      m[j] -= h;
      contact.evaluate(p[0], p[1], 0.0, rp);
      contact.evaluate(m[0], m[1], 0.0, rm);
      for (int i = 0; i < 2; ++i) {
        const double fd = (rp.response.gradient[i] - rm.response.gradient[i]) / (2 * h);
        EXPECT_NEAR(r.response.hessian[3 * i + j] * scale[i] * scale[j], fd * scale[i] * scale[j], 1e-7 * hmax)
            << (r.sliding ? "slide" : "stick") << " H" << i << j;
      }
      if (!r.sliding) {  // sticking: the gradient is that of the stored energy
        const double fd = (rp.response.energy - rm.response.energy) / (2 * h);
        EXPECT_NEAR(r.response.gradient[j] * scale[j], fd * scale[j], 1e-7 * std::abs(r.response.gradient[0] * c));
      }
    }
  }
}

TEST(BreakableBond, BadStrengthsFrictionAndPairsAreRefusedNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto refusal = [](Teuchos::ParameterList de) { return test::inputErrorOf([&] { chainOf(de); }); };
  const auto with = [](const std::string& name, double v) {
    auto de = pairList("Parallel Bond", 1.0e6, 1.0e6);
    de.sublist("Bond").set(name, v);
    return de;
  };
  for (const char* name : {"Tensile Strength", "Shear Strength", "Friction Coefficient"})
    for (const double v : {-1.0, nan, inf}) {
      const std::string msg = refusal(with(name, v));
      EXPECT_NE(msg.find(std::string("Bond->") + name), std::string::npos) << name << " = " << v << ": " << msg;
    }
  auto linear = test::chainList(2, "Linear", R);
  linear.sublist("Bond").set("Breakable", true);
  EXPECT_NE(refusal(linear).find("Bond->Law"), std::string::npos) << refusal(linear);
  auto pairs = pairList("Parallel Bond", 1.0e6, 1.0e6);
  pairs.sublist("Bond").set("Unbonded Pairs", Teuchos::Array<int>(1, 1));  // two particles: bond 0 only
  EXPECT_NE(refusal(pairs).find("Bond->Unbonded Pairs"), std::string::npos) << refusal(pairs);
  // Zero strength and zero friction are allowed (a bond that breaks at the first tension; a
  // frictionless contact).
  EXPECT_EQ(refusal(pairList("Parallel Bond", 0.0, 0.0, 0.0)), "");
}

TEST(BreakableBond, UnbreakableChainsCarryNoHistory) {
  const ParticleChainKernel plain(chainOf(test::chainList(3, "Hertz-Mindlin", R)));
  EXPECT_EQ(plain.historySize(), 0);
  EXPECT_EQ(plain.failureVariable(), -1);
  EXPECT_TRUE(plain.dissipationVariables().empty());
  const ParticleChainKernel breakable(chainOf(pairList("Parallel Bond", 1.0e6, 1.0e6)));
  EXPECT_EQ(breakable.historySize(), ParticleChainKernel::kHistorySize);
  EXPECT_EQ(breakable.failureVariable(), ParticleChainKernel::kState);
}
