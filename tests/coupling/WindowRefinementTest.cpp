// Growing the DE window of a coupled bar by whole elements (issue 15, refinement;
// coupling::WindowRefinement). Independent references: the closed-form field a state was made
// from, and a coupled run that had the grown window from its start. Runs on 1 and 2 ranks
// (coupling_window_refinement_test_np2).
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <functional>
#include <optional>
#include <iostream>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "CoupledScenes.hpp"
#include "InputErrorOf.hpp"
#include "ModelTesting.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/core/CellState.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"
#include "grainbridge/coupling/WindowRefinement.hpp"
#include "grainbridge/dem/BondFailureModel.hpp"
#include "grainbridge/dem/ParticleChainKernel.hpp"
#include "grainbridge/solvers/Integrator.hpp"
#include "grainbridge/solvers/LinearSolverFactory.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

using namespace grainbridge;
using coupling::CoupledModelEvaluator;
using coupling::WindowRefinement;

namespace {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;

/// The long bar of CoupledScenes.hpp with the continuum Homogenized (Linear bonds), so that a
/// uniform state has the same energy per length in both.
test::CoupledSceneSpec longBar(bool mirrored) {
  test::CoupledSceneSpec s = test::longBar(mirrored);
  s.calibration = "Homogenized";
  return s;
}

WindowRefinement::Scene sceneOf(const Teuchos::ParameterList& all) {
  return {all.sublist("Discrete Elements"), all.sublist("Micropolar Continuum"), all.sublist("Coupling")};
}

RCP<CoupledModelEvaluator> build(const WindowRefinement::Scene& scene) {
  WindowRefinement::Scene copy = scene;  // the constructor calibrates the continuum list
  return rcp(new CoupledModelEvaluator(copy.particles, copy.continuum, copy.coupling, Tpetra::getDefaultComm()));
}

/// (u, v, theta)(x) and its rate of a state the continuum carries exactly: uniform axial strain
/// and an infinitesimal rigid rotation, moving with uniform velocities.
struct Field {
  double strain = 2.0e-4, offset = 3.0e-7, rotation = 1.5e-4;
  double vx = 0.02, vy = -0.01, spin = 3.0;
  void at(double x, int derivative, double* u) const {
    if (derivative == 0) {
      u[0] = strain * x + offset;
      u[1] = rotation * x;
      u[2] = rotation;
    } else {
      u[0] = derivative == 1 ? vx : 0.0;
      u[1] = derivative == 1 ? vy : 0.0;
      u[2] = derivative == 1 ? spin : 0.0;
    }
  }
};

/// The field on a module's owned all-dofs.
RCP<Vector> sample(const MechanicsModelEvaluator& module, const Field& field, int derivative) {
  auto v = rcp(new Vector(module.topology().ownedDofMap()));
  auto view = v->getLocalViewHost(Tpetra::Access::OverwriteAll);
  const auto& map = *module.topology().ownedDofMap();
  for (size_t i = 0; i < view.extent(0); i += 3) {
    const long long p = map.getGlobalElement(static_cast<LO>(i)) / 3;
    double x[3] = {0, 0, 0}, u[3];
    module.referencePosition(p, x);
    field.at(x[0], derivative, u);
    for (int k = 0; k < 3; ++k) view(i + k, 0) = u[k];
  }
  return v;
}

/// T + U of the coupled state, as the coupled observer sums it.
double mechanicalEnergy(const CoupledModelEvaluator& model, const Thyra::VectorBase<double>& x,
                        const Thyra::VectorBase<double>& v, const Thyra::VectorBase<double>& a) {
  CoupledModelEvaluator::ModuleState de, fe;
  model.moduleStates(x, &v, &a, 0.0, 1.0, de, fe);
  double e = model.constraintEnergy(x, 0.0, 1.0);
  for (const auto& [module, s] : {std::pair{&model.particleModule(), &de}, {&model.continuumModule(), &fe}}) {
    const auto t = [](const RCP<Vector>& w) { return Thyra::createConstVector<double, LO, GO, Node>(w); };
    const ChainFields f = module->evaluateFields(*t(s->q), t(s->v).get(), t(s->a).get(), 0.0);
    e += f.energies.kinetic + f.energies.potential;
  }
  return e;
}

/// Largest |module dof - field| over a model's points, for derivative 0 and 1, each relative to
/// the field's largest value.
double fieldError(const CoupledModelEvaluator& model, const Thyra::VectorBase<double>& x,
                  const Thyra::VectorBase<double>& v, const Thyra::VectorBase<double>& a, const Field& field) {
  CoupledModelEvaluator::ModuleState de, fe;
  model.moduleStates(x, &v, &a, 0.0, 1.0, de, fe);
  double err[2] = {0.0, 0.0}, scale[2] = {0.0, 0.0};
  for (const auto& [module, s] : {std::pair{&model.particleModule(), &de}, {&model.continuumModule(), &fe}})
    for (int k = 0; k < 2; ++k) {
      const RCP<Vector> exact = sample(*module, field, k);
      auto e = exact->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto got = (k == 0 ? s->q : s->v)->getLocalViewHost(Tpetra::Access::ReadOnly);
      for (size_t i = 0; i < e.extent(0); ++i) {
        err[k] = std::max(err[k], std::abs(got(i, 0) - e(i, 0)));
        scale[k] = std::max(scale[k], std::abs(e(i, 0)));
      }
    }
  double globalErr[2], globalScale[2];
  const auto& comm = *Tpetra::getDefaultComm();
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_MAX, 2, err, globalErr);
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_MAX, 2, scale, globalScale);
  return std::max(globalErr[0] / globalScale[0], globalErr[1] / globalScale[1]);
}

