#pragma once
/// \file AdaptiveWindow.hpp
/// \brief A coupled run's DE window that grows where its Refinement criterion asks, during the
/// run (issue 15; the seed's Fig. 3c: the particle region is extended ahead of the load).

#include <memory>
#include <optional>
#include <string>

#include <Teuchos_ParameterList.hpp>

#include "grainbridge/coupling/CoupledModelEvaluator.hpp"
#include "grainbridge/coupling/WindowGrowthRule.hpp"
#include "grainbridge/coupling/WindowRefinement.hpp"

namespace grainbridge::coupling {

/// \brief The scene's Coupling -> Refinement list (WindowGrowthRule) applied to a run.
///
/// Every Check Interval steps the rule says by how many whole elements k the window must grow
/// at the observed state; plan() then builds the coupled model of the grown lists
/// (WindowRefinement of the lists as they stand after the earlier growths) and apply() moves the
/// state onto it. The integrator continues on that model (solvers::Integrator::setLayoutChange).
///
/// When the mesh cannot give k elements (the grown overlap would leave the mesh), the largest
/// growth it can give is made, and the window is *saturated*: it is not checked again, and
/// saturation() says why. Decision (docs/adaptivity.md): the run goes on, because the window
/// holds as many grains as the scene allows and stopping would lose the run; the summary and
/// the console say so, since from then on the event is closer to the continuum than the buffer.
class AdaptiveWindow {
 public:
  /// "Refinement", the sublist of Coupling.
  static const std::string& listName();
  /// Does \p coupling ask for an adaptive window (a non-empty Refinement sublist)?
  static bool requested(const Teuchos::ParameterList& coupling);

  /// \param scene the three lists the run's coupled model was built from (copies)
  /// \param refinement the scene's Coupling -> Refinement list, validated here (WindowGrowthRule)
  /// \param model the run's coupled model, built from \p scene
  /// InputError naming the entry: a bad rule (WindowGrowthRule), or a scene whose window cannot
  /// grow by one element (WindowRefinement's refusals: a graded mesh, per-particle radii, ...).
  AdaptiveWindow(WindowRefinement::Scene scene, Teuchos::ParameterList& refinement, const CoupledModelEvaluator& model);

  /// A growth planned by plan(): the refinement, the model of its lists, the front that asked
  /// for it (x) and the elements asked for (more than refinement->elements() if saturated).
  struct Growth {
    std::shared_ptr<const WindowRefinement> refinement;
    Teuchos::RCP<CoupledModelEvaluator> model;
    double front = 0.0;
    int elementsAsked = 0;
  };
  /// Collective: at step \p step (a multiple of Check Interval, and the window not saturated),
  /// the growth the rule asks for at the state (\p x, \p xDot, \p t) of \p current, or nothing.
  std::optional<Growth> plan(const CoupledModelEvaluator& current, long long step, const Thyra::VectorBase<double>& x,
                             const Thyra::VectorBase<double>& xDot, double t);
  /// Collective: \p current's state (\p x, \p xDot, \p xDotDot at \p t) moved onto \p growth's
  /// model, whose lists become the window's.
  WindowRefinement::State apply(const Growth& growth, const CoupledModelEvaluator& current,
                                const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                                const Thyra::VectorBase<double>& xDotDot, double t);

  /// Elements grown so far.
  int elementsGrown() const { return grown_; }
  /// Why the window cannot grow any further, or empty.
  const std::string& saturation() const { return saturation_; }
  /// The x of the window's end toward the continuum: the particle (or striker) of largest s.
  static double windowEnd(const CoupledModelEvaluator& model);

 private:
  WindowRefinement::Scene scene_;
  WindowGrowthRule rule_;
  int grown_ = 0;
  std::string saturation_;
};

}  // namespace grainbridge::coupling
