// Breakable bonds in explicit dynamics (issue 14, items 1 and 4), through ParticleChainModel and
// the Integrator with central differences: a chain pulled at one end breaks at its weakest bond
// only, the same on 1 and 2 ranks bit for bit (which bond, in which step, and the whole state);
// two unbonded spheres collide with Hertz's contact duration and bounce off with restitution 1.
// Runs on 1 and 2 ranks (dem_breaking_chain_test_np2).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "ChainFixtures.hpp"
#include "ModelTesting.hpp"
#include "grainbridge/dem/BondFailureModel.hpp"
#include "grainbridge/dem/HertzMindlinBond.hpp"
#include "grainbridge/dem/ParticleChainKernel.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/solvers/Integrator.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

using namespace grainbridge;

namespace {

constexpr double E = 2.9e10, nu = 0.25, R = 5.0e-4, rho = 2650.0;

/// What a run recorded: per step the failed bonds, and at the end the state and every bond's
/// committed history.
struct Record {
  std::vector<long long> failedPerStep;
  std::vector<double> clampForce;  ///< per step: the x force of bond 0 on the clamped particle 0
  std::vector<double> x, v, history;
  double maxMechanical = 0.0;
};

/// Every bond's committed history (all ranks, owner's copy), gathered on every rank.
std::vector<double> gatherHistory(const MechanicsModelEvaluator& model) {
  const CellState& s = *model.cellState();
  const ChainTopology& topo = model.topology();
  const long long cells = topo.numPoints() - 1;
  std::vector<double> local(static_cast<size_t>(cells * s.size()), 0.0), all(local.size(), 0.0);
  for (long long c = s.firstCell(); c < s.firstCell() + s.numCells(); ++c)
    if (topo.ownsCell(c))
      for (int i = 0; i < s.size(); ++i) local[static_cast<size_t>(c * s.size() + i)] = s.committed(c)[i];
  Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(),
                                  all.data());
  return all;
}

/// \p steps central-difference steps of \p dt on \p model from its nominal state; \p each sees
/// every accepted state.
Record run(const RCP<dem::ParticleChainModel>& model, int steps, double dt,
           const std::function<void(const solvers::SolutionState&)>& each = {}) {
  const auto& entry = solvers::stepperRegistry().at("Central Difference", "Solver Type");
  Teuchos::ParameterList p;
  p.set("Time Step", dt);
  p.set("Final Time", steps * dt);
  p.validateParametersAndSetDefaults(*entry.validParameters());
  Record rec;
  solvers::Integrator integrator(entry.create(p), solvers::TimeStepControl(p, true), [&](const solvers::SolutionState& s) {
    const ChainFields f = model->evaluateFields(*s.x, s.v.get(), s.a.get(), s.t);
    rec.failedPerStep.push_back(f.energies.failedCells);
    rec.clampForce.push_back(-test::gatherAll(*f.internal)[0]);
    rec.maxMechanical = std::max(rec.maxMechanical, f.energies.kinetic + f.energies.potential);
    if (each) each(s);
  });
  const solvers::SolutionState state = test::integrateFromNominal(integrator, model, "breaking chain test", steps);
  rec.x = test::gatherAll(*state.x);
  rec.v = test::gatherAll(*state.v);
  rec.history = gatherHistory(*model);
  return rec;
}

// A glued Hertz chain of 12 particles, particles 5 and 6 of radius R / 2: the bonds' effective
// radii R* are 0.5 R except bond 5 (0.25 R) and bonds 4 and 6 (0.333 R). Every bond of a chain in
// quasi-static tension carries the same force F, and the glued contact disc is a0^2 = R* delta0,
// so bond 5, the smallest disc, reaches sigma_c = F / (pi a0^2) first. The margins matter: the
// break releases the chain suddenly, and the discrete chain's release waves overshoot the static
// tension (a Gibbs-like ringing); with a smaller particle 6 alone (R* = 0.444 R against 0.48 and
// 0.5 R elsewhere) six more bonds broke in the ringing, with 33 % margins none does. Particle 0
// is clamped, particle 11 pulled along x by a smooth ramp (no velocity jump, so the chain follows
// quasi-statically: the ramp time is ~100 periods of the chain's lowest mode).
constexpr int kParticles = 12;
constexpr double kDelta0 = 1.0e-3 * 0.5 * R;

