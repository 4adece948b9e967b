#include "grainbridge/io/ScheduledOutput.hpp"

namespace grainbridge::io {

void ScheduledOutput::prepareStop(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                                  const Thyra::VectorBase<double>& xDotDot, double t) {
  if (schedule_.lastEvaluated() || step_ < 0) return;
  resumeBalance_ = balance_;
  evaluateLast(x, xDot, xDotDot, t);
}

void ScheduledOutput::evaluateLastGood(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>& xDot,
                                       const Thyra::VectorBase<double>& xDotDot, double t) {
  if (step_ < 0 || schedule_.lastEvaluated() || t != lastTime()) return;  // not the state observed last
  evaluateLast(x, xDot, xDotDot, t);
}

void ScheduledOutput::finish(const std::string& stopMessage) {
  if (step_ >= 0 && lastWritten_ != step_) {
    if (!schedule_.lastEvaluated() && schedule_.holds())
      evaluateLast(schedule_.heldX(), schedule_.heldXDot(), schedule_.heldXDotDot(), schedule_.heldTime());
    if (schedule_.lastEvaluated()) writeLast();
  }
  finishFiles(stopMessage);
}

}  // namespace grainbridge::io
