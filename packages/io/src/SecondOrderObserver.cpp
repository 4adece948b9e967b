#include "grainbridge/io/SecondOrderObserver.hpp"

#include <Thyra_VectorStdOps.hpp>

namespace grainbridge::io {

void SecondOrderObserver::observeSolution(const Thyra::VectorBase<double>& x) {
  observeSolution(x, lastTime_);
}

void SecondOrderObserver::observeSolution(const Thyra::VectorBase<double>& x, double t) {
  auto zero = x.clone_v();
  Thyra::assign(zero.ptr(), 0.0);
  observeSolution(x, *zero, *zero, t);
}

void SecondOrderObserver::observeSolution(const Thyra::VectorBase<double>& x,
                                          const Thyra::VectorBase<double>& xDot, double t) {
  auto zero = x.clone_v();
  Thyra::assign(zero.ptr(), 0.0);
  observeSolution(x, xDot, *zero, t);
}

void SecondOrderObserver::observeSolution(const Thyra::VectorBase<double>& x,
                                          const Thyra::VectorBase<double>& xDot,
                                          const Thyra::VectorBase<double>& xDotDot, double t) {
  observeState(x, xDot, xDotDot, t);
  lastTime_ = t;
}

}  // namespace grainbridge::io