Teuchos::ParameterList pulledChain(double sigmaC, double pull, double rampTime) {
  auto de = test::chainList(kParticles, "Hertz-Mindlin", R);
  Teuchos::Array<double> radii(kParticles, R);
  radii[5] = 0.5 * R;
  radii[6] = 0.5 * R;
  de.set("Radii", radii);
  Teuchos::ParameterList& bond = de.sublist("Bond");
  bond.set("Initial Overlap", kDelta0);
  bond.set("Breakable", true);
  bond.set("Tensile Strength", sigmaC);
  bond.set("Shear Strength", 10.0 * sigmaC);
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  Teuchos::ParameterList& c = de.sublist("Boundary Conditions").sublist("pull");
  c.set("Type", "Displacement");
  c.set("Particles", Teuchos::Array<int>(1, kParticles - 1));
  c.set("Components", Teuchos::Array<std::string>(1, "x"));
  c.sublist("Function").set("Type", "Smooth Ramp");
  c.sublist("Function").set("Value", pull);
  c.sublist("Function").set("Ramp Time", rampTime);
  return de;
}

}  // namespace

TEST(BreakingChain, PulledChainBreaksAtItsWeakestBondAloneOnAnyNumberOfRanks) {
  const double Estar = dem::HertzMindlinBond::effectiveModulus(E, nu, E, nu);
  const double Rs5 = 0.25 * R;
  // Bond 5 breaks at F* = 0.3 F_n(delta0) (before its glued spheres could separate).
  const double F0 = 4.0 / 3.0 * Estar * std::sqrt(Rs5) * std::pow(kDelta0, 1.5), Fstar = 0.3 * F0;
  const double sigmaC = Fstar / (kPi * Rs5 * kDelta0);
  // Pull: 11 bonds in series at F* stretch by ~11 F* / k_n(delta0); pull twice that.
  const double kn = 2.0 * Estar * std::sqrt(0.5 * R * kDelta0);
  const double pull = 2.0 * 11.0 * Fstar / kn;
  const double m = rho * 4.0 / 3.0 * kPi * R * R * R;
  const double period = 2.0 * kPi * std::sqrt(m / kn) * 11.0;  // lowest mode, roughly
  const double dt = 0.2 * std::sqrt(m / kn);                   // well below 2 / omega_max
  // The break comes near the middle of the ramp (at ~half the pull); run to 70 % of it.
  const int steps = static_cast<int>(70.0 * period / dt);
  auto de = pulledChain(sigmaC, pull, 100.0 * period);
  const auto comm = Tpetra::getDefaultComm();
  auto deSerial = de;
  auto model = rcp(new dem::ParticleChainModel(de, comm));
  auto serial = rcp(new dem::ParticleChainModel(deSerial, comm->split(comm->getRank(), 0)));
  ASSERT_TRUE(model->hasHistory());
  const Record a = run(model, steps, dt), b = run(serial, steps, dt);

  // Exactly one bond broke, bond 5, in tension.
  const int nh = dem::ParticleChainKernel::kHistorySize;
  ASSERT_EQ(a.failedPerStep.back(), 1);
  for (long long c = 0; c + 1 < kParticles; ++c)
    EXPECT_EQ(a.history[static_cast<size_t>(c * nh + dem::ParticleChainKernel::kState)], c == 5 ? dem::kBrokenInTension : dem::kIntact)
        << "bond " << c;
  EXPECT_GT(a.history[5 * nh + dem::ParticleChainKernel::kBreakEnergy], 0.0);
  // It broke when the chain's tension reached F*: the clamp's reaction (the tension of bond 0,
  // equal to bond 5's up to the chain's inertia, which the slow ramp keeps small) brackets F*.
  size_t k = 0;
  while (k < a.failedPerStep.size() && a.failedPerStep[k] == 0) ++k;
  ASSERT_GT(k, 1u);
  ASSERT_LT(k, a.failedPerStep.size());
  // The load grows by ~9e-5 F* per step near the break; measured 1.9e-5 below F* the step before.
  EXPECT_NEAR(a.clampForce[k - 1], Fstar, 3e-4 * Fstar);
  EXPECT_LT(a.clampForce[k - 1], Fstar);
  // The same on 1 and 2 ranks: when it broke, the final state and every history, bit for bit
  // (central differences with a diagonal mass do the same operations on any number of ranks).
  EXPECT_EQ(a.failedPerStep, b.failedPerStep);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.history, b.history);
}

