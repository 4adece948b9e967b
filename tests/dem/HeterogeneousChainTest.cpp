// Heterogeneous chains (issue 14, item 2): the seeded distributions against their closed-form
// moments and CDFs, the counter-based draws (a value depends on (seed, stream, item) alone), the
// per-pair bond laws against their formulas, the CSV reader and its refusals, bad distribution
// parameters, and a chain with random bond strengths pulled until it breaks: at its weakest bond
// (argmin of the realized strengths), the same on 1 and 2 ranks bit for bit
// (dem_heterogeneous_chain_test_np2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>

#include "ChainFixtures.hpp"
#include "InputErrorOf.hpp"
#include "ModelTesting.hpp"
#include "SolverTesting.hpp"
#include "TemporaryDirectoryTest.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/dem/BondFailureModel.hpp"
#include "grainbridge/dem/CounterBasedUniform.hpp"
#include "grainbridge/dem/CsvColumn.hpp"
#include "grainbridge/dem/DistributionRegistry.hpp"
#include "grainbridge/dem/HertzMindlinBond.hpp"
#include "grainbridge/dem/ParticleChain.hpp"
#include "grainbridge/dem/ParticleChainKernel.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/dem/StandardNormal.hpp"
#include "grainbridge/solvers/Integrator.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

using namespace grainbridge;

namespace {

constexpr double R = 5.0e-4, E = 2.9e10, nu = 0.25, rho = 2650.0;

/// A validated "Distribution" list of type \p type with \p set applied.
std::shared_ptr<const dem::PropertyDistribution> makeDistribution(
    const std::string& type, const std::function<void(Teuchos::ParameterList&)>& set) {
  Teuchos::ParameterList list("Distribution");
  set(list);
  const auto& entry = dem::distributionRegistry().at(type, "Type");
  validateAndSetDefaults(list, *entry.validParameters());
  return entry.create(list);
}

/// N = 1e5 draws (seed 7, stream \p stream: each distribution its own uniforms, so that the
/// checks are independent): the sample mean and variance against the closed forms within
/// 5 standard errors (a correct sampler fails one of the eight moment checks with probability
/// ~5e-6), and the Kolmogorov-Smirnov distance sup |F_N - F| below 1.95 / sqrt(N), the
/// asymptotic 0.1 % critical value (K = 1.949). F is the closed-form CDF, written apart from the
/// quantile function; for an exact quantile F(x_i) = u_i, so the bound checks both that the two
/// are inverse and that the counter-based uniforms are uniform.
void checkSampling(const dem::PropertyDistribution& d, std::uint64_t stream) {
  const size_t N = 100000;
  std::vector<double> x(N);
  for (size_t i = 0; i < N; ++i) x[i] = d.quantile(dem::CounterBasedUniform::draw(7, stream, i));
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= N;
  double m2 = 0.0, m4 = 0.0;
  for (double v : x) {
    const double c = (v - mean) * (v - mean);
    m2 += c;
    m4 += c * c;
  }
  m2 /= N - 1;
  m4 /= N;
  // Standard errors: of the mean sqrt(var / N), of the sample variance sqrt((mu4 - var^2) / N)
  // with the fourth central moment mu4 estimated from the sample.
  EXPECT_NEAR(mean, d.mean(), 5.0 * std::sqrt(d.variance() / N)) << d.name();
  EXPECT_NEAR(m2, d.variance(), 5.0 * std::sqrt((m4 - m2 * m2) / N)) << d.name();
  std::sort(x.begin(), x.end());
  double D = 0.0;
  for (size_t i = 0; i < N; ++i) {
    const double F = d.cdf(x[i]);
    D = std::max({D, F - static_cast<double>(i) / N, static_cast<double>(i + 1) / N - F});
  }
  EXPECT_LT(D, 1.949 / std::sqrt(static_cast<double>(N))) << d.name();
  std::cout << d.name() << ": mean " << (mean - d.mean()) / std::sqrt(d.variance() / N) << " SE, variance "
            << (m2 - d.variance()) / std::sqrt((m4 - m2 * m2) / N) << " SE, KS sqrt(N) D = " << D * std::sqrt(1.0 * N)
            << "\n";
  EXPECT_GE(x.front(), d.lowest()) << d.name();
  EXPECT_LE(x.back(), d.highest()) << d.name();
}

}  // namespace

