// Topology that changes during a run (issue 12, item 3): points change role (free <->
// prescribed) between two steps through MechanicsModelEvaluator::withConditions, StateTransfer
// and Integrator::setLayoutChange, and the continued run equals a run that started with the
// final layout. Exact by construction: explicit central differences with a diagonal mass move
// information by at most one cell per step, so a point far from the load is exactly at rest
// (x = x' = x'' = 0, bit for bit) until the wave reaches it; clamping it there, or releasing it,
// changes nothing of the state, and from then on both runs do the same floating-point
// operations on the same numbers. Runs on 1 and 2 ranks (solvers_layout_change_test_np2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "ChainFixtures.hpp"
#include "LayoutChangeTesting.hpp"
#include "ModelTesting.hpp"
#include "PlasticSpringKernel.hpp"
#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/MechanicsModelEvaluator.hpp"
#include "grainbridge/core/StateTransfer.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/solvers/CriticalTimeStep.hpp"
#include "SolverTesting.hpp"
#include "grainbridge/solvers/Integrator.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

using namespace grainbridge;

namespace {

constexpr int kParticles = 41;

/// x, x', x'' of a final state, gathered on every rank.
struct Final : test::FinalState {
  int changes = 0;
};

/// A Linear-bond chain of 41 particles, particle 0 clamped, a half-sine force pulse (x and y) on
/// particle 40, and particle \p p clamped too if \p clampP.
Teuchos::ParameterList chainScene(bool clampP, int p) {
  auto de = test::chainList(kParticles, "Linear");
  test::prescribe(de, "clamp", {0}, {"x", "y", "rotation"});
  if (clampP) test::prescribe(de, "clamp p", {p}, {"x", "y", "rotation"});
  for (const char* c : {"x", "y"}) {
    Teuchos::ParameterList& l = de.sublist("Boundary Conditions").sublist(std::string("pulse ") + c);
    l.set("Type", "Force");
    l.set("Particles", Teuchos::Array<int>(1, kParticles - 1));
    l.set("Components", Teuchos::Array<std::string>(1, c));
    l.sublist("Function").set("Type", "Half Sine Pulse");
    l.sublist("Function").set("Value", std::string(c) == "x" ? 1.0e-2 : 3.0e-3);
    l.sublist("Function").set("Duration", 5.0e-6);
  }
  return de;
}

RCP<MechanicsModelEvaluator> chainModel(bool clampP, int p) {
  auto de = chainScene(clampP, p);
  return rcp(new dem::ParticleChainModel(de, Tpetra::getDefaultComm()));
}

/// One central-difference run of \p steps steps of \p dt on \p model; at the end of step
/// \p changeAt (if > 0) the layout changes to \p newConditions.
Final run(const RCP<MechanicsModelEvaluator>& model, int steps, double dt, int changeAt = 0,
          const BoundaryConditionSet* newConditions = nullptr, double* jump = nullptr) {
  const auto integratorPointer = test::centralDifferenceIntegrator(dt, steps);
  solvers::Integrator& integrator = *integratorPointer;
  RCP<MechanicsModelEvaluator> current = model;
  if (changeAt > 0) {
    integrator.setLayoutChange([&](const solvers::SolutionState& s) -> std::optional<solvers::LayoutChange> {
      if (s.step != changeAt) return std::nullopt;
      RCP<MechanicsModelEvaluator> next = current->withConditions(*newConditions);
      StateTransfer transfer(*current, *next);
      double j[3] = {0, 0, 0};
      solvers::SolutionState moved{transfer.transfer(*s.x, s.t, 1.0, 0, &j[0]),
                                   transfer.transfer(*s.v, s.t, 1.0, 1, &j[1]),
                                   transfer.transfer(*s.a, s.t, 1.0, 2, &j[2]), s.t, s.step};
      if (jump) *jump = std::max({j[0], j[1], j[2]});
      current = next;
      return solvers::LayoutChange{next, moved, {}};
    });
  }
  const solvers::SolutionState state = test::integrateFromNominal(integrator, model, "layout change test", steps);
  return {test::finalState(state, *current), integrator.layoutChanges()};
}

using test::criticalStep;
using test::relativeDifference;

/// max |a - b| / max |b| over x, x', x'' (each scaled by its own max |b|).
double relativeDifference(const Final& a, const Final& b) {
  EXPECT_EQ(a.x.size(), b.x.size());
  EXPECT_EQ(a.v.size(), b.v.size());
  EXPECT_EQ(a.a.size(), b.a.size());
  return std::max({relativeDifference(a.x, b.x), relativeDifference(a.v, b.v), relativeDifference(a.a, b.a)});
}

/// The step: 0.7 of the smaller critical step of the two layouts (both runs use the same dt).
double stepOf(const MechanicsModelEvaluator& l1, const MechanicsModelEvaluator& l2) {
  return 0.7 * std::min(criticalStep(l1), criticalStep(l2));
}

constexpr int kChangeAt = 10, kSteps = 60;

}  // namespace