// The observers evaluate into kept vectors (PhysicsModule::evaluateFieldsInto): fields evaluated
// into the vectors of an earlier state must be those of a fresh evaluation, bit for bit, with
// no failure or force jump left over from the earlier state. The pulled chain of the test above
// passes through intact states, the break (a jump) and broken ones.
TEST(BreakingChain, FieldsEvaluatedIntoKeptVectorsAreThoseOfAFreshEvaluation) {
  const double Estar = dem::HertzMindlinBond::effectiveModulus(E, nu, E, nu);
  const double Rs5 = 0.25 * R;
  const double Fstar = 0.3 * 4.0 / 3.0 * Estar * std::sqrt(Rs5) * std::pow(kDelta0, 1.5);
  const double kn = 2.0 * Estar * std::sqrt(0.5 * R * kDelta0);
  const double m = rho * 4.0 / 3.0 * kPi * R * R * R;
  const double period = 2.0 * kPi * std::sqrt(m / kn) * 11.0;
  const double dt = 0.2 * std::sqrt(m / kn);
  auto de = pulledChain(Fstar / (kPi * Rs5 * kDelta0), 2.0 * 11.0 * Fstar / kn, 100.0 * period);
  auto model = rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
  ChainFields kept;
  int states = 0, jumps = 0, withFailures = 0, afterFailures = 0;
  bool earlierFailed = false;
  const auto same = [](const RCP<Vector>& a, const RCP<Vector>& b) { return test::gatherAll(*a) == test::gatherAll(*b); };
  run(model, static_cast<int>(70.0 * period / dt), dt, [&](const solvers::SolutionState& s) {
    const RCP<Vector> before = kept.q;
    model->evaluateFieldsInto(kept, *s.x, s.v.get(), s.a.get(), s.t);
    if (nonnull(before)) {
      EXPECT_EQ(kept.q.get(), before.get()) << "the kept vectors are reused";
    }
    const ChainFields fresh = model->evaluateFields(*s.x, s.v.get(), s.a.get(), s.t);
    EXPECT_TRUE(same(kept.q, fresh.q) && same(kept.v, fresh.v) && same(kept.a, fresh.a)) << "t = " << s.t;
    EXPECT_TRUE(same(kept.internal, fresh.internal) && same(kept.external, fresh.external) &&
                same(kept.inertia, fresh.inertia)) << "t = " << s.t;
    EXPECT_EQ(kept.energies.kinetic, fresh.energies.kinetic);
    EXPECT_EQ(kept.energies.potential, fresh.energies.potential);
    EXPECT_EQ(kept.energies.dissipated, fresh.energies.dissipated);
    EXPECT_EQ(kept.energies.failedCells, fresh.energies.failedCells);
    ASSERT_EQ(kept.failures.size(), fresh.failures.size()) << "t = " << s.t;
    for (size_t i = 0; i < kept.failures.size(); ++i) {
      EXPECT_EQ(kept.failures[i].cell, fresh.failures[i].cell);
      EXPECT_EQ(kept.failures[i].mode, fresh.failures[i].mode);
    }
    EXPECT_EQ(nonnull(kept.internalJump), nonnull(fresh.internalJump)) << "t = " << s.t;
    if (nonnull(kept.internalJump) && nonnull(fresh.internalJump)) {
      EXPECT_EQ(test::gatherAll(*kept.internalJump), test::gatherAll(*fresh.internalJump));
      ++jumps;
    }
    const bool failed = fresh.energies.failedCells > 0;
    withFailures += failed;
    afterFailures += earlierFailed;
    earlierFailed = earlierFailed || failed;
    ++states;
  });
  // The run passed through every kind of state: intact, the break's jump, broken.
  EXPECT_GT(states - withFailures, 10);
  EXPECT_GE(jumps, 1);
  EXPECT_GT(withFailures, 10);
  EXPECT_GT(afterFailures, 10);
}

