// Bond laws: derivatives against finite differences of the energy, Hertz-Mindlin formulas
// against hand-evaluated closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Tpetra_Core.hpp>

#include "ChainFixtures.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/dem/HertzMindlinBond.hpp"
#include "grainbridge/dem/LinearBond.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"

using grainbridge::dem::BondLaw;
using grainbridge::dem::HertzMindlinBond;
using grainbridge::dem::LinearBond;

namespace {

// Central differences with step h have truncation error O(h^2 U''') and round-off
// O(eps U / h); with h = 1e-5 of the state scale both are below 1e-8 relative, so 1e-7 can
// only fail if a derivative is wrong.
void checkDerivatives(const BondLaw& law, const double d[3], const double scale[3]) {
  BondLaw::Response r;
  ASSERT_TRUE(law.evaluate(d[0], d[1], d[2], r));
  double gmax = 0.0, hmax = 0.0;
  for (int i = 0; i < 3; ++i) gmax = std::max(gmax, std::abs(r.gradient[i] * scale[i]));
  for (int i = 0; i < 9; ++i) hmax = std::max(hmax, std::abs(r.hessian[i]) * scale[i / 3] * scale[i % 3]);
  for (int j = 0; j < 3; ++j) {
    const double h = 1e-5 * scale[j];
    double dp[3] = {d[0], d[1], d[2]}, dm[3] = {d[0], d[1], d[2]};
    dp[j] += h;
    dm[j] -= h;
    BondLaw::Response rp, rm;
    ASSERT_TRUE(law.evaluate(dp[0], dp[1], dp[2], rp));
    ASSERT_TRUE(law.evaluate(dm[0], dm[1], dm[2], rm));
    const double dU = (rp.energy - rm.energy) / (2 * h);
    EXPECT_NEAR(r.gradient[j] * scale[j], dU * scale[j], 1e-7 * gmax) << law.name() << " gradient " << j;
    for (int i = 0; i < 3; ++i) {
      const double dg = (rp.gradient[i] - rm.gradient[i]) / (2 * h);
      EXPECT_NEAR(r.hessian[3 * i + j] * scale[i] * scale[j], dg * scale[i] * scale[j], 1e-7 * hmax)
          << law.name() << " hessian " << i << "," << j;
    }
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(r.hessian[3 * i + j], r.hessian[3 * j + i]);
}

}  // namespace

TEST(HertzMindlinBond, EffectivePropertiesOfIdenticalSpheres) {
  const double E = 2.9e10, nu = 0.25, R = 5e-4;
  // Identical spheres: E* = E / (2 (1 - nu^2)), G* = E / (4 (2 - nu)(1 + nu)), R* = R / 2.
  EXPECT_DOUBLE_EQ(HertzMindlinBond::effectiveModulus(E, nu, E, nu), E / (2 * (1 - nu * nu)));
  EXPECT_DOUBLE_EQ(HertzMindlinBond::effectiveShearModulus(E, nu, E, nu), E / (4 * (2 - nu) * (1 + nu)));
  EXPECT_DOUBLE_EQ(HertzMindlinBond::effectiveRadius(R, R), R / 2);
  EXPECT_DOUBLE_EQ(HertzMindlinBond::effectiveRadius(R, 3 * R), 0.75 * R);
}

TEST(HertzMindlinBond, ReferenceStateCarriesThePreloadInEquilibrium) {
  const double Es = 1.5e10, Gs = 3.3e9, Rs = 2.5e-4, d0 = 5e-7;
  HertzMindlinBond bond(Es, Gs, Rs, d0);
  BondLaw::Response r;
  ASSERT_TRUE(bond.evaluate(0, 0, 0, r));
  EXPECT_EQ(r.energy, 0.0);
  EXPECT_NEAR(r.gradient[0], 0.0, 1e-15 * bond.normalForce(d0));
  // Stiffnesses at the reference state: k_n = 2 E* a, k_t = 8 G* a, k_b = k_n a^2 / 4.
  const double a = std::sqrt(Rs * d0);
  EXPECT_NEAR(r.hessian[0], 2 * Es * a, 1e-12 * 2 * Es * a);
  EXPECT_NEAR(r.hessian[4], 8 * Gs * a, 1e-12 * 8 * Gs * a);
  EXPECT_NEAR(r.hessian[8], 2 * Es * a * a * a / 4, 1e-12 * Es * a * a * a);
  // F_n = 4/3 E* sqrt(R*) delta^(3/2)
  EXPECT_NEAR(bond.normalForce(d0), 4.0 / 3.0 * Es * std::sqrt(Rs) * std::pow(d0, 1.5), 1e-14);
  // Compressing by dn = -delta0 / 2: the normal force is the Hertz increment.
  ASSERT_TRUE(bond.evaluate(-0.5 * d0, 0, 0, r));
  EXPECT_NEAR(-r.gradient[0], bond.normalForce(1.5 * d0) - bond.normalForce(d0), 1e-12 * bond.normalForce(d0));
}

TEST(HertzMindlinBond, SeparatedBondIsInadmissible) {
  HertzMindlinBond bond(1.5e10, 3.3e9, 2.5e-4, 5e-7);
  BondLaw::Response r;
  EXPECT_FALSE(bond.evaluate(5e-7, 0, 0, r));
  EXPECT_FALSE(bond.evaluate(1e-6, 0, 0, r));
  EXPECT_TRUE(bond.evaluate(4.9e-7, 0, 0, r));
}

TEST(HertzMindlinBond, DerivativesMatchFiniteDifferencesAtRandomStates) {
  const double d0 = 5e-7, R = 5e-4;
  HertzMindlinBond bond(1.5e10, 3.3e9, R / 2, d0);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double scale[3] = {d0, d0, d0 / R};
  for (int k = 0; k < 20; ++k) {
    const double d[3] = {0.6 * d0 * u(gen), 0.5 * d0 * u(gen), 0.5 * d0 / R * u(gen)};
    checkDerivatives(bond, d, scale);
  }
}

TEST(LinearBond, DerivativesMatchFiniteDifferences) {
  LinearBond bond(1e6, 4e5, 0.05);
  const double d[3] = {1e-7, -2e-7, 3e-4}, scale[3] = {1e-7, 1e-7, 1e-4};
  checkDerivatives(bond, d, scale);
  BondLaw::Response r;
  bond.evaluate(d[0], d[1], d[2], r);
  EXPECT_DOUBLE_EQ(r.energy, 0.5 * (1e6 * 1e-14 + 4e5 * 4e-14 + 0.05 * 9e-8));
}

// Parallel Bond (Potyondy & Cundall 2004, elastic part): k_n = E pi R^2 / L, k_t = k_n / kappa,
// k_b = E pi R^4 / (4 L), R = lambda min(R_a, R_b), L = R_a + R_b, evaluated here by hand for a
// chain with two radii (the last bond joins a small and a large particle: min() picks the small,
// L grows); consecutive bonds with the same constants share one law object, the others do not.
TEST(ParallelBond, StiffnessesOfACementedCylinder) {
  Teuchos::ParameterList de = grainbridge::test::chainList(4, "Parallel Bond", 1e-3);
  de.set("Radii", Teuchos::Array<double>({1e-3, 1e-3, 1e-3, 2e-3}));
  de.set("Young's Modulus", 1e7);
  de.sublist("Bond").set("Initial Overlap", 0.0);
  de.sublist("Bond").set("Bond Radius Multiplier", 0.5);
  de.sublist("Bond").set("Normal To Shear Stiffness Ratio", 2.0);
  grainbridge::dem::ParticleChainModel model(de, Tpetra::getDefaultComm());
  const double pi = 3.14159265358979323846;
  const double radii[4] = {1e-3, 1e-3, 1e-3, 2e-3};
  for (int b = 0; b < 3; ++b) {
    const double R = 0.5 * std::min(radii[b], radii[b + 1]), L = radii[b] + radii[b + 1];
    const double kn = 1e7 * pi * R * R / L, kb = 1e7 * pi * R * R * R * R / 4 / L;
    double k[3];
    model.chain().bond(b).referenceStiffness(k);
    EXPECT_NEAR(k[0], kn, 1e-14 * kn) << b;
    EXPECT_NEAR(k[1], kn / 2.0, 1e-14 * kn) << b;
    EXPECT_NEAR(k[2], kb, 1e-14 * kb) << b;
  }
  EXPECT_EQ(&model.chain().bond(0), &model.chain().bond(1));  // same R and L: one object
  EXPECT_NE(&model.chain().bond(1), &model.chain().bond(2));
}

TEST(ParallelBond, RefusesARadiusMultiplierOutOfRange) {
  Teuchos::ParameterList de = grainbridge::test::chainList(3, "Parallel Bond", 1e-3);
  de.sublist("Bond").set("Initial Overlap", 0.0);
  de.sublist("Bond").set("Bond Radius Multiplier", 1.5);
  try {
    grainbridge::dem::ParticleChainModel model(de, Tpetra::getDefaultComm());
    FAIL() << "lambda = 1.5 must be refused";
  } catch (const grainbridge::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Bond->Bond Radius Multiplier\" = 1.5 is out of range"), std::string::npos)
        << e.what();
  }
}