// Clamp particle p (x, y, rotation = 0) at the end of step 10, while it is exactly at rest (the
// pulse has moved 9 bonds from particle 40), then 50 more steps: the wave reaches p and meets a
// clamp in both runs. Run A (L1, then L1 + clamp p) equals run B (L1 + clamp p from the start);
// and differs from a run that never clamps p (the clamp took effect).
TEST(LayoutChange, ClampingAParticleAtRestEqualsARunStartedClamped) {
  for (int p : {5, 25}) {
    auto l1 = chainModel(false, p), l2 = chainModel(true, p);
    const double dt = stepOf(*l1, *l2);
    double jump = -1.0;
    const Final a = run(l1, kSteps, dt, kChangeAt, &l2->conditions(), &jump);
    const Final b = run(l2, kSteps, dt);
    const Final never = run(chainModel(false, p), kSteps, dt);
    EXPECT_EQ(a.changes, 1);
    EXPECT_EQ(jump, 0.0) << "p = " << p << " was not at rest at the change";
    const double d = relativeDifference(a, b);
    const double effect = relativeDifference(never.q, b.q);
    std::cout << "[verification] clamp particle " << p << " at step " << kChangeAt << " of " << kSteps
              << ": max relative difference to the run started clamped " << d
              << " (the clamp changes q by " << effect << " relative; ranks "
              << Tpetra::getDefaultComm()->getSize() << ")\n";
    EXPECT_LE(d, 1e-14) << "p = " << p;
    EXPECT_GT(effect, 1e-8) << "the wave did not reach the clamp at p = " << p;
  }
}

// The reverse: particle p starts clamped and is released at the end of step 10 (at rest, it
// takes its prescribed x = x' = x'' = 0 as its initial free state); equals a run that had it free
// from the start.
TEST(LayoutChange, ReleasingAClampedParticleAtRestEqualsARunStartedFree) {
  for (int p : {5, 25}) {
    auto l1 = chainModel(false, p), l2 = chainModel(true, p);
    const double dt = stepOf(*l1, *l2);
    double jump = -1.0;
    const Final a = run(l2, kSteps, dt, kChangeAt, &l1->conditions(), &jump);
    const Final b = run(l1, kSteps, dt);
    const Final never = run(chainModel(true, p), kSteps, dt);
    EXPECT_EQ(a.changes, 1);
    EXPECT_EQ(jump, 0.0);  // nothing became prescribed
    const double d = relativeDifference(a, b);
    const double effect = relativeDifference(never.q, b.q);
    std::cout << "[verification] release particle " << p << " at step " << kChangeAt << " of " << kSteps
              << ": max relative difference to the run started free " << d
              << " (keeping the clamp would change q by " << effect << " relative; ranks "
              << Tpetra::getDefaultComm()->getSize() << ")\n";
    EXPECT_LE(d, 1e-14) << "p = " << p;
    EXPECT_GT(effect, 1e-8) << "the wave did not reach p = " << p;
  }
}

// A clamp on a moving point is a jump of its state, and StateTransfer reports it: particle 39,
// next to the loaded one, is moving at step 10 (it is not an exact change, only reported).
TEST(LayoutChange, StateTransferReportsTheJumpOfAClampOnAMovingPoint) {
  auto l1 = chainModel(false, 39), l2 = chainModel(true, 39);
  const double dt = stepOf(*l1, *l2);
  double jump = -1.0;
  run(l1, 12, dt, kChangeAt, &l2->conditions(), &jump);
  EXPECT_GT(jump, 0.0);
}

namespace {

/// Plastic test chain (PlasticSpringKernel: k = 100, f_y = 1, mass 2): 61 nodes, node 0
/// clamped, a force 3 sin(2 pi t) (amplitude 3 f_y, period 1 s) on node 60 (the springs near it
/// yield in tension, unload about their plastic openings, yield in compression), and node p
/// clamped too if \p clampP.
BoundaryConditionSet plasticConditions(bool clampP, int p) {
  return test::plasticChainConditions(61, clampP ? std::vector<int>{0, p} : std::vector<int>{0}, 60);
}

RCP<MechanicsModelEvaluator> plasticModel(bool clampP, int p) {
  return rcp(new MechanicsModelEvaluator(rcp(new ChainTopology(61, Tpetra::getDefaultComm())),
                                         std::make_shared<test::PlasticSpringKernel>(),
                                         plasticConditions(clampP, p), "plastic chain"));
}

using test::cellHistory;

}  // namespace

