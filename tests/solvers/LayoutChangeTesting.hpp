#pragma once
/// \file LayoutChangeTesting.hpp
/// \brief What the layout-change tests share (LayoutChangeTest, TopologyChangeTest): an explicit
/// central-difference integrator, the critical step, the history of every cell gathered on every
/// rank and a relative difference.

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>

#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/MechanicsModelEvaluator.hpp"
#include "grainbridge/solvers/CriticalTimeStep.hpp"
#include "grainbridge/solvers/Integrator.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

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
