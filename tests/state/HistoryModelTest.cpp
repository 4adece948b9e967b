// MechanicsModelEvaluator with a kernel that carries history (PlasticSpringKernel, k = 100,
// f_y = 1, yield opening 0.01): the trial / commit / restore contract against closed-form forces,
// the consistent tangent against central differences of the residual in the elastic and the
// plastic branch, and the same residual, tangent and history on 1 and 2 ranks (this executable
// also runs on 2 ranks, as state_history_model_test_np2).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "ModelTesting.hpp"
#include "PlasticSpringKernel.hpp"
#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/HistoryDependentModel.hpp"
#include "grainbridge/core/MechanicsModelEvaluator.hpp"

using namespace grainbridge;
using test::State;

namespace {

constexpr double kStiffness = 100.0, kYield = 1.0, kYieldOpening = kYield / kStiffness;

/// A chain of \p nPoints points joined by plastic springs, every dof free.
RCP<MechanicsModelEvaluator> plasticChain(int nPoints, const RCP<const Comm>& comm = Tpetra::getDefaultComm()) {
  auto topology = rcp(new ChainTopology(nPoints, comm));
  return rcp(new MechanicsModelEvaluator(topology, std::make_shared<test::PlasticSpringKernel>(),
                                         BoundaryConditionSet(), "plastic chain"));
}

/// The trial (or committed) history of every cell on every rank, each cell taken from the rank
/// that owns it.
std::vector<double> gatherHistory(const MechanicsModelEvaluator& model, bool trial) {
  const CellState& s = *model.cellState();
  const ChainTopology& topo = model.topology();
  std::vector<double> local(static_cast<size_t>(topo.numCells() * s.size()), 0.0), all(local.size());
  for (long long c = s.firstCell(); c < s.firstCell() + s.numCells(); ++c) {
    if (!topo.ownsCell(c)) continue;
    const double* h = trial ? s.trial(c) : s.committed(c);
    for (int i = 0; i < s.size(); ++i) local[static_cast<size_t>(c * s.size() + i)] = h[i];
  }
  Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_SUM, static_cast<int>(local.size()),
                                  local.data(), all.data());
  return all;
}

/// Every cell this rank evaluates but does not own (the one straddling the boundary with the
/// previous rank) has the trial history of its owner, to the last bit.
void expectGhostCellsAgree(const MechanicsModelEvaluator& model) {
  const CellState& s = *model.cellState();
  const ChainTopology& topo = model.topology();
  EXPECT_EQ(s.firstCell(), topo.firstCell());
  EXPECT_EQ(s.numCells(), topo.numLocalCells());
  const auto trial = gatherHistory(model, true), committed = gatherHistory(model, false);
  for (long long c = s.firstCell(); c < s.firstCell() + s.numCells(); ++c)
    for (int i = 0; i < s.size(); ++i) {
      EXPECT_EQ(s.trial(c)[i], trial[static_cast<size_t>(c * s.size() + i)]) << "cell " << c;
      EXPECT_EQ(s.committed(c)[i], committed[static_cast<size_t>(c * s.size() + i)]) << "cell " << c;
    }
}

/// x with axial openings dn (q_x of point 0 is 0), q_y and rotation from \p transverse if given.
State axialState(const std::vector<double>& dn, const std::vector<double>& transverse = {}) {
  State s;
  double qx = 0.0;
  for (size_t i = 0; i <= dn.size(); ++i) {
    if (i > 0) qx += dn[i - 1];
    s.x.push_back(qx);
    s.x.push_back(transverse.empty() ? 0.0 : transverse[2 * i]);
    s.x.push_back(transverse.empty() ? 0.0 : transverse[2 * i + 1]);
  }
  return s;
}

/// Axial point forces f_i = N_{i-1} - N_i of cell normal forces N.
std::vector<double> axialForces(const std::vector<double>& N) {
  std::vector<double> f(N.size() + 1, 0.0);
  for (size_t c = 0; c < N.size(); ++c) {
    f[c] -= N[c];
    f[c + 1] += N[c];
  }
  return f;
}

