// The striking body (issue 14, item 3): a rigid sphere in Hertz contact with the chain's last
// particle, one more point of ParticleChainModel. Against closed forms: the two-sphere Hertz
// impact (contact duration, restitution 1, momentum, energy to O(dt^2) shown by halving dt), the
// constant-velocity indenter (a free particle leaves at twice its speed after Hertz's duration
// with m* = m_p), the contact's force and tangent, the explicit critical step's contact bound
// (Weyl), and the refusals of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Tpetra_Core.hpp>

#include "ChainFixtures.hpp"
#include "InputErrorOf.hpp"
#include "ModelTesting.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/dem/HertzMindlinBond.hpp"
#include "grainbridge/dem/ParticleChainKernel.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/dem/Striker.hpp"
#include "grainbridge/solvers/CriticalTimeStep.hpp"
#include "grainbridge/solvers/Integrator.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

using namespace grainbridge;

namespace {

// The chain: quartz grains of R = 0.5 mm (ChainFixtures); the striker: a steel ball of 1 mm,
// 4x the grain's radius' mass ratio, so that E*, R* and m* differ from the grain's own.
constexpr double Rp = 5.0e-4, Ep = 2.9e10, nup = 0.25, rho = 2650.0;
constexpr double Rs = 1.0e-3, Es = 2.0e11, nus = 0.3, ms = 4.0e-6, v0 = 0.5, gap = 2.0e-6;

Teuchos::ParameterList strikerScene(int particles, const std::string& motion, double maxOverlap = 0.0) {
  auto de = test::chainList(particles, "Hertz-Mindlin", Rp);
  Teuchos::ParameterList& s = de.sublist("Striker");
  const std::pair<const char*, double> values[] = {{"Radius", Rs},          {"Young's Modulus", Es},
                                                   {"Poisson's Ratio", nus}, {"Mass", ms},
                                                   {"Initial Velocity", v0}, {"Initial Gap", gap}};
  for (const auto& [name, value] : values) s.set(name, value);
  s.set("Motion", motion);
  if (maxOverlap > 0.0) s.set("Maximum Overlap", maxOverlap);
  return de;
}

RCP<dem::ParticleChainModel> makeModel(Teuchos::ParameterList de) {
  return rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
}

double particleMass() { return rho * 4.0 / 3.0 * kPi * Rp * Rp * Rp; }
double Estar() { return dem::HertzMindlinBond::effectiveModulus(Es, nus, Ep, nup); }
double Rstar() { return dem::HertzMindlinBond::effectiveRadius(Rs, Rp); }

/// What a run recorded per accepted step: time, the axial displacements and velocities of the
/// last particle and of the striker (all-dof vectors), T + U.
struct Sample {
  double t, qp, qs, vp, vs, energy;
};

/// Central differences with the step \p dt up to \p tEnd on \p model, from its nominal state.
std::vector<Sample> run(const RCP<dem::ParticleChainModel>& model, double dt, double tEnd) {
  const auto& entry = solvers::stepperRegistry().at("Central Difference", "Solver Type");
  Teuchos::ParameterList p;
  p.set("Time Step", dt);
  p.set("Final Time", tEnd);
  p.validateParametersAndSetDefaults(*entry.validParameters());
  const long long last = 3 * (model->numPoints() - 2), striker = 3 * (model->numPoints() - 1);
  std::vector<Sample> samples;
  solvers::Integrator integrator(entry.create(p), solvers::TimeStepControl(p, true), [&](const solvers::SolutionState& s) {
    const ChainFields f = model->evaluateFields(*s.x, s.v.get(), s.a.get(), s.t);
    const auto q = test::gatherAll(*f.q), v = test::gatherAll(*f.v);
    samples.push_back({s.t, q[last], q[striker], v[last], v[striker], f.energies.kinetic + f.energies.potential});
  });
  const long long steps = static_cast<long long>(std::llround(tEnd / dt));
  test::integrateFromNominal(integrator, model, "striker test", steps);
  return samples;
}

/// Where the overlap delta = q_p - q_s - g0 crosses zero upwards (first) and downwards (second),
/// interpolated linearly between the samples (delta is linear in t there: no force acts yet / any
/// more, so the interpolation is exact up to the scheme's own error).
std::pair<double, double> contactTimes(const std::vector<Sample>& s) {
  double start = -1.0, end = -1.0;
  for (size_t k = 1; k < s.size(); ++k) {
    const double a = s[k - 1].qp - s[k - 1].qs - gap, b = s[k].qp - s[k].qs - gap;
    const double cross = s[k - 1].t + (s[k].t - s[k - 1].t) * a / (a - b);
    if (start < 0.0 && a <= 0.0 && b > 0.0) start = cross;
    if (start >= 0.0 && end < 0.0 && a > 0.0 && b <= 0.0) end = cross;
  }
  return {start, end};
}

double maxEnergyDrift(const std::vector<Sample>& s) {
  double worst = 0.0;
  for (const auto& x : s) worst = std::max(worst, std::abs(x.energy - s.front().energy));
  return worst / s.front().energy;
}

}  // namespace