// History variables survive a role change: the plastic openings of the springs that yielded
// before the change are the committed (and trial) history of the new model, bit for bit, on
// every rank (the straddling cell included); and the continued run, which depends on them (the
// load cycles with a period of 20 steps, so at the change (step 30, node 5 still at rest)
// springs that yielded are unloading elastically about their openings: with the history reset to
// 0 at the change the final state differs by 2e-2 relative), equals the run that started with
// node 5 clamped (history included).
TEST(LayoutChange, HistoryVariablesSurviveTheChange) {
  const int p = 5, changeAt = 30, steps = 80;
  auto l1 = plasticModel(false, p), l2 = plasticModel(true, p);
  const double dt = 0.05;  // dt_crit = 2 / sqrt(4 k / m) = 0.14
  std::vector<double> committedBefore, committedAfter, trialBefore, trialAfter, localBefore, localAfter;
  RCP<MechanicsModelEvaluator> current = l1, last;
  const auto runOn = [&](const RCP<MechanicsModelEvaluator>& model, bool change) {
    const auto integratorPointer = test::centralDifferenceIntegrator(dt, steps);
    solvers::Integrator& integrator = *integratorPointer;
    current = model;
    if (change)
      integrator.setLayoutChange([&](const solvers::SolutionState& s) -> std::optional<solvers::LayoutChange> {
        if (s.step != changeAt) return std::nullopt;
        RCP<MechanicsModelEvaluator> next = current->withConditions(l2->conditions());
        committedBefore = cellHistory(*current, false);
        trialBefore = cellHistory(*current, true);
        committedAfter = cellHistory(*next, false);
        trialAfter = cellHistory(*next, true);
        const CellState &from = *current->cellState(), &to = *next->cellState();
        for (long long c = from.firstCell(); c < from.firstCell() + from.numCells(); ++c) {
          localBefore.push_back(from.committed(c)[0]);
          localAfter.push_back(to.committed(c)[0]);
        }
        StateTransfer transfer(*current, *next);
        solvers::SolutionState moved{transfer.transfer(*s.x, s.t, 1.0, 0), transfer.transfer(*s.v, s.t, 1.0, 1),
                                     transfer.transfer(*s.a, s.t, 1.0, 2), s.t, s.step};
        current = next;
        return solvers::LayoutChange{next, moved, {}};
      });
    solvers::StepperContext context;
    context.model = model;
    context.name = "plastic layout change";
    solvers::SolutionState state = solvers::SolutionState::nominal(*model);
    solvers::SolverStatistics stats;
    integrator.integrate(context, state, stats);
    return Final{{test::gatherAll(*state.x), test::gatherAll(*state.v), test::gatherAll(*state.a), {}},
                 integrator.layoutChanges()};
  };
  const Final a = runOn(l1, true);
  const auto historyA = cellHistory(*current, false);
  const Final b = runOn(l2, false);
  const auto historyB = cellHistory(*current, false);

  ASSERT_FALSE(committedBefore.empty());
  EXPECT_EQ(committedAfter, committedBefore);
  EXPECT_EQ(trialAfter, trialBefore);
  EXPECT_EQ(localAfter, localBefore);  // the straddling cell of rank 1 too
  const double yielded = *std::max_element(committedBefore.begin(), committedBefore.end());
  EXPECT_GT(yielded, 0.0) << "no spring yielded before the change";
  EXPECT_EQ(a.changes, 1);
  const double d = relativeDifference(a, b);
  double dh = 0.0, hScale = 0.0;
  for (size_t i = 0; i < historyA.size(); ++i) {
    dh = std::max(dh, std::abs(historyA[i] - historyB[i]));
    hScale = std::max(hScale, std::abs(historyB[i]));
  }
  std::cout << "[verification] plastic chain, clamp node " << p << " at step " << changeAt << " of " << steps
            << ": largest plastic opening at the change " << yielded << "; state difference to the run started "
            << "clamped " << d << ", history difference " << dh / hScale << " (ranks "
            << Tpetra::getDefaultComm()->getSize() << ")\n";
  EXPECT_LE(d, 1e-14);
  EXPECT_LE(dh, 1e-14 * hScale);
}