TEST(BreakingChain, TwoSphereHertzImpactHasHertzsDurationAndRestitutionOne) {
  // Two unbonded spheres touching at t = 0 (delta0 = 0), approaching at v0. Hertz: the contact
  // lasts t_c = 2 Int_0^1 (1 - x^(5/2))^(-1/2) dx  delta_max / v0, delta_max =
  // (15 m* v0^2 / (16 E* sqrt(R*)))^(2/5), i.e. t_c = 2.868 (m*^2 / (R* E*^2 v0))^(1/5)
  // (the issue's 2.87 rounded), with Int = (2/5) B(2/5, 1/2).
  auto de = test::chainList(2, "Parallel Bond", R);
  Teuchos::ParameterList& bond = de.sublist("Bond");
  bond.set("Initial Overlap", 0.0);
  bond.set("Breakable", true);
  bond.set("Unbonded Pairs", Teuchos::Array<int>(1, 0));
  auto model = rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
  const double v0 = 0.1;
  {
    auto xDot = Thyra::createMember(model->get_x_space());
    test::scatterAll({0.5 * v0, 0, 0, -0.5 * v0, 0, 0}, *xDot);
    model->setNominalState(Teuchos::null, xDot);
  }
  const double m = rho * 4.0 / 3.0 * kPi * R * R * R, mstar = 0.5 * m, Rstar = 0.5 * R;
  const double Estar = dem::HertzMindlinBond::effectiveModulus(E, nu, E, nu);
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  const double deltaMax = std::pow(15.0 * mstar * v0 * v0 / (16.0 * Estar * std::sqrt(Rstar)), 0.4);
  const double tcExact = 2.0 * integral * deltaMax / v0;
  const double tcIssue = 2.87 * std::pow(mstar * mstar / (Rstar * Estar * Estar * v0), 0.2);
  const double dt = tcExact / 2000.0;
  // delta(t) = -(q_x^1 - q_x^0); the end of contact is its zero crossing, interpolated linearly.
  double lastDelta = 0.0, lastT = 0.0, tc = -1.0, relativeAfter = 0.0, maxDelta = 0.0;
  run(model, 3000, dt, [&](const solvers::SolutionState& s) {
    const auto x = test::gatherAll(*s.x), v = test::gatherAll(*s.v);
    const double delta = x[0] - x[3];
    maxDelta = std::max(maxDelta, delta);
    if (tc < 0.0 && lastDelta > 0.0 && delta <= 0.0) tc = lastT + dt * lastDelta / (lastDelta - delta);
    lastDelta = delta;
    lastT = s.t;
    relativeAfter = v[3] - v[0];
  });
  ASSERT_GT(tc, 0.0) << "the spheres did not separate";
  std::cout << "Hertz impact: t_c / exact - 1 = " << tc / tcExact - 1 << ", t_c / (2.87 ...) - 1 = " << tc / tcIssue - 1
            << ", delta_max / exact - 1 = " << maxDelta / deltaMax - 1 << ", restitution - 1 = " << relativeAfter / v0 - 1
            << "\n";
  // The interpolated crossing and the discrete trajectory are O(dt^2) = O(2.5e-7) off; 1e-4
  // leaves room for the constant and still pins the exponent and prefactor of Hertz's law.
  EXPECT_NEAR(tc, tcExact, 1e-4 * tcExact);
  EXPECT_NEAR(tc, tcIssue, 5e-3 * tcIssue);  // the issue's rounded 2.87, within 0.5 %
  EXPECT_NEAR(maxDelta, deltaMax, 1e-4 * deltaMax);
  // Elastic contact: they leave with the approach speed (restitution 1, central differences
  // conserve energy to O((omega dt)^2)).
  EXPECT_NEAR(relativeAfter / v0, 1.0, 1e-6);
}

