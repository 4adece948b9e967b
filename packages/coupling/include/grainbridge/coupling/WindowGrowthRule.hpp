#pragma once
/// \file WindowGrowthRule.hpp
/// \brief How far the DE window must grow (issue 15): the criterion's front kept a buffer of
/// whole elements away from where the continuum begins.

#include <memory>

#include <Teuchos_ParameterList.hpp>
#include <Thyra_VectorBase.hpp>

#include "grainbridge/coupling/RefinementCriterion.hpp"

namespace grainbridge::coupling {

/// \brief The list
///
///   Criterion       (a RefinementCriterionRegistry name) and that criterion's entries,
///   Buffer Elements (integer >= 1),
///   Check Interval  (integer >= 1: steps between two checks during a run),
///
/// read into a rule: at a coupled state, with f the criterion's front and s_0 the position where
/// the continuum begins (the mesh's node nearest the particles), both in s = sign() x, and h that
/// node's element length, the window must grow by
///
///   k = max(0, ceil((f + B h - s_0) / h))
///
/// whole elements (WindowRefinement), so that after the growth the front is at least B elements
/// from the continuum. Why a buffer of whole elements: the growth interpolates the new particles
/// from the continuum, which carries no fine-scale motion, so it must happen before the event
/// reaches the strip it turns into grains (docs/adaptivity.md).
///
/// The scene gives it as Coupling -> Refinement; coupling::AdaptiveWindow applies it during a run.
class WindowGrowthRule {
 public:
  /// Validates \p list (InputError naming an unknown criterion, an entry of another criterion,
  /// a buffer < 1, a criterion that cannot apply to \p model) and fills its defaults.
  WindowGrowthRule(Teuchos::ParameterList& list, const CoupledModelEvaluator& model);
  /// Every criterion's entries, Criterion and Buffer Elements.
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

  /// Collective: k for the coupled state (\p x, \p xDot) of \p model at \p t.
  int elementsToGrow(const CoupledModelEvaluator& model, const Thyra::VectorBase<double>& x,
                     const Thyra::VectorBase<double>& xDot, double t) const;
  /// Collective: the criterion's front at that state (-infinity where it holds nowhere).
  double front(const CoupledModelEvaluator& model, const Thyra::VectorBase<double>& x,
               const Thyra::VectorBase<double>& xDot, double t) const;
  /// k for a front \p f of \p model (elementsToGrow = elementsFor(front)); local, no communication.
  int elementsFor(const CoupledModelEvaluator& model, double f) const;
  int bufferElements() const { return buffer_; }
  /// Steps between two checks during a run (coupling::AdaptiveWindow).
  int checkInterval() const { return checkInterval_; }

 private:
  std::unique_ptr<RefinementCriterion> criterion_;
  int buffer_ = 1;
  int checkInterval_ = 1;
};

}  // namespace grainbridge::coupling