void expectAxialForces(const std::vector<double>& f, const std::vector<double>& expected, const char* what) {
  ASSERT_EQ(f.size(), 3 * expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(f[3 * i], expected[i], 1e-12) << what << ", point " << i;
    EXPECT_EQ(f[3 * i + 1], 0.0) << what;
    EXPECT_EQ(f[3 * i + 2], 0.0) << what;
  }
}

void expectHistory(const std::vector<double>& h, const std::vector<double>& expected, const char* what) {
  ASSERT_EQ(h.size(), expected.size());
  for (size_t c = 0; c < h.size(); ++c) EXPECT_NEAR(h[c], expected[c], 1e-15) << what << ", cell " << c;
}

double potentialEnergy(const Thyra::ModelEvaluator<double>& model, const State& s) {
  auto x = Thyra::createMember(model.get_x_space());
  test::scatterAll(s.x, *x);
  auto in = model.createInArgs();
  in.set_x(x);
  auto g = Thyra::createMember(model.get_g_space(0));
  auto out = model.createOutArgs();
  out.set_g(0, g);
  model.evalModel(in, out);
  return Thyra::get_ele(*g, 1);
}

}  // namespace

// Five points, four cells. x1 opens cells 0 and 2 by 0.02 (twice the yield opening) and cells 1
// and 3 by 0.005: from p = 0, cells 0 and 2 yield (p_trial = 0.02 - 0.01 = 0.01, N = f_y = 1),
// cells 1 and 3 stay elastic (N = k dn = 0.5). On 2 ranks cell 2 straddles the rank boundary.
TEST(HistoryModel, TrialCommitRestoreAgainstClosedForm) {
  auto model = plasticChain(5);
  HistoryDependentModel* history = dynamic_cast<HistoryDependentModel*>(model.get());
  ASSERT_NE(history, nullptr);
  ASSERT_TRUE(model->hasHistory());
  EXPECT_EQ(model->cellState()->names(), std::vector<std::string>{"plastic opening"});
  EXPECT_EQ(model->historyBytes(), 2u * static_cast<size_t>(model->topology().numLocalCells()) * sizeof(double));
  const std::vector<double> zero(4, 0.0), plastic{0.01, 0.0, 0.01, 0.0};
  const State x1 = axialState({0.02, 0.005, 0.02, 0.005});
  const State xe = axialState({0.004, 0.002, 0.004, 0.002});  // elastic from p = 0 and from p = 0.01

  // Beyond yield: the trial history moves, the committed one does not.
  expectHistory(gatherHistory(*model, false), zero, "initial committed");
  const auto f1 = test::residual(*model, x1);
  expectAxialForces(f1, axialForces({1.0, 0.5, 1.0, 0.5}), "x1 from p = 0");
  expectHistory(gatherHistory(*model, true), plastic, "trial at x1");
  expectHistory(gatherHistory(*model, false), zero, "committed after evaluating x1");
  expectGhostCellsAgree(*model);
  // The stored energy of the trial state, 2 * 1/2 k 0.01^2 + 2 * 1/2 k 0.005^2 (the energy path
  // of the assembler passes the history too).
  EXPECT_NEAR(potentialEnergy(*model, x1), 0.0125, 1e-15);

  // A second iterate of the same step starts from the committed state, not from the trial state
  // of the previous evaluation: xe is elastic from p = 0 (N = k dn).
  expectAxialForces(test::residual(*model, xe), axialForces({0.4, 0.2, 0.4, 0.2}), "xe from p = 0");
  EXPECT_EQ(gatherHistory(*model, true), zero);

  // Rejected step: restore brings the trial state back to the committed one and leaves no trace
  // of the plastic flow; evaluations are repeatable (x1 again gives f1 to the last bit).
  EXPECT_EQ(test::residual(*model, x1), f1);
  expectHistory(gatherHistory(*model, true), plastic, "trial at x1, again");
  history->restoreState();
  EXPECT_EQ(gatherHistory(*model, true), zero);
  EXPECT_EQ(gatherHistory(*model, false), zero);
  EXPECT_EQ(test::residual(*model, x1), f1);

  // Accepted step: commit makes the trial history the committed one.
  history->commitState();
  expectHistory(gatherHistory(*model, false), plastic, "committed after commit");
  EXPECT_EQ(gatherHistory(*model, false), gatherHistory(*model, true));
  // Idempotent: the same state after the commit gives the same force and the same history.
  expectAxialForces(test::residual(*model, x1), axialForces({1.0, 0.5, 1.0, 0.5}), "x1 from p = 0.01");
  EXPECT_EQ(gatherHistory(*model, true), gatherHistory(*model, false));

  // Unloading to xe from the committed p = 0.01: cells 0 and 2 N = k (0.004 - 0.01) = -0.6.
  expectAxialForces(test::residual(*model, xe), axialForces({-0.6, 0.2, -0.6, 0.2}), "xe from p = 0.01");
  expectHistory(gatherHistory(*model, true), plastic, "trial at xe");
  // evaluateFields (observers) sees the same history: internal forces and stored energy
  // 2 * 1/2 k 0.006^2 + 2 * 1/2 k 0.002^2 = 0.004.
  {
    auto x = Thyra::createMember(model->get_x_space());
    test::scatterAll(xe.x, *x);
    const ChainFields fields = model->evaluateFields(*x, nullptr, nullptr, 0.0);
    expectAxialForces(test::gatherAll(*fields.internal), axialForces({-0.6, 0.2, -0.6, 0.2}), "evaluateFields");
    EXPECT_NEAR(fields.energies.potential, 0.004, 1e-15);
  }
  // Reversed yield: cell 0 at dn = -0.005 from p = 0.01 (f = -1.5): p_trial = -0.005 + 0.01 = 0.005.
  const auto fr = test::residual(*model, axialState({-0.005, 0.002, 0.004, 0.002}));
  expectAxialForces(fr, axialForces({-1.0, 0.2, -0.6, 0.2}), "reversed yield");
  expectHistory(gatherHistory(*model, true), {0.005, 0.0, 0.01, 0.0}, "trial after reversed yield");
  history->restoreState();
  expectHistory(gatherHistory(*model, true), plastic, "trial after the second restore");
  expectGhostCellsAgree(*model);
}