/// The closed-form \p field as the state of \p from, moved by \p grow onto \p to: both states must
/// carry the field (to 1e-12 of its largest value); returns T + U before and after.
std::pair<double, double> transferField(const CoupledModelEvaluator& from, CoupledModelEvaluator& to,
                                        const WindowRefinement& grow, const Field& field) {
  RCP<Thyra::VectorBase<double>> x[3];
  for (int d = 0; d < 3; ++d) {
    x[d] = Thyra::createMember(from.get_x_space());
    from.restrictToUnknowns(*sample(from.particleModule(), field, d), *sample(from.continuumModule(), field, d), *x[d]);
  }
  // The state before is the field (the coupling's dependent dofs reproduce it).
  EXPECT_LT(fieldError(from, *x[0], *x[1], *x[2], field), 1e-12);
  const double before = mechanicalEnergy(from, *x[0], *x[1], *x[2]);
  const WindowRefinement::State moved = grow.transfer(from, to, *x[0], *x[1], *x[2], 0.0);
  EXPECT_LT(fieldError(to, *moved.x, *moved.xDot, *moved.xDotDot, field), 1e-12);
  return {before, mechanicalEnergy(to, *moved.x, *moved.xDot, *moved.xDotDot)};
}

/// \p steps central-difference steps of \p dt on \p start, the window grown by \p grow (if
/// given) at the end of step \p at; the particles' q and q' at the end, gathered.
std::pair<std::vector<double>, std::vector<double>> runCoupled(const RCP<CoupledModelEvaluator>& start,
                                                               const WindowRefinement* grow, double dt, int steps,
                                                               int at) {
  const auto& entry = solvers::stepperRegistry().at("Central Difference", "Solver Type");
  Teuchos::ParameterList p;
  p.set("Time Step", dt);
  p.set("Final Time", steps * dt);
  p.validateParametersAndSetDefaults(*entry.validParameters());
  solvers::Integrator integrator(entry.create(p), solvers::TimeStepControl(p, true), [](const solvers::SolutionState&) {});
  RCP<CoupledModelEvaluator> current = start;
  if (grow)
    integrator.setLayoutChange([&](const solvers::SolutionState& s) -> std::optional<solvers::LayoutChange> {
      if (s.step != at) return std::nullopt;
      auto next = build(grow->refined());
      const WindowRefinement::State m = grow->transfer(*current, *next, *s.x, *s.v, *s.a, s.t);
      solvers::SolutionState state{m.x, m.xDot, m.xDotDot, s.t, s.step};
      current = next;
      return solvers::LayoutChange{next, state, {}};
    });
  // The coupled mass is not diagonal (the ghosts and driven nodes): the default linear solver.
  solvers::StepperContext context;
  context.model = start;
  context.name = "window refinement";
  const int ranks = Tpetra::getDefaultComm()->getSize();
  Teuchos::ParameterList stratimikos = solvers::defaultStratimikosParameters(ranks);
  context.linearSolver = solvers::createLinearSolveFactory(stratimikos, ranks);
  solvers::SolutionState final = solvers::SolutionState::nominal(*start);
  solvers::SolverStatistics stats;
  integrator.integrate(context, final, stats);
  EXPECT_EQ(stats.steps, steps);
  EXPECT_EQ(integrator.layoutChanges(), grow ? 1 : 0);
  CoupledModelEvaluator::ModuleState de, fe;
  current->moduleStates(*final.x, final.v.get(), final.a.get(), final.t, 1.0, de, fe);
  return {test::gatherAll(*de.q), test::gatherAll(*de.v)};
}

