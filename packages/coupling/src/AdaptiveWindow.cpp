#include "grainbridge/coupling/AdaptiveWindow.hpp"

#include <limits>
#include <utility>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge::coupling {

const std::string& AdaptiveWindow::listName() {
  static const std::string name = "Refinement";
  return name;
}

bool AdaptiveWindow::requested(const Teuchos::ParameterList& coupling) {
  return coupling.isSublist(listName()) && coupling.sublist(listName()).numParams() > 0;
}

AdaptiveWindow::AdaptiveWindow(WindowRefinement::Scene scene, Teuchos::ParameterList& refinement,
                               const CoupledModelEvaluator& model)
    : scene_(std::move(scene)), rule_(refinement, model) {
  // The lists' own refusals (a graded mesh, per-particle radii, a non-constant distribution)
  // hold for any growth: said before the run, naming the entry.
  try {
    WindowRefinement(scene_, 1);
  } catch (const InputError& e) {
    throw InputError(refinement.name() + ": this scene's window cannot grow: " + e.what());
  }
}

std::optional<AdaptiveWindow::Growth> AdaptiveWindow::plan(const CoupledModelEvaluator& current, long long step,
                                                           const Thyra::VectorBase<double>& x,
                                                           const Thyra::VectorBase<double>& xDot, double t) {
  if (!saturation_.empty() || step % rule_.checkInterval() != 0) return std::nullopt;
  const double f = rule_.front(current, x, xDot, t);  // collective, once per check
  const int asked = rule_.elementsFor(current, f);
  if (asked == 0) return std::nullopt;
  const double front = current.continuumSide().sign() * f;
  // The largest growth the mesh can give, from the one asked for down. Every rank builds the
  // same lists and decides the same.
  for (int k = asked; k >= 1; --k) {
    try {
      auto refinement = std::make_shared<const WindowRefinement>(scene_, k);
      WindowRefinement::Scene lists = refinement->refined();  // the constructor calibrates the copy
      auto model = Teuchos::rcp(new CoupledModelEvaluator(lists.particles, lists.continuum, lists.coupling,
                                                          current.particleModule().topology().comm()));
      if (k < asked)
        saturation_ = "at step " + std::to_string(step) + " the criterion asked for " + std::to_string(asked) +
                      " elements and the mesh could give " + std::to_string(k) + " (" + saturation_ + ")";
      return Growth{std::move(refinement), model, front, asked};
    } catch (const InputError& e) {
      saturation_ = e.what();  // the reason of the last refusal
    }
  }
  saturation_ = "at step " + std::to_string(step) + " the criterion asked for " + std::to_string(asked) +
                " elements and the mesh could give none (" + saturation_ + ")";
  return std::nullopt;
}

WindowRefinement::State AdaptiveWindow::apply(const Growth& growth, const CoupledModelEvaluator& current,
                                              const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                                              const Thyra::VectorBase<double>& xDotDot, double t) {
  WindowRefinement::State state = growth.refinement->transfer(current, *growth.model, x, xDot, xDotDot, t);
  scene_ = growth.refinement->refined();
  grown_ += growth.refinement->elements();
  return state;
}

double AdaptiveWindow::windowEnd(const CoupledModelEvaluator& model) {
  const PhysicsModule& particles = model.particleModule();
  const ContinuumSide& side = model.continuumSide();
  double end = 0.0, sMax = -std::numeric_limits<double>::infinity();
  for (long long p = 0; p < particles.numPoints(); ++p) {
    double xp[3] = {0, 0, 0};
    particles.referencePosition(p, xp);
    if (side.s(xp[0]) > sMax) sMax = side.s(xp[0]), end = xp[0];
  }
  return end;
}

}  // namespace grainbridge::coupling
