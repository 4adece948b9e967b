#pragma once
/// \file RefinementCriterion.hpp
/// \brief Where a coupled run needs grains (issue 15): the front of an event that the DE window
/// must stay ahead of.

#include "grainbridge/coupling/CoupledModelEvaluator.hpp"

namespace grainbridge::coupling {

/// \brief An indicator of grain-scale physics, evaluated on a coupled state: front() is the
/// farthest position toward the continuum, in s = ContinuumSide::sign() x, at which it holds.
/// WindowGrowthRule keeps that front a buffer of whole elements away from where the continuum
/// begins. A criterion is one file with its registration function (RefinementCriterionRegistry):
/// docs/adaptivity.md, "Criteria".
class RefinementCriterion {
 public:
  virtual ~RefinementCriterion() = default;
  /// InputError (naming the criterion's entry) if the criterion cannot apply to \p model's scene;
  /// checked once, before the run.
  virtual void requireApplicable(const CoupledModelEvaluator& model) const { (void)model; }
  /// Collective: the largest s at which the criterion holds for the module states \p particles
  /// and \p nodes of \p model (CoupledModelEvaluator::moduleStates) at \p t, or -infinity if it
  /// holds nowhere.
  virtual double front(const CoupledModelEvaluator& model, const CoupledModelEvaluator::ModuleState& particles,
                       const CoupledModelEvaluator::ModuleState& nodes, double t) const = 0;
};

}  // namespace grainbridge::coupling
