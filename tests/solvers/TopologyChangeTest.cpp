// Topology that changes during a run (issue 12, item 3): points and cells added and removed
// between two steps, on 1, 2 and 3 ranks (solvers_topology_change_test, _np2, _np3), through
// TopologyChange (the old -> new id map), MechanicsModelEvaluator::withTopology (the model of the
// new layout, its contiguous partition and the history moved by cell id), TopologyTransfer (x,
// x', x'' moved by point id) and Integrator::setLayoutChange.
//
// Exact by construction, as tests/solvers/LayoutChangeTest.cpp: explicit central differences
// with a diagonal mass move information by at most one cell per step, so the part of a chain the
// wave has not reached is exactly at rest (x = x' = x'' = 0, bit for bit). A bond between two
// points at rest carries exactly zero force, so adding points at rest beyond the front (or
// removing them) changes no number of the state. The assembly sums each point's forces cell by
// cell in cell order whatever rank owns it, so the new partition changes no rounding either: from
// the change on, the continued run and the run that started with the final layout do the same
// floating-point operations on the same numbers. Each test also shows that it can fail: without
// the change, or without transferring the state (or the history), the run differs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>

#include "ChainFixtures.hpp"
#include "LayoutChangeTesting.hpp"
#include "ModelTesting.hpp"
#include "PlasticSpringKernel.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/MechanicsModelEvaluator.hpp"
#include "grainbridge/core/TopologyChange.hpp"
#include "grainbridge/core/TopologyTransfer.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/solvers/Integrator.hpp"

using namespace grainbridge;