/// max |a - b| / max |b|.
double relativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double scale = 0.0, diff = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    scale = std::max(scale, std::abs(b[i]));
    diff = std::max(diff, std::abs(a[i] - b[i]));
  }
  EXPECT_GT(scale, 0.0);
  return diff / scale;
}

}  // namespace

// A uniform strain, an infinitesimal rigid rotation and uniform velocities: the continuum carries
// the state exactly and, calibrated (Homogenized: EA = k_n d, rho A = m / d, the rotary inertia
// per length the grains'), stores the same energy per length as the chain. Growing the window
// turns a strip of continuum into particles, so T + U must not change, and every new particle
// (interpolated from the old continuum) and every kept point must carry the closed-form field.
// Every strategy (Bridging Scale, Arlequin with a penalty and with multipliers, Interface), both
// orientations, 1 and 4 elements; 1 and 2 ranks.
TEST(WindowRefinement, StateTheContinuumCarriesExactlyKeepsItsFieldAndEnergy) {
  const Field field;
  const std::pair<const char*, const char*> strategies[] = {
      {"Bridging Scale", ""}, {"Arlequin", "Penalty"}, {"Arlequin", "Lagrange Multipliers"}, {"Interface", ""}};
  for (const auto& [strategy, enforcement] : strategies)
  for (bool mirrored : {false, true})
    for (int k : {1, 4}) {
      const std::string name = std::string(strategy) + (*enforcement ? std::string(" ") + enforcement : "");
      SCOPED_TRACE(name + ", " + (mirrored ? "Left" : "Right") + ", k = " + std::to_string(k));
      test::CoupledSceneSpec spec = longBar(mirrored);
      spec.strategy = strategy;
      if (*enforcement) spec.enforcement = enforcement;
      const auto all = test::coupledScene(spec);
      const WindowRefinement::Scene scene = sceneOf(*all);
      const WindowRefinement grow(scene, k);
      EXPECT_EQ(grow.newParticles(), 2 * k);
      const auto from = build(scene);
      const auto to = build(grow.refined());
      EXPECT_EQ(to->particleModule().numPoints(), from->particleModule().numPoints() + 2 * k);
      EXPECT_EQ(to->continuumModule().numPoints(), from->continuumModule().numPoints() - k);

      const auto [before, after] = transferField(*from, *to, grow, field);
      // Round-off of sums of ~100 terms: 1e-12 of T + U (the bound is 1e-8).
      EXPECT_NEAR(after, before, 1e-12 * before) << "T + U " << before << " -> " << after;
      if (Tpetra::getDefaultComm()->getRank() == 0)
        std::cout << name << ", " << (mirrored ? "Left" : "Right") << ", k = " << k << ": T + U " << before << " J, relative change "
                  << (after - before) / before << "\n";
      EXPECT_GT(before, 0.0);
    }
}