// W (beta = 1) against central differences of the residual in x, with the committed history
// fixed at a plastic state (p = 0.01, 0, 0.01, 0). The law is piecewise linear, so the
// differences are exact up to round-off as long as the step (1e-7) does not cross a yield kink;
// the states keep |f_trial| at 0.5 f_y (elastic) or 1.5 f_y (plastic) per cell, 0.005 in dn away
// from the kink. Transverse dofs carry random values (elastic shear and bending).
TEST(HistoryModel, ConsistentTangentMatchesFiniteDifferencesInBothBranches) {
  const int nPoints = 5;
  auto model = plasticChain(nPoints);
  test::residual(*model, axialState({0.02, 0.005, 0.02, 0.005}));
  model->commitState();
  const auto committed = gatherHistory(*model, false);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const struct {
    const char* name;
    std::vector<double> factor;  // |f_trial| / f_y per cell, with sign
  } cases[] = {{"elastic", {0.5, -0.5, 0.5, -0.5}},
               {"plastic", {1.5, -1.5, -1.5, 1.5}},
               {"mixed", {1.5, 0.5, -0.5, -1.5}}};
  for (const auto& branch : cases) {
    std::vector<double> dn, transverse;
    for (int c = 0; c + 1 < nPoints; ++c) dn.push_back(committed[c] + branch.factor[c] * kYieldOpening);
    for (int i = 0; i < 2 * nPoints; ++i) transverse.push_back(1e-3 * u(gen));
    const State s = axialState(dn, transverse);
    const auto W = test::denseW(*model, s, 1.0, 0.0);
    const auto J = test::finiteDifferenceJacobian(*model, s, std::vector<double>(s.x.size(), 1e-7));
    const double err = test::maxRelativeDifference(W, J);
    std::cout << "[verification] plastic chain tangent vs central differences, " << branch.name << ": " << err << "\n";
    EXPECT_LT(err, 1e-6) << branch.name;
    // By hand: point 0 touches only cell 0, point 4 only cell 3: W_xx = k (elastic) or 0 (plastic).
    const int n = static_cast<int>(s.x.size());
    EXPECT_EQ(W[0], std::abs(branch.factor[0]) < 1 ? kStiffness : 0.0) << branch.name;
    EXPECT_EQ(W[12 * n + 12], std::abs(branch.factor[3]) < 1 ? kStiffness : 0.0) << branch.name;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) EXPECT_EQ(W[i * n + j], W[j * n + i]) << branch.name;
    // Neither W nor the differences touched the committed state.
    EXPECT_EQ(gatherHistory(*model, false), committed);
  }
}