namespace {

using Model = RCP<MechanicsModelEvaluator>;

int ranks() { return Tpetra::getDefaultComm()->getSize(); }

/// A final state gathered on every rank.
struct Final : test::FinalState {
  std::vector<double> history;  ///< committed history of every cell (empty without history)
  int changes = 0;
};

using test::criticalStep;
using test::relativeDifference;

std::vector<double> history(const MechanicsModelEvaluator& model, bool trial = false) {
  return test::cellHistory(model, trial);
}

/// A change of layout at the end of step \p at: the model of the new layout built from the
/// current one (and the id map it used). Without \p transferState the new model starts from rest
/// (x = x' = x'' = 0), the "not transferred" control; \p inspect sees both models at the change.
struct Change {
  int at = 0;
  std::function<Model(const MechanicsModelEvaluator& current)> build;
  std::function<TopologyChange(const MechanicsModelEvaluator& current)> map;
  bool transferState = true;
  std::function<void(const MechanicsModelEvaluator& from, const MechanicsModelEvaluator& to)> inspect;
};

/// One central-difference run of \p steps steps of \p dt on \p model, with an optional change.
Final run(const Model& model, int steps, double dt, const std::optional<Change>& change = std::nullopt) {
  const auto integratorPointer = test::centralDifferenceIntegrator(dt, steps);
  solvers::Integrator& integrator = *integratorPointer;
  Model current = model;
  if (change) {
    integrator.setLayoutChange([&](const solvers::SolutionState& s) -> std::optional<solvers::LayoutChange> {
      if (s.step != change->at) return std::nullopt;
      Model next = change->build(*current);
      if (change->inspect) change->inspect(*current, *next);
      solvers::SolutionState moved = solvers::SolutionState::nominal(*next);
      moved.t = s.t;
      moved.step = s.step;
      if (change->transferState) {
        TopologyTransfer transfer(*current, *next, change->map(*current));
        moved.x = transfer.transfer(*s.x, s.t, 1.0, 0);
        moved.v = transfer.transfer(*s.v, s.t, 1.0, 1);
        moved.a = transfer.transfer(*s.a, s.t, 1.0, 2);
      }
      current = next;
      return solvers::LayoutChange{next, moved, {}};
    });
  }
  const solvers::SolutionState state = test::integrateFromNominal(integrator, model, "topology change test", steps);
  return {test::finalState(state, *current), history(*current), integrator.layoutChanges()};
}

/// The largest of the relative differences of x, x' and x'' (equal lengths expected).
double stateDifference(const Final& a, const Final& b) {
  EXPECT_EQ(a.x.size(), b.x.size());
  return std::max({relativeDifference(a.x, b.x), relativeDifference(a.v, b.v), relativeDifference(a.a, b.a)});
}

// ---------------------------------------------------------------------------------------------
// The DE chain: Linear bonds, a half-sine force pulse (x and y, 5 us) on particle \p loaded, no
// support (the pulse starts a wave that runs along the chain and reflects at its free ends).

Teuchos::ParameterList chainScene(int n, int loaded, double origin = 0.0) {
  auto de = test::chainList(n, "Linear");
  de.set("Origin", origin);
  for (const char* c : {"x", "y"}) {
    Teuchos::ParameterList& l = de.sublist("Boundary Conditions").sublist(std::string("pulse ") + c);
    l.set("Type", "Force");
    l.set("Particles", Teuchos::Array<int>(1, loaded));
    l.set("Components", Teuchos::Array<std::string>(1, c));
    l.sublist("Function").set("Type", "Half Sine Pulse");
    l.sublist("Function").set("Value", std::string(c) == "x" ? 1.0e-2 : 3.0e-3);
    l.sublist("Function").set("Duration", 5.0e-6);
  }
  return de;
}

Model chainModel(int n, int loaded, double origin = 0.0) {
  auto de = chainScene(n, loaded, origin);
  return rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
}

/// The change to the layout of \p target by \p map: the new model takes the kernel (positions,
/// masses, bonds by new id) and the point description of the chain of the new length, and the
/// current conditions moved by the id map.
Change changeTo(const Model& target, int at, std::function<TopologyChange(const MechanicsModelEvaluator&)> map) {
  Change c;
  c.at = at;
  c.map = map;
  c.build = [target, map](const MechanicsModelEvaluator& current) {
    const TopologyChange change = map(current);
    return current.withTopology(change, target->kernelPointer(), change.mapConditions(current.conditions()),
                                target->points());
  };
  return c;
}

constexpr int kChangeAt = 10, kSteps = 100;

/// Runs the chain \p makeOld builds (fresh for each run) for kSteps steps with the change to the
/// layout of \p target by \p map at step kChangeAt, and checks that the run equals the run of
/// \p target (to 1e-14 relative: bit for bit by the argument at the top of the file), that the
/// change took effect (the run without it differs on the points both have, the first
/// \p skipped points of the old chain left out) and that the transfer matters (the run whose new
/// layout started from rest differs).
void expectEquivalent(const std::string& what, const std::function<Model()>& makeOld, const Model& target,
                      const std::function<TopologyChange(const MechanicsModelEvaluator&)>& map, int skipped = 0) {
  const double dt = 0.7 * std::min(criticalStep(*makeOld()), criticalStep(*target));
  Change change = changeTo(target, kChangeAt, map);
  const Final a = run(makeOld(), kSteps, dt, change);
  const Final reference = run(target, kSteps, dt);
  Final never = run(makeOld(), kSteps, dt);
  never.q.erase(never.q.begin(), never.q.begin() + 3 * skipped);
  change.transferState = false;
  const Final fromRest = run(makeOld(), kSteps, dt, change);

  EXPECT_EQ(a.changes, 1);
  const double d = stateDifference(a, reference);
  const double effect = relativeDifference(never.q, reference.q);
  const double notTransferred = relativeDifference(fromRest.q, reference.q);
  std::cout << "[verification] " << what << ": max relative difference to the run started with the final layout "
            << d << " (without the change q differs by " << effect << ", without the transfer by "
            << notTransferred << " relative; ranks " << ranks() << ")\n";
  EXPECT_LE(d, 1e-14) << what;
  EXPECT_GT(effect, 1e-6) << what << ": the wave did not reach the changed end";
  EXPECT_GT(notTransferred, 1e-2) << what << ": the state carried no information";
}

}  // namespace