// A force pulse at the DE-only end runs toward the overlap. Central differences move a
// disturbance by at most one particle per step, so while it is more than n particles away from
// the old window's ghosts, the strip the refinement turns into particles is exactly at rest in
// both runs: a run that grows the window at step n must continue exactly as the run that had the
// grown window from the start (same lists, same state, same model), to round-off.
TEST(WindowRefinement, RunGrownMidwayEqualsTheRunWithTheGrownWindowFromItsStart) {
  for (bool mirrored : {false, true}) {
    SCOPED_TRACE(mirrored ? "Left" : "Right");
    test::CoupledSceneSpec spec = longBar(mirrored);
    spec.particles = 41;                // particle 0 .. 40, the overlap starts at particle 34
    spec.meshStartParticle = 34;
    spec.ghostStartParticle = 36;
    const int end = mirrored ? spec.particles - 1 : 0;  // the DE-only end
    spec.deConditions = "<ParameterList name=\"pulse\"><Parameter name=\"Type\" type=\"string\" value=\"Force\"/>"
                        "<Parameter name=\"Particles\" type=\"Array(int)\" value=\"{" + std::to_string(end) + "}\"/>"
                        "<Parameter name=\"Components\" type=\"Array(string)\" value=\"{x}\"/>"
                        "<ParameterList name=\"Function\"><Parameter name=\"Type\" type=\"string\" value=\"Half Sine Pulse\"/>"
                        "<Parameter name=\"Value\" type=\"double\" value=\"" + std::string(mirrored ? "-1.0" : "1.0") + "\"/>"
                        "<Parameter name=\"Duration\" type=\"double\" value=\"2.0e-7\"/></ParameterList></ParameterList>";
    const auto all = test::coupledScene(spec);
    const WindowRefinement::Scene scene = sceneOf(*all);
    const WindowRefinement grow(scene, 2);
    const double dt = 2.0e-8;
    const int steps = 400, at = 20;  // the ghosts are >= 30 particles from the pulse
    const auto integrate = [&](const RCP<CoupledModelEvaluator>& start, bool change) {
      return runCoupled(start, change ? &grow : nullptr, dt, steps, at);
    };
    const auto grown = integrate(build(scene), true);
    const auto reference = integrate(build(grow.refined()), false);
    const double diff = relativeDifference(grown.first, reference.first);
    EXPECT_LE(diff, 1e-12);
    if (Tpetra::getDefaultComm()->getRank() == 0)
      std::cout << (mirrored ? "Left" : "Right") << ": grown at step " << at << " against grown from the start: "
                << diff << " of the largest displacement\n";
  }
}

// The striker scene (input/coupled_striker_hits_chain.xml: Hertz-Mindlin, Continuum Side Left, a
// striker beyond the last particle) grown by 2 elements at step 10, when the contact's wave has
// crossed at most 10 of the 19 bonds between the struck grain and the ghosts: every particle id
// and the striker's shift by 4, and the run must continue as the one that had the grown window
// from its start (the striker's record included: it is the particle module's last point).
TEST(WindowRefinement, StrikerRunGrownBeforeTheWaveArrivesEqualsTheGrownScene) {
  auto all = Teuchos::getParametersFromXmlFile(std::string(GB_SOURCE_DIR) + "/input/coupled_striker_hits_chain.xml");
  const WindowRefinement::Scene scene = sceneOf(*all);
  const WindowRefinement grow(scene, 2);
  EXPECT_EQ(grow.particleChange().newPoint(30), 34) << "the striker";
  const double dt = 4.0e-8;  // the scene's step is 4.3e-8 s
  const auto grown = runCoupled(build(scene), &grow, dt, 200, 10);
  const auto reference = runCoupled(build(grow.refined()), nullptr, dt, 200, 10);
  const double dq = relativeDifference(grown.first, reference.first), dv = relativeDifference(grown.second, reference.second);
  EXPECT_LE(dq, 1e-12);
  EXPECT_LE(dv, 1e-12);
  if (Tpetra::getDefaultComm()->getRank() == 0)
    std::cout << "striker scene grown at step 10 against the grown scene: q " << dq << ", q' " << dv << " (relative)\n";
  // The striker hit and left (its x velocity is the last point's first dof): by 8 us the contact
  // (2.24 us) is over and it rebounds at about 0.757 m/s (the scene's Hertz estimate, within the
  // scene's own 3e-2), so the compared runs include the whole contact.
  EXPECT_NEAR(reference.second[reference.second.size() - 3], 0.757, 0.03);
}