TEST(HeterogeneousChain, StandardNormalQuantileInvertsTheCdf) {
  // Phi^-1 of tabulated points (Abramowitz & Stegun 26.2): 0.975 -> 1.959963984540054,
  // 0.5 -> 0, and Phi(Phi^-1(p)) = p to 1e-14 relative in the body and both tails.
  EXPECT_NEAR(dem::StandardNormal::quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(dem::StandardNormal::quantile(0.5), 0.0, 1e-16);
  for (double p : {1e-12, 1e-6, 0.01, 0.02425, 0.3, 0.7, 0.97575, 0.99, 1.0 - 1e-6}) {
    const double x = dem::StandardNormal::quantile(p);
    const double back = p > 0.5 ? 1.0 - dem::StandardNormal::cdf(-x) : dem::StandardNormal::cdf(x);
    EXPECT_NEAR(back, p, 1e-13 * std::min(p, 1.0 - p)) << p;
  }
}

TEST(HeterogeneousChain, DistributionsHaveTheirClosedFormMomentsAndCdf) {
  checkSampling(*makeDistribution("Uniform", [](auto& l) {
    l.set("Lower Bound", 2.0);
    l.set("Upper Bound", 5.0);
  }), 1);
  checkSampling(*makeDistribution("Normal", [](auto& l) {
    l.set("Mean", 10.0);
    l.set("Standard Deviation", 2.0);
    l.set("Truncation", 1.5);  // a truncation that changes the variance by 26 %
  }), 2);
  checkSampling(*makeDistribution("Lognormal", [](auto& l) {
    l.set("Log Mean", -1.0);
    l.set("Log Standard Deviation", 0.5);
  }), 3);
  checkSampling(*makeDistribution("Weibull", [](auto& l) {
    l.set("Weibull Modulus", 3.0);
    l.set("Scale", 2.0e7);
  }), 4);
  checkSampling(*makeDistribution("Weibull", [](auto& l) {
    l.set("Weibull Modulus", 0.8);
    l.set("Scale", 1.0);
  }), 5);
}

TEST(HeterogeneousChain, TruncatedNormalStaysInsideItsBounds) {
  const auto d = makeDistribution("Normal", [](auto& l) {
    l.set("Mean", 1.0);
    l.set("Standard Deviation", 0.1);
    l.set("Truncation", 2.0);
  });
  // The closed form of the truncated variance: s^2 (1 - 2 k phi(k) / (2 Phi(k) - 1)), k = 2:
  // 1 - 4 * 0.05399096651 / 0.9544997361 = 0.7737413.
  EXPECT_NEAR(d->variance(), 0.01 * 0.7737413, 1e-8);
  for (double u : {1e-16, 1e-9, 0.5, 1.0 - 1e-9, 1.0 - 1e-16}) {
    EXPECT_GE(d->quantile(u), 0.8);
    EXPECT_LE(d->quantile(u), 1.2);
  }
}

TEST(HeterogeneousChain, DrawsDependOnSeedStreamAndItemOnly) {
  // The same (seed, stream, item) gives the same u whatever was drawn before; other seeds and
  // streams give other values; u is inside (0, 1).
  const double a = dem::CounterBasedUniform::draw(3, 2, 41);
  for (int i = 0; i < 10; ++i) dem::CounterBasedUniform::draw(3, 2, static_cast<std::uint64_t>(i));
  EXPECT_EQ(dem::CounterBasedUniform::draw(3, 2, 41), a);
  EXPECT_NE(dem::CounterBasedUniform::draw(4, 2, 41), a);
  EXPECT_NE(dem::CounterBasedUniform::draw(3, 1, 41), a);
  EXPECT_GT(a, 0.0);
  EXPECT_LT(a, 1.0);
  // A chain of 20 realizes for its first 10 particles what a chain of 10 realizes.
  auto de10 = test::chainList(10, "Hertz-Mindlin"), de20 = test::chainList(20, "Hertz-Mindlin");
  for (auto* de : {&de10, &de20}) {
    de->set("Seed", 11);
    auto& r = de->sublist("Radius Distribution");
    r.set("Type", "Uniform");
    r.set("Lower Bound", 4.0e-4);
    r.set("Upper Bound", 6.0e-4);
    de->sublist("Bond").set("Initial Overlap", 1.0e-7);
    validateAndSetDefaults(*de, *dem::ParticleChain::getValidParameters());
  }
  const dem::ParticleChain c10(de10), c20(de20);
  for (long long i = 0; i < 10; ++i) EXPECT_EQ(c10.radius(i), c20.radius(i));
  EXPECT_NE(c10.radius(0), c10.radius(1));
}

TEST(HeterogeneousChain, BondLawsUseEachPairsRadiiAndModuli) {
  // Hertz-Mindlin: k_n = 2 E* a, k_t = 8 G* a, k_b = E* a^3 / 2, a = sqrt(R* delta0), with the
  // pair's 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b, 1/G* = 2(2 - nu_a)(1 + nu_a)/E_a + ...,
  // R* = R_a R_b / (R_a + R_b) (Johnson 1985); mass and rotary inertia from each radius.
  for (const std::string law : {"Hertz-Mindlin", "Parallel Bond"}) {
    auto de = test::chainList(30, law);
    de.set("Seed", 5);
    auto& r = de.sublist("Radius Distribution");
    r.set("Type", "Normal");
    r.set("Mean", R);
    r.set("Standard Deviation", 0.1 * R);
    auto& e = de.sublist("Young's Modulus Distribution");
    e.set("Type", "Lognormal");
    e.set("Log Mean", std::log(E));
    e.set("Log Standard Deviation", 0.3);
    auto& n = de.sublist("Poisson's Ratio Distribution");
    n.set("Type", "Uniform");
    n.set("Lower Bound", 0.1);
    n.set("Upper Bound", 0.3);
    const double delta0 = 1.0e-3 * 0.5 * R;
    de.sublist("Bond").set("Initial Overlap", delta0);
    validateAndSetDefaults(de, *dem::ParticleChain::getValidParameters());
    const dem::ParticleChain chain(de);
    EXPECT_TRUE(chain.heterogeneous());
    for (long long b = 0; b < 29; ++b) {
      const double Ra = chain.radius(b), Rb = chain.radius(b + 1);
      const double Ea = chain.youngsModulus(b), Eb = chain.youngsModulus(b + 1);
      const double na = chain.poissonsRatio(b), nb = chain.poissonsRatio(b + 1);
      ASSERT_NE(Ea, Eb);
      double k[3];
      chain.bond(b).referenceStiffness(k);
      if (law == "Hertz-Mindlin") {
        const double Es = 1.0 / ((1 - na * na) / Ea + (1 - nb * nb) / Eb);
        const double Gs = 1.0 / (2 * (2 - na) * (1 + na) / Ea + 2 * (2 - nb) * (1 + nb) / Eb);
        const double a = std::sqrt(Ra * Rb / (Ra + Rb) * delta0);
        EXPECT_NEAR(k[0], 2 * Es * a, 1e-13 * k[0]);
        EXPECT_NEAR(k[1], 8 * Gs * a, 1e-13 * k[1]);
        EXPECT_NEAR(k[2], 0.5 * Es * a * a * a, 1e-13 * k[2]);
      } else {
        // Two half-cylinders of lengths R_a, R_b in series: k_n = A / (R_a/E_a + R_b/E_b),
        // k_b = I / (R_a/E_a + R_b/E_b), R_bar = min(R_a, R_b) (multiplier 1).
        const double Rbar = std::min(Ra, Rb), A = kPi * Rbar * Rbar, I = 0.25 * kPi * std::pow(Rbar, 4);
        const double c = Ra / Ea + Rb / Eb;
        EXPECT_NEAR(k[0], A / c, 1e-13 * k[0]);
        EXPECT_NEAR(k[2], I / c, 1e-13 * k[2]);
      }
    }
    for (long long p = 0; p < 30; ++p) {
      const double m = rho * 4.0 / 3.0 * kPi * std::pow(chain.radius(p), 3);
      EXPECT_NEAR(chain.mass(p), m, 1e-14 * m);
      EXPECT_NEAR(chain.rotationalInertia(p), 0.4 * m * chain.radius(p) * chain.radius(p), 1e-14 * m * R * R);
      // Normal truncated at 3 sigma: within [0.7 R, 1.3 R]; the others within their supports.
      EXPECT_GE(chain.radius(p), 0.7 * R * (1 - 1e-15));
      EXPECT_LE(chain.radius(p), 1.3 * R * (1 + 1e-15));
      EXPECT_GE(chain.poissonsRatio(p), 0.1);
      EXPECT_LE(chain.poissonsRatio(p), 0.3);
    }
  }
}

TEST(HeterogeneousChain, ConstantDistributionsGiveTheHomogeneousChain) {
  auto plain = test::chainList(8, "Hertz-Mindlin"), named = plain;
  named.sublist("Radius Distribution").set("Type", "Constant");
  named.sublist("Bond").sublist("Tensile Strength Distribution").set("Type", "Constant");
  validateAndSetDefaults(plain, *dem::ParticleChain::getValidParameters());
  validateAndSetDefaults(named, *dem::ParticleChain::getValidParameters());
  const dem::ParticleChain a(plain), b(named);
  EXPECT_FALSE(a.heterogeneous());
  EXPECT_FALSE(b.heterogeneous());
  for (long long p = 0; p < 8; ++p) {
    EXPECT_EQ(a.radius(p), R);
    EXPECT_EQ(a.youngsModulus(p), E);
    EXPECT_EQ(a.poissonsRatio(p), nu);
    EXPECT_EQ(b.radius(p), R);
  }
  // One law object for the whole uniform chain, as before.
  EXPECT_EQ(&a.bond(0), &a.bond(6));
}

namespace {

/// The message of building a chain from \p de (validated first).
std::string chainError(Teuchos::ParameterList de) {
  return test::inputErrorOf([&] {
    validateAndSetDefaults(de, *dem::ParticleChain::getValidParameters());
    dem::ParticleChain chain(de);
  });
}

}  // namespace

TEST(HeterogeneousChain, BadDistributionParametersAreRefusedByName) {
  using Entries = std::vector<std::pair<std::string, double>>;
  struct Case {
    std::string sublist, type;  ///< "Bond/..." for a bond property
    Entries entries;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"Radius Distribution", "Normal", {{"Mean", R}, {"Standard Deviation", -1.0e-5}},
       "Radius Distribution->Standard Deviation\" = -1e-05 is out of range"},
      {"Young's Modulus Distribution", "Weibull", {{"Weibull Modulus", 0.0}},
       "Young's Modulus Distribution->Weibull Modulus\" = 0 is out of range"},
      {"Radius Distribution", "Uniform", {{"Lower Bound", 6.0e-4}, {"Upper Bound", 4.0e-4}},
       "Radius Distribution->Lower Bound\" = 0.0006 is out of range: allowed <="},
      // A normal whose truncated support reaches non-physical radii (m - 3 s < 0).
      {"Radius Distribution", "Normal", {{"Mean", R}, {"Standard Deviation", 0.5 * R}},
       "outside the allowed range of Radius, (0, inf)"},
      // A lognormal Poisson's ratio is unbounded above 0.5.
      {"Poisson's Ratio Distribution", "Lognormal", {{"Log Standard Deviation", 0.1}},
       "Poisson's Ratio Distribution->Type\" = Lognormal gives values in"},
      {"Bond/Tensile Strength Distribution", "Uniform", {{"Lower Bound", -1.0}, {"Upper Bound", 1.0e7}},
       "outside the allowed range of Tensile Strength, [0, inf)"},
  };
  for (const auto& c : cases) {
    auto de = test::chainList(6, "Hertz-Mindlin");
    Teuchos::ParameterList* parent = &de;
    std::string name = c.sublist;
    if (name.rfind("Bond/", 0) == 0) {
      parent = &de.sublist("Bond");
      parent->set("Breakable", true);
      name = name.substr(5);
    }
    auto& list = parent->sublist(name);
    list.set("Type", c.type);
    for (const auto& [key, value] : c.entries) list.set(key, value);
    const std::string message = chainError(de);
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
  auto de = test::chainList(6, "Hertz-Mindlin");
  de.set("Radii", Teuchos::Array<double>(6, R));
  de.sublist("Radius Distribution").set("Type", "Weibull");
  EXPECT_NE(chainError(de).find("both give the radii"), std::string::npos) << chainError(de);
}

using HeterogeneousChainCsv = test::TemporaryDirectoryTest;

TEST_F(HeterogeneousChainCsv, ReadsAColumnAndNamesFileLineAndColumnOfEveryRefusal) {
  const auto file = (dir_ / "chain.csv").string();
  test::writeFile(file, "particle, radius ,E\n0, 5e-4, 1\n1,4.5e-4,2\n2 ,  6e-4 ,3\n");
  const dem::CsvColumn c(file, "radius", 3, "P");
  EXPECT_EQ(c.values, (std::vector<double>{5e-4, 4.5e-4, 6e-4}));
  EXPECT_EQ(c.where(2), file + ":4:6");
  const auto error = [&](const std::string& text, long long rows, const std::string& column = "radius") {
    test::writeFile(file, text);
    return test::inputErrorOf([&] { dem::CsvColumn(file, column, rows, "P"); });
  };
  EXPECT_NE(error("particle,radius\n0,1\n1,2\n", 3).find(file + ":3: 2 data rows after the header, expected 3"),
            std::string::npos);
  EXPECT_NE(error("particle,radius\n0,1\n1,2\n2,3\n3,4\n", 3).find("4 data rows after the header, expected 3"),
            std::string::npos);
  EXPECT_NE(error("particle,radius\n0,1\n1,abc\n", 2).find(file + ":3:3: \"abc\" is not a finite decimal number"),
            std::string::npos);
  EXPECT_NE(error("particle,radius\n0,1\n1,0x10\n", 2).find(":3:3: \"0x10\" is not"), std::string::npos);
  EXPECT_NE(error("particle,radius\n0,1\n1,inf\n", 2).find(":3:3: \"inf\" is not"), std::string::npos);
  EXPECT_NE(error("particle,radius\n0,1\n1\n", 2).find(":3:2: the row has 1 fields"), std::string::npos);
  EXPECT_NE(error("particle,r\n0,1\n", 1).find(":1: the header has no column \"radius\""), std::string::npos);
  EXPECT_NE(error("particle,radius\n0,1\n\n1,2\n", 2).find(":3:1: empty row"), std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { dem::CsvColumn((dir_ / "missing.csv").string(), "radius", 1, "P"); })
                .find("parameter \"P\": cannot open " + (dir_ / "missing.csv").string() + ": No such file"),
            std::string::npos);
}