TEST(Striker, IsOneMorePointWithItsMassPositionAndRole) {
  auto model = makeModel(strikerScene(3, "Free"));
  ASSERT_EQ(model->numPoints(), 4);
  ASSERT_NE(model->striker(), nullptr);
  double x = 0.0, m[3];
  model->referencePosition(3, &x);
  const double delta0 = 1.0e-3 * Rp;  // ChainFixtures' glued overlap
  EXPECT_DOUBLE_EQ(x, 2.0 * (2.0 * Rp - delta0) + Rp + Rs + gap);
  model->pointMass(3, m);
  EXPECT_EQ(m[0], ms);
  EXPECT_EQ(m[1], ms);
  EXPECT_DOUBLE_EQ(m[2], 0.4 * ms * Rs * Rs);
  EXPECT_EQ(model->pointRoles().back(), "striker");
  // Free: x of the striker is free, y and rotation held; its nominal velocity is -v0.
  EXPECT_EQ(model->dofSplit().numGlobalPrescribed(), 2u);
  const auto v = test::gatherAll(*model->getNominalValues().get_x_dot());
  ASSERT_EQ(v.size(), 10u);
  EXPECT_EQ(v.back(), -v0);
  EXPECT_EQ(model->points().bodies.size(), 1u);
  EXPECT_EQ(model->points().radii.back(), Rs);
}

TEST(Striker, ContactForceAndTangentAreHertzsCompressionOnly) {
  auto model = makeModel(strikerScene(1, "Free"));
  const auto& kernel = dynamic_cast<const dem::ParticleChainKernel&>(model->kernel());
  ASSERT_TRUE(kernel.isContact(0));
  const double C = Estar() * std::sqrt(Rstar());
  for (double delta : {-1.0e-7, 0.0, 1.0e-8, 3.0e-7, 2.0e-6}) {
    // Particle at q_p = 0, striker moved so that q_p - q_s - g0 = delta.
    const double q[6] = {0.0, 1.0e-9, 1.0e-5, -(delta + gap), 0.0, 0.0};
    double e = 0.0, g[6], H[36];
    kernel.evaluateCell(0, q, &e, g, H);
    // delta as the kernel forms it from q (q_s - g0 loses the last bits of a small delta).
    const double d = std::max(q[0] - q[3] - gap, 0.0);
    const double F = 4.0 / 3.0 * C * std::pow(d, 1.5), k = 2.0 * C * std::sqrt(d);
    EXPECT_NEAR(e, 8.0 / 15.0 * C * std::pow(d, 2.5), 1e-14 * (e + 1e-30)) << delta;
    // The contact pushes the particle toward -x and the striker toward +x: f_int = dU/dq.
    EXPECT_NEAR(g[0], F, 1e-14 * F) << delta;
    EXPECT_NEAR(g[3], -F, 1e-14 * F) << delta;
    for (int i : {1, 2, 4, 5}) EXPECT_EQ(g[i], 0.0);
    EXPECT_NEAR(H[0], k, 1e-14 * k);
    EXPECT_NEAR(H[3], -k, 1e-14 * k);
    EXPECT_NEAR(H[3 * 6 + 3], k, 1e-14 * k);
    for (int i = 0; i < 36; ++i) {
      if (i != 0 && i != 3 && i != 18 && i != 21) {
        EXPECT_EQ(H[i], 0.0) << i;
      }
    }
  }
}