/// Every cell's committed (or trial) history of a module, gathered on every rank (owner's copy).
std::vector<double> cellHistory(const MechanicsModelEvaluator& module, bool trial) {
  const CellState& s = *module.cellState();
  const ChainTopology& topo = module.topology();
  std::vector<double> local(static_cast<size_t>(topo.numCells() * s.size()), 0.0), all(local.size(), 0.0);
  for (long long c = s.firstCell(); c < s.firstCell() + s.numCells(); ++c)
    if (topo.ownsCell(c))
      for (int i = 0; i < s.size(); ++i)
        local[static_cast<size_t>(c * s.size() + i)] = (trial ? s.trial(c) : s.committed(c))[i];
  Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(),
                                  all.data());
  return all;
}

// Breakable Hertz-Mindlin bonds, one unbonded from the start, and a history value made up for
// every bond (committed 1e-9 (c + 1) and trial 2e-9 (c + 1) as its break energy): after the
// growth every kept bond has its old history under its new id, committed and trial, the new
// bonds their law's initial history, and the Unbonded Pairs of the grown lists name the same
// bond. On 2 ranks bonds change owner.
TEST(WindowRefinement, KeptBondsKeepTheirHistoryUnderTheirNewIds) {
  for (bool mirrored : {false, true}) {
    SCOPED_TRACE(mirrored ? "Left" : "Right");
    test::CoupledSceneSpec spec = longBar(mirrored);
    spec.law = "Hertz-Mindlin";
    spec.overlap = 5.0e-7;
    spec.calibration = "None";  // no energy is compared here
    auto all = test::coupledScene(spec);
    Teuchos::ParameterList& bond = all->sublist("Discrete Elements").sublist("Bond");
    bond.set("Breakable", true);
    const int unbonded = mirrored ? 17 : 3;  // in the DE-only region
    bond.set("Unbonded Pairs", Teuchos::Array<int>(1, unbonded));
    const WindowRefinement::Scene scene = sceneOf(*all);
    const int k = 2;
    const WindowRefinement grow(scene, k);
    const long long shift = mirrored ? 2 * k : 0;
    EXPECT_EQ(grow.refined().particles.sublist("Bond").get<Teuchos::Array<int>>("Unbonded Pairs"),
              Teuchos::Array<int>(1, static_cast<int>(unbonded + shift)));
    const auto from = build(scene);
    const auto to = build(grow.refined());
    ASSERT_TRUE(from->particleModule().hasHistory());
    CellState& state = const_cast<CellState&>(*from->particleModule().cellState());
    constexpr int kMadeUp = dem::ParticleChainKernel::kBreakEnergy, kState = dem::ParticleChainKernel::kState;
    for (long long c = state.firstCell(); c < state.firstCell() + state.numCells(); ++c) state.trial(c)[kMadeUp] = 1e-9 * (c + 1);
    state.commit();
    for (long long c = state.firstCell(); c < state.firstCell() + state.numCells(); ++c) state.trial(c)[kMadeUp] = 2e-9 * (c + 1);
    const std::vector<double> committed = cellHistory(from->particleModule(), false);
    const std::vector<double> trial = cellHistory(from->particleModule(), true);
    const std::vector<double> initial = cellHistory(to->particleModule(), false);  // before the transfer

    auto x = Thyra::createMember(from->get_x_space());
    Thyra::assign(x.ptr(), 0.0);
    grow.transfer(*from, *to, *x, *x, *x, 0.0);
    const std::vector<double> after = cellHistory(to->particleModule(), false);
    const std::vector<double> afterTrial = cellHistory(to->particleModule(), true);
    const int size = from->particleModule().cellState()->size();
    const long long oldCells = from->particleModule().topology().numCells();
    const long long newCells = to->particleModule().topology().numCells();
    ASSERT_EQ(newCells, oldCells + 2 * k);
    for (long long c = 0; c < newCells; ++c) {
      const long long old = grow.particleChange().oldCell(c);
      EXPECT_EQ(old, mirrored ? (c >= 2 * k ? c - 2 * k : -1) : (c < oldCells ? c : -1)) << "bond " << c;
      for (int i = 0; i < size; ++i) {
        const size_t n = static_cast<size_t>(c * size + i), o = static_cast<size_t>(old * size + i);
        EXPECT_EQ(after[n], old >= 0 ? committed[o] : initial[n]) << "bond " << c << ", variable " << i;
        EXPECT_EQ(afterTrial[n], old >= 0 ? trial[o] : initial[n]) << "bond " << c << ", variable " << i;
      }
    }
    // The unbonded bond is still unbonded, and the made-up values arrived.
    EXPECT_EQ(after[static_cast<size_t>((unbonded + shift) * size + kState)], dem::kUnbonded);
    EXPECT_EQ(after[static_cast<size_t>((unbonded + shift) * size + kMadeUp)], 1e-9 * (unbonded + 1));
    EXPECT_EQ(after[static_cast<size_t>(kMadeUp)], mirrored ? 0.0 : 1e-9);
  }
}