// (a) A chain of 41 particles loaded at particle 0 grows by 19 particles at rest after its last
// one at the end of step 10 (the wave has moved at most 10 bonds: particles 10..40 are at rest).
// 90 more steps take the wave to the new end and back. The partition changes (3 ranks: 14/14/13
// points -> 20/20/20), so points move between ranks. Equal to the 60-particle run.
TEST(TopologyChange, GrowingAChainAtItsRestingEndEqualsARunStartedLonger) {
  const int n = 41, k = 19;
  expectEquivalent("DE chain grown from 41 to 60 particles at step 10 of 100", [] { return chainModel(n, 0); },
                   chainModel(n + k, 0),
                   [](const MechanicsModelEvaluator& m) { return TopologyChange::appended(m.numPoints(), k); });
}

// (b) The reverse: 60 particles cut back to 41 at the end of step 10 (particles 40..59 at rest,
// removed with their bonds); equal to the 41-particle run. The wave then reflects at the new end.
TEST(TopologyChange, RemovingRestingParticlesEqualsARunStartedShorter) {
  const int n = 60, k = 19;
  expectEquivalent("DE chain cut from 60 to 41 particles at step 10 of 100", [] { return chainModel(n, 0); },
                   chainModel(n - k, 0),
                   [](const MechanicsModelEvaluator& m) { return TopologyChange::removedFromEnd(m.numPoints(), k); });
}

// (b') An explicit id map: the window moves. 60 particles loaded at the last one, particles 0..18
// (at rest) removed at step 10 and the others renumbered, old p -> new p - 19, so every kept
// point and bond changes id (and rank). Equal to the 41-particle run loaded at its last particle
// whose first particle sits where particle 19 of the long chain does: the reference positions
// are sums of particle spacings (ParticleChain), and the bond lever arms come from their
// differences, so a chain started at 0 would have other lever arms in the last bit (the run then
// differs by 1.3e-13 relative). Without the change the chain continues to the left: its particles
// 19..59 are compared with the reference's 0..40.
TEST(TopologyChange, RemovingTheRestingStartWithAnIdMapEqualsARunStartedShorter) {
  const int n = 60, k = 19;
  const double origin = chainModel(n, n - 1)->kernelPointer()->pointPosition(k);
  expectEquivalent("DE chain, particles 0..18 removed and 19..59 renumbered at step 10 of 100",
                   [] { return chainModel(n, n - 1); }, chainModel(n - k, n - k - 1, origin),
                   [](const MechanicsModelEvaluator&) {
                     std::vector<long long> map(n, -1);
                     for (int p = k; p < n; ++p) map[p] = p - k;
                     return TopologyChange(n - k, map);
                   },
                   k);
}

namespace {

// ---------------------------------------------------------------------------------------------
// Plastic test chain (PlasticSpringKernel: k = 100, f_y = 1, mass 2), node 0 clamped, a force
// 3 sin(2 pi t) (3 f_y, period 1 s = 20 steps of 0.05 s) on node 34: the springs next to it yield.

BoundaryConditionSet plasticConditions(long long n) { return test::plasticChainConditions(n, {0}, 34); }

Model plasticModel(long long n) {
  return rcp(new MechanicsModelEvaluator(rcp(new ChainTopology(n, Tpetra::getDefaultComm())),
                                         std::make_shared<test::PlasticSpringKernel>(), plasticConditions(n),
                                         "plastic chain"));
}

}  // namespace

