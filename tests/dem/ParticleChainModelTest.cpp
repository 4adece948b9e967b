// The DE chain model evaluator: Jacobian and internal force against finite differences, patch
// tests, mass, and agreement between 1 and 2 MPI ranks (this executable also runs on 2 ranks).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "ChainFixtures.hpp"
#include "ModelTesting.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/dem/HertzMindlinBond.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"

using namespace grainbridge;
using grainbridge::test::State;

namespace {


Teuchos::RCP<dem::ParticleChainModel> makeModel(Teuchos::ParameterList de) {
  return Teuchos::rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
}

/// Per-free-dof scale: displacement u0 for x and y, u0 / R for rotations.
std::vector<double> dofScale(const dem::ParticleChainModel& m, double u0, double R) {
  std::vector<double> s;
  const long long n = m.topology().numPoints();
  // Free dofs are ordered like all dofs; rebuild the component of each free dof on every rank.
  std::vector<int> comp;
  for (long long p = 0; p < n; ++p)
    for (int k = 0; k < kDofsPerPoint; ++k) comp.push_back(k);
  // The fixtures below only prescribe whole particles at the left end.
  const int nFree = m.get_x_space()->dim();
  const int offset = static_cast<int>(comp.size()) - nFree;
  for (int i = 0; i < nFree; ++i) s.push_back(comp[offset + i] == 2 ? u0 / R : u0);
  return s;
}

State randomState(const std::vector<double>& scale, unsigned seed, double amplitude) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  State s;
  for (double sc : scale) s.x.push_back(amplitude * sc * u(gen));
  return s;
}

void checkJacobian(const std::string& law) {
  const double R = 5e-4, d0 = 5e-7;
  auto de = test::chainList(8, law, R);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = makeModel(de);
  const auto scale = dofScale(*model, d0, R);
  for (unsigned seed : {1u, 2u, 3u}) {
    // Amplitude 0.2 delta0 per dof keeps every Hertz bond closed (|dn| <= 0.4 delta0).
    State s = randomState(scale, seed, 0.2);
    const auto W = test::denseW(*model, s, 1.0, 0.0);
    std::vector<double> h;
    for (double sc : scale) h.push_back(1e-6 * sc);
    const auto J = test::finiteDifferenceJacobian(*model, s, h);
    // Central differences: truncation O(h^2) ~ 1e-12 and round-off ~ eps/1e-6 ~ 1e-10 relative.
    const double err = test::maxRelativeDifference(W, J);
    if (seed == 1u) std::cout << "[verification] DE Jacobian vs central differences, " << law << ": " << err << "\n";
    EXPECT_LT(err, 1e-6) << law << " seed " << seed;
    const int n = static_cast<int>(s.x.size());
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) EXPECT_NEAR(W[i * n + j], W[j * n + i], 1e-12 * std::abs(W[i * n + i]));
  }
}

}  // namespace

TEST(ParticleChainModel, JacobianMatchesFiniteDifferencesHertzMindlin) { checkJacobian("Hertz-Mindlin"); }
TEST(ParticleChainModel, JacobianMatchesFiniteDifferencesLinear) { checkJacobian("Linear"); }

TEST(ParticleChainModel, InternalForceIsTheGradientOfTheEnergy) {
  for (const std::string law : {"Hertz-Mindlin", "Linear"}) {
    const double R = 5e-4, d0 = 5e-7;
    auto de = test::chainList(6, law, R);
    auto model = makeModel(de);  // no conditions: every dof free
    const int n = model->get_x_space()->dim();
    std::vector<double> scale;
    for (int i = 0; i < n; ++i) scale.push_back(i % 3 == 2 ? d0 / R : d0);
    State s = randomState(scale, 11, 0.2);
    const auto f = test::residual(*model, s);
    auto energy = [&](const std::vector<double>& x) {
      auto xv = Thyra::createMember(model->get_x_space());
      test::scatterAll(x, *xv);
      auto in = model->createInArgs();
      in.set_x(xv);
      auto g = Thyra::createMember(model->get_g_space(0));
      auto out = model->createOutArgs();
      out.set_g(0, g);
      model->evalModel(in, out);
      return Thyra::get_ele(*g, 1);
    };
    double fmax = 0.0;
    for (int i = 0; i < n; ++i) fmax = std::max(fmax, std::abs(f[i]));
    for (int j = 0; j < n; ++j) {
      const double h = 1e-5 * scale[j];
      auto xp = s.x, xm = s.x;
      xp[j] += h;
      xm[j] -= h;
      // Energy differences lose digits to cancellation (U ~ F0 * dn): 1e-6 of max |f| is safe.
      EXPECT_NEAR(f[j], (energy(xp) - energy(xm)) / (2 * h), 1e-6 * fmax) << law << " dof " << j;
    }
  }
}