TEST_F(HeterogeneousChainCsv, ChainReadsRadiiFromAFileAndRefusesANegativeOne) {
  const auto file = (dir_ / "radii.csv").string();
  test::writeFile(file, "particle,radius\n0,5e-4\n1,4e-4\n2,6e-4\n");
  auto de = test::chainList(3, "Hertz-Mindlin");
  auto& r = de.sublist("Radius Distribution");
  r.set("Type", "CSV");
  r.set("File", file);
  de.sublist("Bond").set("Initial Overlap", 1e-7);
  {
    auto ok = de;
    validateAndSetDefaults(ok, *dem::ParticleChain::getValidParameters());
    const dem::ParticleChain chain(ok);
    EXPECT_EQ(chain.radius(1), 4e-4);
    EXPECT_EQ(chain.radius(2), 6e-4);
    EXPECT_TRUE(chain.heterogeneous());
  }
  test::writeFile(file, "particle,radius\n0,5e-4\n1,-4e-4\n2,6e-4\n");
  EXPECT_NE(chainError(de).find(file + ":3:3: Radius -0.0004 of particle 1 is out of range: allowed (0, inf)"),
            std::string::npos)
      << chainError(de);
}

namespace {

/// \p steps central-difference steps of \p dt from the nominal state; the failed bonds' count
/// and every bond's state after each step.
struct Breaks {
  std::vector<long long> failedPerStep;
  std::vector<std::vector<double>> statePerStep;
  std::vector<double> clampForce, x;
};

std::vector<double> bondStates(const MechanicsModelEvaluator& model) {
  const CellState& s = *model.cellState();
  const ChainTopology& topo = model.topology();
  const long long cells = topo.numPoints() - 1;
  std::vector<double> local(static_cast<size_t>(cells), 0.0), all(local.size(), 0.0);
  for (long long c = s.firstCell(); c < s.firstCell() + s.numCells(); ++c)
    if (topo.ownsCell(c)) local[static_cast<size_t>(c)] = s.committed(c)[dem::ParticleChainKernel::kState];
  Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_SUM, static_cast<int>(cells), local.data(), all.data());
  return all;
}