TEST(WindowRefinement, BadGeometriesAreRefusedNamingTheEntry) {
  const auto all = test::coupledScene(longBar(false));
  const WindowRefinement::Scene scene = sceneOf(*all);
  EXPECT_NE(test::inputErrorOf([&] { WindowRefinement(scene, 0); }).find("allowed: >= 1"), std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { WindowRefinement(scene, 10); }).find("Number of Elements"), std::string::npos);
  {
    WindowRefinement::Scene graded = scene;
    graded.continuum.sublist("Mesh").set("Grading", 2.0);  // h_0 = 1.37 d: not a whole number
    EXPECT_NE(test::inputErrorOf([&] { WindowRefinement(graded, 1); }).find("whole number of particle spacings; element 0"),
              std::string::npos);
  }
  {
    WindowRefinement::Scene odd = scene;
    odd.continuum.sublist("Mesh").set("Number of Elements", 7);  // h = 20 d / 7
    EXPECT_NE(test::inputErrorOf([&] { WindowRefinement(odd, 1); }).find("whole number of particle spacings"),
              std::string::npos);
  }
  {
    WindowRefinement::Scene radii = scene;
    radii.particles.set("Radii", Teuchos::Array<double>(21, 5.0e-4));
    EXPECT_NE(test::inputErrorOf([&] { WindowRefinement(radii, 1); }).find("Radii"), std::string::npos);
  }
  {
    // A clamp on node 0 of the Right layout: the first element becomes particles.
    test::CoupledSceneSpec spec = longBar(false);
    spec.feConditions = test::clamp("Nodes", 0);
    const auto clamped = test::coupledScene(spec);
    EXPECT_NE(test::inputErrorOf([&] { WindowRefinement(sceneOf(*clamped), 1); }).find("removes point 0"),
              std::string::npos);
  }
}