TEST(BreakingChain, EnergyBalanceAcrossABreakIsSecondOrderInTheStep) {
  // Two free glued Hertz spheres pulled apart at v0: the bond stretches, breaks in tension at
  // F* = sigma_c pi R* delta0 (docs/theory/dem-bonds.md 6.1), and the broken pair's contact pushes
  // them apart until they separate and fly off. Nothing acts from outside, so T + U + D (D the
  // break energy) must stay T_0. Across the break the glued force F_H(delta) - F_H(delta0) becomes
  // the contact's F_H(delta): a jump of F_H(delta0) whatever the step. Central differences with
  // the broken force in the half kick that closes the breaking step miss 1/2 F_H(delta0) dq of
  // work there, an O(dt) error (several 1e-3 of T_0 at the coarsest step below); with the left
  // limit in that half kick (BranchingResidual) the balance has the scheme's O((omega dt)^2).
  // Asserted: the observed order of max_n |T + U + D - T_0| / T_0 over two halvings of dt is
  // above 1.8 (a first-order error gives 1), and the bond broke, once, in tension.
  auto de = test::chainList(2, "Hertz-Mindlin", R);
  Teuchos::ParameterList& bond = de.sublist("Bond");
  bond.set("Breakable", true);
  bond.set("Tensile Strength", 1.0e8);  // F* = 0.039 N, a third of F_H(delta0) = 0.115 N
  bond.set("Shear Strength", 1.0e9);
  const double v0 = 0.2;  // T_0 = 1.4e-8 J, about 6 times the energy the bond stores at F*
  std::vector<double> errors;
  for (const double dt : {2.0e-8, 1.0e-8, 5.0e-9}) {
    auto model = rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
    auto xDot = Thyra::createMember(model->get_x_space());
    test::scatterAll({-0.5 * v0, 0, 0, 0.5 * v0, 0, 0}, *xDot);
    model->setNominalState(Teuchos::null, xDot);
    const double m = rho * 4.0 / 3.0 * kPi * R * R * R, T0 = 0.25 * m * v0 * v0;
    double worst = 0.0;
    const int steps = static_cast<int>(std::lround(5.0e-6 / dt));  // the break at ~0.6 us, apart by ~3 us
    const Record rec = run(model, steps, dt, [&](const solvers::SolutionState& s) {
      const ChainFields f = model->evaluateFields(*s.x, s.v.get(), s.a.get(), s.t);
      worst = std::max(worst, std::abs(f.energies.kinetic + f.energies.potential + f.energies.totalDissipated() - T0) / T0);
    });
    ASSERT_EQ(rec.failedPerStep.back(), 1) << "dt = " << dt;
    EXPECT_EQ(rec.history[dem::ParticleChainKernel::kState], dem::kBrokenInTension);
    EXPECT_GT(rec.x[3] - rec.x[0], 0.0) << "the spheres did not move apart";
    errors.push_back(worst);
  }
  std::cout << "energy balance across a break, dt = 2e-8, 1e-8, 5e-9 s: " << errors[0] << ", " << errors[1] << ", "
            << errors[2] << "\n";
  EXPECT_GT(std::log2(errors[0] / errors[1]), 1.8);
  EXPECT_GT(std::log2(errors[1] / errors[2]), 1.8);
}