TEST(ParticleChainModel, UniformStretchGivesExactEndForcesAndNoInteriorForce) {
  for (const std::string law : {"Hertz-Mindlin", "Linear"}) {
    const double R = 5e-4, eps = 1e-4;
    auto de = test::chainList(7, law, R);
    auto model = makeModel(de);
    const auto& chain = model->chain();
    const int N = 7;
    State s;
    for (int i = 0; i < N; ++i) {
      s.x.push_back(eps * (chain.position(i) - chain.position(0)));
      s.x.push_back(0.0);
      s.x.push_back(0.0);
    }
    const auto f = test::residual(*model, s);
    const double d = chain.position(1) - chain.position(0);
    double Fend;
    if (law == "Linear") {
      Fend = 1e6 * eps * d;
    } else {
      const double Es = dem::HertzMindlinBond::effectiveModulus(2.9e10, 0.25, 2.9e10, 0.25);
      const double d0 = 1e-3 * R;
      auto Fn = [&](double delta) { return 4.0 / 3.0 * Es * std::sqrt(R / 2) * std::pow(delta, 1.5); };
      Fend = Fn(d0) - Fn(d0 - eps * d);
    }
    EXPECT_NEAR(f[0], -Fend, 1e-10 * Fend) << law;
    EXPECT_NEAR(f[3 * (N - 1)], Fend, 1e-10 * Fend) << law;
    for (int i = 1; i + 1 < N; ++i) EXPECT_NEAR(f[3 * i], 0.0, 1e-10 * Fend) << law << " particle " << i;
    for (int i = 0; i < N; ++i) {
      EXPECT_EQ(f[3 * i + 1], 0.0);
      EXPECT_EQ(f[3 * i + 2], 0.0);
    }
  }
}

TEST(ParticleChainModel, RigidBodyMotionGivesZeroForce) {
  for (const std::string law : {"Hertz-Mindlin", "Linear"}) {
    const double R = 5e-4;
    auto de = test::chainList(9, law, R);
    auto model = makeModel(de);
    const auto& chain = model->chain();
    const double c1 = 3e-7, c2 = -2e-7, theta = 1e-4, xc = chain.position(4);
    State s;
    for (int i = 0; i < 9; ++i) {
      s.x.push_back(c1);
      s.x.push_back(c2 + theta * (chain.position(i) - xc));
      s.x.push_back(theta);
    }
    const auto f = test::residual(*model, s);
    // Force scale of a non-rigid state of the same amplitude: k * |q|, k ~ 1e6 N/m or larger.
    const double scale = 1e6 * 3e-7;
    for (double v : f) EXPECT_NEAR(v, 0.0, 1e-12 * scale) << law;
  }
}

TEST(ParticleChainModel, MassMatrixIsDiagonalWithSphereInertia) {
  const double R = 5e-4, rho = 2650.0;
  auto de = test::chainList(4, "Linear", R);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = makeModel(de);
  State s;
  s.x.assign(model->get_x_space()->dim(), 0.0);
  const auto M = test::denseW(*model, s, 0.0, 1.0);
  const double m = rho * 4.0 / 3.0 * kPi * R * R * R;
  const int n = static_cast<int>(s.x.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double expected = i != j ? 0.0 : (i % 3 == 2 ? 0.4 * m * R * R : m);
      EXPECT_NEAR(M[i * n + j], expected, 1e-14 * m);
    }
}

TEST(ParticleChainModel, SeparatedHertzBondStopsWithItsName) {
  auto de = test::chainList(4, "Hertz-Mindlin", 5e-4);
  auto model = makeModel(de);
  State s;
  s.x.assign(12, 0.0);
  s.x[3 * 3] = 1e-6;  // particle 3 pulled 1 micrometre away: bond 2 opens beyond delta0 = 0.5 um
  try {
    test::residual(*model, s);
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("bond 2 between particles 2 and 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at t = 0"), std::string::npos) << e.what();
  }
}

TEST(ParticleChainModel, NonFiniteStateStopsWithDofAndModule) {
  auto de = test::chainList(4, "Linear", 5e-4);
  auto model = makeModel(de);
  State s;
  s.x.assign(12, 0.0);
  s.x[7] = std::nan("");
  try {
    test::residual(*model, s);
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("DE chain"), std::string::npos) << w;
    EXPECT_NE(w.find("dof y of particle 2"), std::string::npos) << w;
  }
}

TEST(ParticleChainModel, BadInputNamesTheParameter) {
  auto expectInputError = [](Teuchos::ParameterList de, const std::string& needle) {
    try {
      dem::ParticleChainModel m(de, Tpetra::getDefaultComm());
      ADD_FAILURE() << "expected an InputError mentioning " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  auto de = test::chainList(5, "Linear");
  de.set("Radius", -1.0);
  expectInputError(de, "Radius");
  de = test::chainList(5, "Linear");
  de.set("Raduis", 1.0);
  expectInputError(de, "Raduis");
  de = test::chainList(5, "Hertz-Mindlin");
  de.sublist("Bond").set("Initial Overlap", 0.0);
  expectInputError(de, "Initial Overlap");
  de = test::chainList(5, "Linear");
  de.set("Poisson's Ratio", 0.5);
  expectInputError(de, "Poisson's Ratio");
  de = test::chainList(5, "Linear");
  test::prescribe(de, "bad index", {7}, {"x"});
  expectInputError(de, "Particles");
  de = test::chainList(5, "Linear");
  test::prescribe(de, "bad comp", {1}, {"z"});
  expectInputError(de, "Components");
  de = test::chainList(5, "Linear");
  test::prescribe(de, "first", {1}, {"x"});
  test::prescribe(de, "second", {1}, {"x"});
  expectInputError(de, "prescribed twice");
}