// A mesh given by its Node Coordinates: the long bar's first 6 elements of 2 d (a fine band the
// window grows into), then 2 coarse elements of 4.5 d. Growing by k <= 6 removes the k elements at
// the particle end and keeps every other node where it was (bit for bit); the regions move by 2 k d;
// the closed-form state keeps its field and T + U, as on the uniform mesh. Growing by 6 leaves the
// prescribed overlap [a, b] = [26 d, 28 d] across a coarse element: the grown model is refused
// (the mesh's limit, which AdaptiveWindow reports). Growing by 7 would turn the 4.5 d element into
// particles: refused, naming it. Both orientations; 1 and 2 ranks.
TEST(WindowRefinement, AnExplicitMeshGrowsIntoItsFineBandAndKeepsTheNodesBeyond) {
  const Field field;
  for (bool mirrored : {false, true}) {
    SCOPED_TRACE(mirrored ? "Left" : "Right");
    const test::CoupledSceneSpec spec = longBar(mirrored);
    const double d = test::spacingOf(spec);
    std::vector<double> x;
    for (int i = 0; i <= 6; ++i) x.push_back((14.0 + 2.0 * i) * d);
    x.push_back(30.5 * d);
    x.push_back(35.0 * d);
    Teuchos::Array<double> nodes;
    if (mirrored)
      for (auto it = x.rbegin(); it != x.rend(); ++it) nodes.push_back(-*it);
    else
      nodes.assign(x.begin(), x.end());
    const auto all = test::coupledScene(spec);
    WindowRefinement::Scene scene = sceneOf(*all);
    scene.continuum.sublist("Mesh").set("Node Coordinates", nodes);
    const auto from = build(scene);
    for (int k : {1, 4}) {
      SCOPED_TRACE("k = " + std::to_string(k));
      const WindowRefinement grow(scene, k);
      EXPECT_EQ(grow.newParticles(), 2 * k);
      const auto kept = grow.refined().continuum.sublist("Mesh").get<Teuchos::Array<double>>("Node Coordinates");
      const Teuchos::Array<double> expected =
          mirrored ? Teuchos::Array<double>(nodes.begin(), nodes.end() - k) : Teuchos::Array<double>(nodes.begin() + k, nodes.end());
      EXPECT_EQ(kept, expected);
      const double shift = (mirrored ? -2.0 : 2.0) * k * d;
      for (const char* bound : {"Prescribed Overlap Start", "Ghost Overlap Start", "Ghost Overlap End"})
        EXPECT_NEAR(grow.refined().coupling.sublist("Regions").get<double>(bound),
                    scene.coupling.sublist("Regions").get<double>(bound) + shift, 1e-12 * d)
            << bound;
      const auto to = build(grow.refined());
      const auto [before, after] = transferField(*from, *to, grow, field);
      // Round-off of sums of ~100 terms, as on the uniform mesh.
      EXPECT_NEAR(after, before, 1e-12 * before);
      if (Tpetra::getDefaultComm()->getRank() == 0)
        std::cout << "explicit mesh, " << (mirrored ? "Left" : "Right") << ", k = " << k << ": T + U relative change "
                  << (after - before) / before << "\n";
    }
    const WindowRefinement sixth(scene, 6);
    EXPECT_NE(test::inputErrorOf([&] { build(sixth.refined()); }).find("must start and end on FE nodes"),
              std::string::npos);
    const std::string seventh = test::inputErrorOf([&] { WindowRefinement(scene, 7); });
    EXPECT_NE(seventh.find(std::string("whole number of particle spacings; element ") + (mirrored ? "1" : "6")),
              std::string::npos)
        << seventh;
    EXPECT_NE(seventh.find("is 4.5 spacings"), std::string::npos) << seventh;
  }
}

// A condition may name its points from the end (-1 the last: BoundaryConditionSet). Right: node
// -1 is the mesh's far end, node 10, which stays the last node, 10 - k after a growth by k = 2.
// Left: node -1 is node 10 at the particles' end, which becomes particles: refused, naming node 10
// (the resolved id, not -1), while node 0, the far end there, keeps its id.
TEST(WindowRefinement, ConditionsCountedFromTheEndAreResolvedFirst) {
  const auto withCondition = [](bool mirrored, int node) {
    test::CoupledSceneSpec spec = test::longBar(mirrored);
    spec.feConditions = "<ParameterList name=\"Hold\"><Parameter name=\"Type\" type=\"string\" value=\"Displacement\"/>"
                        "<Parameter name=\"Nodes\" type=\"Array(int)\" value=\"{" + std::to_string(node) + "}\"/>"
                        "<Parameter name=\"Components\" type=\"Array(string)\" value=\"{x}\"/></ParameterList>";
    return sceneOf(*test::coupledScene(spec));
  };
  const auto nodesOf = [](const WindowRefinement& grow) {
    return grow.refined().continuum.sublist("Boundary Conditions").sublist("Hold").get<Teuchos::Array<int>>("Nodes");
  };
  EXPECT_EQ(nodesOf(WindowRefinement(withCondition(false, -1), 2)), Teuchos::Array<int>(1, 8));
  EXPECT_EQ(nodesOf(WindowRefinement(withCondition(true, 0), 2)), Teuchos::Array<int>(1, 0));
  const std::string message = test::inputErrorOf([&] { WindowRefinement(withCondition(true, -1), 2); });
  EXPECT_NE(message.find("removes point 10 "), std::string::npos) << message;
}