Breaks pull(const RCP<dem::ParticleChainModel>& model, int steps, double dt) {
  const auto& entry = solvers::stepperRegistry().at("Central Difference", "Solver Type");
  Teuchos::ParameterList p;
  p.set("Time Step", dt);
  p.set("Final Time", steps * dt);
  p.validateParametersAndSetDefaults(*entry.validParameters());
  Breaks rec;
  solvers::Integrator integrator(entry.create(p), solvers::TimeStepControl(p, true), [&](const solvers::SolutionState& s) {
    const ChainFields f = model->evaluateFields(*s.x, s.v.get(), s.a.get(), s.t);
    rec.failedPerStep.push_back(f.energies.failedCells);
    rec.clampForce.push_back(-test::gatherAll(*f.internal)[0]);
    rec.statePerStep.push_back(bondStates(*model));
  });
  const solvers::SolutionState state = test::integrateFromNominal(integrator, model, "heterogeneous chain test", steps);
  rec.x = test::gatherAll(*state.x);
  return rec;
}

}  // namespace

TEST(HeterogeneousChain, ChainUnderTensionBreaksAtItsWeakestBondOnAnyNumberOfRanks) {
  // 12 equal glued Hertz spheres, tensile strengths uniform on [0.8, 1.2] sigma_0 per bond
  // (seed 8), pulled slowly at particle 11 (particle 0 clamped). Quasi-statically every bond
  // carries the same tension F, on the same glued disc a0^2 = R* delta0, so the first bond to
  // break is argmin_i sigma_c,i, at F* = sigma_min pi R* delta0 (docs/theory/dem-bonds.md, 6).
  constexpr int n = 12;
  const double delta0 = 1.0e-3 * 0.5 * R, Rs = 0.5 * R;
  const double Estar = dem::HertzMindlinBond::effectiveModulus(E, nu, E, nu);
  const double F0 = 4.0 / 3.0 * Estar * std::sqrt(Rs) * std::pow(delta0, 1.5);
  const double sigma0 = 0.3 * F0 / (kPi * Rs * delta0);
  auto de = test::chainList(n, "Hertz-Mindlin");
  de.set("Seed", 8);  // weakest bond 6, 4.8 % below the next (a margin far above the pull's inertia)
  auto& bond = de.sublist("Bond");
  bond.set("Initial Overlap", delta0);
  bond.set("Breakable", true);
  bond.set("Shear Strength", 10.0 * sigma0);
  auto& t = bond.sublist("Tensile Strength Distribution");
  t.set("Type", "Uniform");
  t.set("Lower Bound", 0.8 * sigma0);
  t.set("Upper Bound", 1.2 * sigma0);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  const double kn = 2.0 * Estar * std::sqrt(Rs * delta0);
  const double m = rho * 4.0 / 3.0 * kPi * R * R * R;
  const double period = 2.0 * kPi * std::sqrt(m / kn) * 11.0, dt = 0.2 * std::sqrt(m / kn);
  const double pullTo = 2.0 * 11.0 * 1.2 * 0.3 * F0 / kn;
  auto& c = de.sublist("Boundary Conditions").sublist("pull");
  c.set("Type", "Displacement");
  c.set("Particles", Teuchos::Array<int>(1, n - 1));
  c.set("Components", Teuchos::Array<std::string>(1, "x"));
  c.sublist("Function").set("Type", "Smooth Ramp");
  c.sublist("Function").set("Value", pullTo);
  c.sublist("Function").set("Ramp Time", 30.0 * period);
  const int steps = static_cast<int>(21.0 * period / dt);

  const auto comm = Tpetra::getDefaultComm();
  auto deSerial = de;
  auto model = rcp(new dem::ParticleChainModel(de, comm));
  auto serial = rcp(new dem::ParticleChainModel(deSerial, comm->split(comm->getRank(), 0)));
  const auto& strengths = model->chain().failure()->tensileStrengths();
  // The realized strengths are the same on every rank and in the serial model.
  EXPECT_EQ(strengths, serial->chain().failure()->tensileStrengths());
  double sum = 0.0;
  for (double s : strengths) sum += s;
  double all = 0.0;
  Teuchos::reduceAll<int, double>(*comm, Teuchos::REDUCE_MAX, sum, Teuchos::outArg(all));
  EXPECT_EQ(all, sum);
  const auto weakest = static_cast<long long>(std::min_element(strengths.begin(), strengths.end()) - strengths.begin());
  std::vector<double> sorted = strengths;
  std::sort(sorted.begin(), sorted.end());
  ASSERT_GT(sorted[1] - sorted[0], 0.01 * sigma0) << "seed 8 must leave a margin above the inertia of the pull";

  const Breaks a = pull(model, steps, dt), b = pull(serial, steps, dt);
  size_t k = 0;
  while (k < a.failedPerStep.size() && a.failedPerStep[k] == 0) ++k;
  ASSERT_LT(k, a.failedPerStep.size()) << "no bond broke";
  ASSERT_GT(k, 1u);
  // The first step with a broken bond has exactly one: the weakest, in tension.
  EXPECT_EQ(a.failedPerStep[k], 1);
  for (long long i = 0; i + 1 < n; ++i)
    EXPECT_EQ(a.statePerStep[k][static_cast<size_t>(i)], i == weakest ? dem::kBrokenInTension : dem::kIntact) << i;
  // The tension (the clamp's reaction) the step before brackets F* = sigma_min pi R* delta0 (the
  // ramp raises it by ~1e-4 F* per step; the chain's inertia adds less than 3e-4 F*).
  const double Fstar = sorted[0] * kPi * Rs * delta0;
  EXPECT_NEAR(a.clampForce[k - 1], Fstar, 3e-4 * Fstar);
  // 1 and 2 ranks: bit for bit.
  EXPECT_EQ(a.failedPerStep, b.failedPerStep);
  EXPECT_EQ(a.statePerStep, b.statePerStep);
  EXPECT_EQ(a.x, b.x);
}
