#pragma once
/// \file LayoutChangeTesting.hpp
/// \brief What the layout-change tests share (LayoutChangeTest, TopologyChangeTest): an explicit
/// central-difference integrator, the critical step, the history of every cell gathered on every
/// rank and a relative difference.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Teuchos_Array.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>

#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/MechanicsModelEvaluator.hpp"
#include "grainbridge/solvers/CriticalTimeStep.hpp"
#include "grainbridge/solvers/Integrator.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"
#include "SolverTesting.hpp"

namespace grainbridge::test {

/// An Integrator of \p steps central-difference steps of \p dt (no observer).
inline std::unique_ptr<solvers::Integrator> centralDifferenceIntegrator(double dt, int steps) {
  const auto& entry = solvers::stepperRegistry().at("Central Difference", "Solver Type");
  Teuchos::ParameterList p;
  p.set("Time Step", dt);
  p.set("Final Time", steps * dt);
  p.validateParametersAndSetDefaults(*entry.validParameters());
  return std::make_unique<solvers::Integrator>(entry.create(p), solvers::TimeStepControl(p, true),
                                               [](const solvers::SolutionState&) {});
}

/// The explicit critical step of \p model at its nominal state.
inline double criticalStep(const MechanicsModelEvaluator& model) {
  auto in = model.getNominalValues();
  solvers::MassMatrixInverse Minv(model, in, Teuchos::null);
  return solvers::criticalTimeStep(model, in, *Minv.diagonal());
}

/// Committed (or trial) history of every cell, from its owner, on every rank (empty without
/// history).
inline std::vector<double> cellHistory(const MechanicsModelEvaluator& model, bool trial) {
  const CellState* s = model.cellState();
  if (!s) return {};
  const ChainTopology& topo = model.topology();
  std::vector<double> local(static_cast<size_t>(topo.numCells() * s->size()), 0.0), all(local.size());
  for (long long c = s->firstCell(); c < s->firstCell() + s->numCells(); ++c) {
    if (!topo.ownsCell(c)) continue;
    for (int i = 0; i < s->size(); ++i)
      local[static_cast<size_t>(c * s->size() + i)] = (trial ? s->trial(c) : s->committed(c))[i];
  }
  Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_SUM, static_cast<int>(local.size()),
                                  local.data(), all.data());
  return all;
}

/// Conditions of the plastic test chain (PlasticSpringKernel) of \p nodes nodes: every node of
/// \p clamped held in x, y and rotation, a force 3 sin(2 pi t) (amplitude 3 f_y, period 1 s) along
/// x on node \p pulled.
inline BoundaryConditionSet plasticChainConditions(long long nodes, const std::vector<int>& clamped, int pulled) {
  Teuchos::ParameterList list("Boundary Conditions");
  for (int node : clamped) {
    Teuchos::ParameterList& c = list.sublist("clamp " + std::to_string(node));
    c.set("Type", "Displacement");
    c.set("Nodes", Teuchos::Array<int>(1, node));
    c.set("Components", Teuchos::Array<std::string>(std::vector<std::string>{"x", "y", "rotation"}));
  }
  Teuchos::ParameterList& f = list.sublist("pull");
  f.set("Type", "Force");
  f.set("Nodes", Teuchos::Array<int>(1, pulled));
  f.set("Components", Teuchos::Array<std::string>(1, "x"));
  f.sublist("Function").set("Type", "Sine");
  f.sublist("Function").set("Value", 3.0);
  f.sublist("Function").set("Frequency", 1.0);
  return BoundaryConditionSet::create(list, nodes, "Nodes");
}

/// The end of a run, gathered on every rank: x, x', x'' (free dofs) and q (every dof, free and
/// prescribed, so that runs with different layouts compare).
struct FinalState {
  std::vector<double> x, v, a, q;
};

/// \p state, the last state of a run whose model is now \p model (the layout after any change).
inline FinalState finalState(const solvers::SolutionState& state, const MechanicsModelEvaluator& model) {
  EXPECT_TRUE(state.x->space()->isCompatible(*model.get_x_space()));
  Vector q(model.dofSplit().allMap());
  model.allDofValues(state.x.get(), state.t, 1.0, 0, q);
  return {gatherAll(*state.x), gatherAll(*state.v), gatherAll(*state.a), gatherAll(q)};
}

/// max |u - w| / max |w| over the common length (max |u - w| if w is zero there).
inline double relativeDifference(const std::vector<double>& u, const std::vector<double>& w) {
  double scale = 0.0, d = 0.0;
  for (size_t i = 0; i < std::min(u.size(), w.size()); ++i) {
    scale = std::max(scale, std::abs(w[i]));
    d = std::max(d, std::abs(u[i] - w[i]));
  }
  return scale > 0.0 ? d / scale : d;
}

}  // namespace grainbridge::test