// A loading path over 7 steps on 9 points, two evaluations per step (a "Newton iterate" and the
// accepted state), one step rejected and retried: the residual, the tangent and the trial and
// committed histories on this communicator (1 or 2 ranks) against a copy of the model on one
// rank, built on a split of the communicator. Every cell yields during the path, the cell
// straddling the rank boundary included.
TEST(HistoryModel, SameResidualTangentAndHistoryOnOneAndTwoRanks) {
  const auto comm = Tpetra::getDefaultComm();
  const int nPoints = 9;
  auto model = plasticChain(nPoints, comm);
  auto serial = plasticChain(nPoints, comm->split(comm->getRank(), 0));
  const double g[] = {0.5, 1.0, 1.6, 0.9, -0.4, -1.7, 0.2};
  auto stateAt = [&](int step, double fraction) {
    std::vector<double> dn, transverse;
    for (int c = 0; c + 1 < nPoints; ++c) dn.push_back(fraction * g[step] * 0.01 * (1.0 + 0.15 * c));
    for (int i = 0; i < 2 * nPoints; ++i) transverse.push_back(1e-3 * std::sin(0.7 * i + step));
    return axialState(dn, transverse);
  };
  auto compare = [&](const char* what, int step) {
    expectGhostCellsAgree(*model);
    EXPECT_EQ(gatherHistory(*model, true), gatherHistory(*serial, true)) << what << ", step " << step;
    EXPECT_EQ(gatherHistory(*model, false), gatherHistory(*serial, false)) << what << ", step " << step;
  };
  double worstResidual = 0.0, worstW = 0.0;
  auto evaluate = [&](const State& s, int step) {
    const auto f = test::residual(*model, s), fs = test::residual(*serial, s);
    double fmax = 0.0;
    for (double v : fs) fmax = std::max(fmax, std::abs(v));
    for (size_t i = 0; i < f.size(); ++i) {
      EXPECT_NEAR(f[i], fs[i], 1e-14 * fmax) << "step " << step << ", dof " << i;
      worstResidual = std::max(worstResidual, std::abs(f[i] - fs[i]) / fmax);
    }
    compare("after the residual", step);
  };
  std::vector<double> everYielded(nPoints - 1, 0.0);
  for (int step = 0; step < 7; ++step) {
    evaluate(stateAt(step, 0.8), step);
    if (step == 3) {  // rejected, then retried
      evaluate(stateAt(step, 1.0), step);
      model->restoreState();
      serial->restoreState();
      compare("after restore", step);
    }
    const State s = stateAt(step, 1.0);
    evaluate(s, step);
    if (step == 5) {
      const auto W = test::denseW(*model, s, 1.0, 0.0), Ws = test::denseW(*serial, s, 1.0, 0.0);
      worstW = test::maxRelativeDifference(W, Ws);
      EXPECT_LT(worstW, 1e-15);
      compare("after W", step);
    }
    model->commitState();
    serial->commitState();
    compare("after commit", step);
    const auto p = gatherHistory(*model, false);
    for (size_t c = 0; c < p.size(); ++c) everYielded[c] = std::max(everYielded[c], std::abs(p[c]));
  }
  if (comm->getRank() == 0)
    std::cout << "[verification] plastic chain on " << comm->getSize() << " rank(s) vs 1: residual "
              << worstResidual << " of max |f|, W " << worstW << "; histories compared bit for bit\n";
  for (size_t c = 0; c < everYielded.size(); ++c) EXPECT_GT(everYielded[c], 0.0) << "cell " << c << " never yielded";
}
