#include "grainbridge/io/OutputSchedule.hpp"

#include <utility>

#include <Thyra_VectorSpaceBase.hpp>
#include <Thyra_VectorStdOps.hpp>

namespace grainbridge::io {

bool OutputSchedule::mustEvaluate(long long step, double t, double previous,
                                  const std::function<bool(double, double)>& moves) const {
  if (writes(step) || step == 0 || everyStep_) return true;
  const double dt = t - previous;
  if (t + 0.5 * dt >= finalTime_) return true;  // the last step (never with finalTime_ NaN)
  // A held dof that moves over the interval from the last state or over the next one (predicted
  // from the last step length; checked up to two steps ahead so that rounding of the time grid
  // cannot hide the start of a motion) needs its reaction at this state.
  return moves(previous, t) || moves(t, t + dt) || moves(t, t + 2.0 * dt);
}

void OutputSchedule::skipped(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                             const Thyra::VectorBase<double>& xDotDot, double t) {
  heldT_ = t;
  held_ = copies_;
  lastEvaluated_ = false;
  if (!copies_) return;
  const std::pair<RCP<Thyra::VectorBase<double>>*, const Thyra::VectorBase<double>*> copies[] = {
      {&heldX_, &x}, {&heldV_, &xDot}, {&heldA_, &xDotDot}};
  for (const auto& [held, from] : copies) {
    // Once, then copied into; anew when the model changed (a DE window that grew).
    if (is_null(*held) || !(*held)->space()->isCompatible(*from->space())) *held = from->clone_v();
    else Thyra::V_V(held->ptr(), *from);
  }
}

}  // namespace grainbridge::io