TEST(Striker, TwoSphereHertzImpactHasHertzsDurationRestitutionOneAndSecondOrderEnergy) {
  // A free striker hits ONE free particle (no bonds). Hertz (Johnson 1985, eqs. 11.24-11.25):
  // t_c = 2 I delta_max / v0, I = (2/5) B(2/5, 1/2), delta_max = (15 m* v0^2 / (16 E* sqrt(R*)))^(2/5),
  // i.e. 2.8682 (m*^2 / (R* E*^2 v0))^(1/5); the 2.87 is that constant rounded.
  const double mp = particleMass(), mstar = ms * mp / (ms + mp);
  const double tc = dem::Striker::hertzContactDuration(mstar, Rstar(), Estar(), v0);
  const double tcRounded = 2.87 * std::pow(mstar * mstar / (Rstar() * Estar() * Estar() * v0), 0.2);
  const double tStart = gap / v0;  // the particle is at rest until the contact
  const double tEnd = tStart + 1.2 * tc;
  double drift[2];
  for (int halving = 0; halving < 2; ++halving) {
    const double dt = tc / (400.0 * (1 << halving));
    const auto s = run(makeModel(strikerScene(1, "Free")), dt, std::ceil(tEnd / dt) * dt);
    const auto [start, end] = contactTimes(s);
    ASSERT_GT(end, start) << "the striker did not leave the particle";
    const Sample& after = s.back();
    const double restitution = -(after.vp - after.vs) / v0;
    drift[halving] = maxEnergyDrift(s);
    std::cout << "dt = tc / " << 400 * (1 << halving) << ": t_c / exact - 1 = " << (end - start) / tc - 1
              << ", t_c / (2.87 ...) - 1 = " << (end - start) / tcRounded - 1 << ", start / (g0/v0) - 1 = "
              << start / tStart - 1 << ", restitution - 1 = " << restitution - 1
              << ", max |T + U - E0| / E0 = " << drift[halving] << "\n";
    // Central differences: the trajectory, and so the interpolated crossings, are O(dt^2) off,
    // (dt / t_c)^2 = 6e-6 at the coarser step; 1e-4 pins Hertz's exponents and prefactor.
    EXPECT_NEAR(end - start, tc, 1e-4 * tc);
    EXPECT_NEAR(end - start, tcRounded, 5e-3 * tcRounded);  // the 0.5 %
    EXPECT_NEAR(start, tStart, 1e-9 * tStart);  // free flight: exact up to round-off
    // Elastic: they separate at the approach speed, up to the scheme's O((omega dt)^2) energy
    // error (measured below 1e-6 at the coarser step).
    EXPECT_NEAR(restitution, 1.0, 1e-5);
    // Momentum is exact (equal and opposite contact forces, explicit update): round-off only.
    EXPECT_NEAR(ms * after.vs + mp * after.vp, -ms * v0, 1e-12 * ms * v0);
    // Each leaves with the velocity of an elastic two-body collision.
    EXPECT_NEAR(after.vs, -v0 * (ms - mp) / (ms + mp), 1e-5 * v0);
    EXPECT_NEAR(after.vp, -v0 * 2.0 * ms / (ms + mp), 1e-5 * v0);
  }
  // Energy to O(dt^2): halving dt divides the largest drift of T + U by 4 (3.6 to 4.4 allows
  // for the O(dt^4) remainder and the sampling of the peak).
  EXPECT_GT(drift[0], 0.0);
  EXPECT_NEAR(drift[0] / drift[1], 4.0, 0.4);
}

TEST(Striker, ConstantVelocityIndenterThrowsAFreeParticleAtTwiceItsSpeed) {
  // In the indenter's frame the particle approaches at v0 and, Hertz being elastic, leaves at
  // v0: in the lab it leaves at -2 v0, after Hertz's duration with m* = m_p (the indenter is
  // infinitely heavy). Its kinetic energy 2 m_p v0^2 is the indenter's work.
  const double mp = particleMass();
  const double tc = dem::Striker::hertzContactDuration(mp, Rstar(), Estar(), v0);
  const double deltaMax = dem::Striker::hertzMaximumOverlap(mp, Rstar(), Estar(), v0);
  auto model = makeModel(strikerScene(1, "Prescribed Velocity", 1.1 * deltaMax));
  EXPECT_EQ(model->dofSplit().numGlobalPrescribed(), 3u);
  const double dt = tc / 800.0;
  const auto s = run(model, dt, std::ceil((gap / v0 + 1.2 * tc) / dt) * dt);
  const auto [start, end] = contactTimes(s);
  ASSERT_GT(end, start);
  EXPECT_NEAR(end - start, tc, 1e-4 * tc);
  EXPECT_NEAR(s.back().vp, -2.0 * v0, 1e-5 * v0);
  EXPECT_NEAR(s.back().vs, -v0, 1e-15);
  EXPECT_NEAR(s.back().qs, -v0 * s.back().t, 1e-12 * v0 * s.back().t);
  // The striker's kinetic energy is constant, the particle's grows by the indenter's work.
  EXPECT_NEAR(s.back().energy - s.front().energy, 2.0 * mp * v0 * v0, 1e-5 * 2.0 * mp * v0 * v0);
}