// (c) History moves by cell id across ranks: the plastic chain of 61 nodes grows to 100 at the
// end of step 20 (the wave from node 34 has reached at most node 54). The new partition moves
// springs that yielded to another rank (10 springs around node 34 have yielded; 2 ranks: 31/30 ->
// 50/50 points, 8 of them move from rank 1 to rank 0; 3 ranks: 21/20/20 -> 34/33/33, 5). Their
// committed and trial openings are those of the old model, bit for bit, the new springs 60..98
// start at 0, and the continued run (state and history) equals the 100-node run. Without the
// history transfer (new model with virgin springs, state transferred) the run differs.
TEST(TopologyChange, HistoryOfRemainingCellsMovesBetweenRanks) {
  const long long n = 61, grown = 100;
  const int at = 20, steps = 80;
  const double dt = 0.05;  // dt_crit = 2 / sqrt(4 k / m) = 0.14
  const TopologyChange change = TopologyChange::appended(n, grown - n);
  std::vector<double> before, after, trialBefore, trialAfter;
  long long moved = 0, yielded = 0;
  Change grow;
  grow.at = at;
  grow.map = [&](const MechanicsModelEvaluator&) { return change; };
  grow.build = [&](const MechanicsModelEvaluator& current) {
    return current.withTopology(change, std::make_shared<test::PlasticSpringKernel>(), plasticConditions(grown));
  };
  grow.inspect = [&](const MechanicsModelEvaluator& from, const MechanicsModelEvaluator& to) {
    before = history(from);
    trialBefore = history(from, true);
    after = history(to);
    trialAfter = history(to, true);
    long long local = 0;
    for (long long c = 0; c < from.topology().numCells(); ++c)
      if (from.topology().ownsCell(c) && !to.topology().ownsCell(c) && before[c] != 0.0) ++local;
    Teuchos::reduceAll<int, long long>(*from.topology().comm(), Teuchos::REDUCE_SUM, local, Teuchos::outArg(moved));
    yielded = std::count_if(before.begin(), before.end(), [](double p) { return p != 0.0; });
  };
  const Final a = run(plasticModel(n), steps, dt, grow);
  const Final reference = run(plasticModel(grown), steps, dt);

  ASSERT_EQ(before.size(), static_cast<size_t>(n - 1));
  ASSERT_EQ(after.size(), static_cast<size_t>(grown - 1));
  for (long long c = 0; c < grown - 1; ++c) {
    EXPECT_EQ(after[c], c < n - 1 ? before[c] : 0.0) << "committed opening of spring " << c;
    EXPECT_EQ(trialAfter[c], c < n - 1 ? trialBefore[c] : 0.0) << "trial opening of spring " << c;
  }
  EXPECT_GT(yielded, 0) << "no spring yielded before the change";
  if (ranks() > 1) {
    EXPECT_GT(moved, 0) << "no yielded spring changed rank";
  }

  // The control: the same change with the history left at its initial value.
  Change forget = grow;
  forget.inspect = nullptr;
  forget.build = [&](const MechanicsModelEvaluator& current) -> Model {
    return rcp(new MechanicsModelEvaluator(rcp(new ChainTopology(grown, current.topology().comm())),
                                           std::make_shared<test::PlasticSpringKernel>(), plasticConditions(grown),
                                           "plastic chain"));
  };
  const Final virgin = run(plasticModel(n), steps, dt, forget);

  const double d = stateDifference(a, reference);
  const double dh = relativeDifference(a.history, reference.history);
  const double effect = relativeDifference(virgin.q, reference.q);
  std::cout << "[verification] plastic chain grown from 61 to 100 nodes at step " << at << " of " << steps << ": "
            << yielded << " springs yielded, " << moved << " of them moved rank; state difference to the run "
            << "started with 100 nodes " << d << ", history difference " << dh
            << " (without the history transfer q differs by " << effect << " relative; ranks " << ranks() << ")\n";
  EXPECT_LE(d, 1e-14);
  EXPECT_LE(dh, 1e-14);
  EXPECT_GT(effect, 1e-3) << "the history carried no information";
}