TEST(Striker, StaticIndenterCompressesTheBondsAndTheContactWithOneForce) {
  // Quasi-static pressing (NOX load stepping, pseudo-time 0 -> 1): the indenter moves
  // u = v0 * 1 = 3 um against a 5-grain glued Hertz chain clamped at particle 0, with a 2 um gap.
  // In equilibrium one force F runs through the contact and the 4 bonds:
  //   u = g0 + delta_c(F) + 4 Delta_b(F),  delta_c = (3 F / (4 C_c))^(2/3),
  //   Delta_b = ((F_n(delta0) + F) / (4/3 C_b))^(2/3) - delta0,
  // C_c = E* sqrt(R*) of the contact, C_b of the glued grains; solved here by bisection.
  const double u = 3.0e-6, delta0 = 1.0e-3 * Rp;
  auto de = strikerScene(5, "Prescribed Velocity", 2.0e-6);
  de.sublist("Striker").set("Initial Velocity", u);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  auto model = makeModel(de);
  Teuchos::ParameterList piro("Piro");
  piro.set("Solver Type", "NOX");
  piro.sublist("Load Stepping").set("Number of Steps", 4);
  piro.sublist("Newton").set("Relative Tolerance", 1e-12);
  const auto xs = test::solveFinalState(model, piro);
  auto x = Thyra::createMember(model->get_x_space());
  test::scatterAll(xs, *x);
  const ChainFields f = model->evaluateFields(*x, nullptr, nullptr, 1.0);
  const auto q = test::gatherAll(*f.q), fint = test::gatherAll(*f.internal);
  const double force = -fint[15], overlap = q[12] - q[15] - gap;

  const double Cc = Estar() * std::sqrt(Rstar());
  const double Cb = dem::HertzMindlinBond::effectiveModulus(Ep, nup, Ep, nup) * std::sqrt(0.5 * Rp);
  const double Fn0 = 4.0 / 3.0 * Cb * std::pow(delta0, 1.5);
  const auto travel = [&](double F) {
    return gap + std::pow(0.75 * F / Cc, 2.0 / 3.0) + 4.0 * (std::pow(0.75 * (Fn0 + F) / Cb, 2.0 / 3.0) - delta0);
  };
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) (travel(0.5 * (lo + hi)) < u ? lo : hi) = 0.5 * (lo + hi);
  const double F = 0.5 * (lo + hi);
  std::cout << "static indenter: F = " << force << " N, closed form " << F << " N, relative " << force / F - 1
            << "; overlap " << overlap << " m\n";
  // Newton to 1e-12 of the residual: the force and the overlap to round-off of the ~1e-6 m sums.
  EXPECT_NEAR(force, F, 1e-8 * F);
  EXPECT_NEAR(overlap, std::pow(0.75 * F / Cc, 2.0 / 3.0), 1e-8 * overlap);
  EXPECT_NEAR(q[15], -u, 1e-15 * u);  // -v0 t through the Ramp of docs/theory/dem-contact.md
}

TEST(Striker, CriticalStepAddsTheContactBoundToTheChainsFrequency) {
  // The bound: k_b = 2 E* sqrt(R* delta_b), delta_b = (15 m_s v0^2 / (16 E* sqrt(R*)))^(2/5), and
  // omega^2 <= omega_chain^2 + k_b (1/m_s + 1/m_p) (Weyl). For one free particle and the striker
  // (no bonds) omega_chain = 0 and the two-body contact at delta_b has exactly that omega^2.
  const double mp = particleMass(), mstar = ms * mp / (ms + mp);
  auto model = makeModel(strikerScene(1, "Free"));
  const dem::Striker& s = *model->striker();
  const double deltaB = std::pow(15.0 * ms * v0 * v0 / (16.0 * Estar() * std::sqrt(Rstar())), 0.4);
  EXPECT_NEAR(s.overlapBound(), deltaB, 1e-14 * deltaB);
  const double kB = 2.0 * Estar() * std::sqrt(Rstar() * deltaB);
  EXPECT_NEAR(s.squaredFrequencyBound(), kB * (1.0 / ms + 1.0 / mp), 1e-13 * kB / mstar);
  // It bounds the overlap the impact reaches: delta_max(m*) / delta_b = (m* / m_s)^(2/5) < 1.
  EXPECT_LT(dem::Striker::hertzMaximumOverlap(mstar, Rstar(), Estar(), v0), deltaB);

  const auto critical = [](const RCP<dem::ParticleChainModel>& m) {
    const auto in = m->getNominalValues();
    solvers::MassMatrixInverse Minv(*m, in, Teuchos::null);
    return solvers::estimateCriticalTimeStep(*m, in, Minv, solvers::CriticalStepMethod::Automatic);
  };
  const auto alone = critical(model);
  EXPECT_NEAR(alone.timeStep, 2.0 / std::sqrt(s.squaredFrequencyBound()), 1e-12 * alone.timeStep);
  EXPECT_FALSE(alone.exact);
  EXPECT_NE(alone.method.find("contact stiffening bound"), std::string::npos) << alone.method;
  // On a glued chain: the chain's own exact omega_max^2 (the same chain without the striker) plus
  // the bound.
  auto chain = test::chainList(5, "Hertz-Mindlin", Rp);
  const auto bare = critical(makeModel(chain));
  ASSERT_TRUE(bare.exact);
  auto struck = makeModel(strikerScene(5, "Free"));
  const double omega2 = 4.0 / (bare.timeStep * bare.timeStep) + struck->striker()->squaredFrequencyBound();
  EXPECT_NEAR(critical(struck).timeStep, 2.0 / std::sqrt(omega2), 1e-12 * bare.timeStep);
  // The indenter's dof is not free: k_b / m_p at the given Maximum Overlap.
  auto indenter = makeModel(strikerScene(1, "Prescribed Velocity", 1.0e-6));
  EXPECT_NEAR(indenter->striker()->squaredFrequencyBound(),
              2.0 * Estar() * std::sqrt(Rstar() * 1.0e-6) / mp, 1e-13 * Estar() * std::sqrt(Rstar() * 1.0e-6) / mp);
}

TEST(Striker, BadInputNamesTheParameter) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    std::string parameter;
    double value;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"Mass", -1.0e-3, "Striker->Mass"},           {"Mass", nan, "Striker->Mass"},
      {"Mass", inf, "Striker->Mass"},               {"Radius", 0.0, "Striker->Radius"},
      {"Radius", inf, "Striker->Radius"},           {"Young's Modulus", -2e11, "Striker->Young's Modulus"},
      {"Young's Modulus", nan, "Striker->Young's Modulus"},
      {"Poisson's Ratio", 0.5, "Striker->Poisson's Ratio"},
      {"Poisson's Ratio", -1.0, "Striker->Poisson's Ratio"},
      {"Poisson's Ratio", nan, "Striker->Poisson's Ratio"},
      {"Initial Velocity", 0.0, "Striker->Initial Velocity"},
      {"Initial Velocity", nan, "Striker->Initial Velocity"},
      {"Initial Gap", 0.0, "may not start overlapping"},
      {"Initial Gap", -1.0e-6, "Striker->Initial Gap"},
      {"Initial Gap", inf, "Striker->Initial Gap"},
      {"Maximum Overlap", -1.0e-6, "Striker->Maximum Overlap"},
  };
  for (const auto& c : cases) {
    auto de = strikerScene(2, "Free");
    de.sublist("Striker").set(c.parameter, c.value);
    const std::string message = test::inputErrorOf([&] { makeModel(de); });
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.parameter << " = " << c.value << ": " << message;
  }
  // The indenter needs the overlap its critical step is taken at.
  const std::string message = test::inputErrorOf([&] { makeModel(strikerScene(2, "Prescribed Velocity")); });
  EXPECT_NE(message.find("Maximum Overlap"), std::string::npos) << message;
}