// The field transfer by point id, value by value: 6 free nodes, old point 0 removed, old points
// 1..5 become new points 4..8 (shift +3), new points 0..3 and 9 are new, new point 9 clamped. On 2
// and 3 ranks the kept values cross ranks (6 -> 10 points: rank 0 owns old 0..2, new 0..4).
// Old x = 1000 p + k on dof k of point p; the new points take setNewPointValues (-(p + 0.1 k +
// 0.01 derivative)); the jump is the largest |0 - value new point 9 would have had|.
TEST(TopologyChange, TransferMovesEveryValueByPointId) {
  const auto model = [](long long n, bool clampLast) {
    Teuchos::ParameterList list("Boundary Conditions");
    if (clampLast) {
      Teuchos::ParameterList& c = list.sublist("clamp");
      c.set("Type", "Displacement");
      c.set("Nodes", Teuchos::Array<int>(1, -1));
      c.set("Components", Teuchos::Array<std::string>(std::vector<std::string>{"x", "y", "rotation"}));
    }
    return rcp(new MechanicsModelEvaluator(rcp(new ChainTopology(n, Tpetra::getDefaultComm())),
                                           std::make_shared<test::PlasticSpringKernel>(),
                                           BoundaryConditionSet::create(list, n, "Nodes"), "transfer chain"));
  };
  auto from = model(6, false), to = model(10, true);
  TopologyTransfer transfer(*from, *to, TopologyChange(10, {-1, 4, 5, 6, 7, 8}));
  const auto newValue = [](long long p, int derivative, int k) { return -(p + 0.1 * k + 0.01 * derivative); };
  transfer.setNewPointValues([&](long long p, int derivative, double* v) {
    for (int k = 0; k < 3; ++k) v[k] = newValue(p, derivative, k);
  });
  auto x = Thyra::createMember(from->get_x_space());
  std::vector<double> old(18);
  for (int p = 0; p < 6; ++p)
    for (int k = 0; k < 3; ++k) old[3 * p + k] = 1000.0 * p + k;
  test::scatterAll(old, *x);
  for (int derivative : {0, 2}) {
    double jump = -1.0;
    const std::vector<double> moved = test::gatherAll(*transfer.transfer(*x, 0.0, 1.0, derivative, &jump));
    ASSERT_EQ(moved.size(), 27u);  // points 0..8 free, 9 clamped
    for (int p = 0; p < 9; ++p)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(moved[3 * p + k], p >= 4 ? 1000.0 * (p - 3) + k : newValue(p, derivative, k))
            << "dof " << k << " of new point " << p;
    EXPECT_EQ(jump, std::abs(newValue(9, derivative, 2)));  // the largest |value| of point 9
  }
}

// Bad input: an id map naming points that do not exist, two points on one, a map of the wrong
// size for the models, a condition on a removed point: InputError naming the entry.
TEST(TopologyChange, BadIdMapsAreInputErrors) {
  const auto expectInputError = [](const std::function<void()>& f, const std::string& words) {
    try {
      f();
      ADD_FAILURE() << "no InputError; expected one saying '" << words << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expectInputError([] { (void)TopologyChange(5, {0, 1, 7}); }, "old point 2 maps onto point 7, which does not exist");
  expectInputError([] { (void)TopologyChange(5, {0, -2}); }, "old point 1 maps onto point -2");
  expectInputError([] { (void)TopologyChange(5, {0, 3, 3}); }, "old points 1 and 2 both map onto new point 3");
  expectInputError([] { (void)TopologyChange(0, {}); }, "needs at least 1");
  expectInputError([] { TopologyChange::removedFromEnd(5, 5); }, "cannot remove 5 of the 5 points");
  expectInputError([] { TopologyChange::appended(5, -1); }, "cannot grow a chain of 5 points by -1");

  auto model = plasticModel(61);
  expectInputError([&] { TopologyChange::removedFromEnd(61, 30).mapConditions(model->conditions()); },
                   "pull' acts on point 34, which is removed");
  auto grown = plasticModel(70);
  expectInputError([&] { (void)TopologyTransfer(*model, *grown, TopologyChange::appended(61, 8)); },
                   "have 61 and 70 points, but the id map is one of 61 old points onto 69 new ones");
  expectInputError([&] {
    model->withTopology(TopologyChange::appended(60, 9), std::make_shared<test::PlasticSpringKernel>(),
                        plasticConditions(69));
  }, "the id map is one of 60 old points");
  // Two laws with different history variables (plastic springs, breakable DE bonds) are refused.
  auto breakable = test::chainList(70, "Hertz-Mindlin");
  breakable.sublist("Bond").set("Breakable", true);
  expectInputError([&] {
    dem::ParticleChainModel b(breakable, Tpetra::getDefaultComm());
    (void)TopologyTransfer(*model, b, TopologyChange::appended(61, 9));
  }, "the history variables of");
}
