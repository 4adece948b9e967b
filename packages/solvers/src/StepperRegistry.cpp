#include "grainbridge/solvers/StepperRegistry.hpp"

namespace grainbridge::solvers {

/// Every stepper of grainbridge, in the order the docs list them. A new stepper: its file
/// defines register<Name>Stepper(StepperRegistry&), and one line here names it.
#define GRAINBRIDGE_STEPPERS(X) \
  X(CentralDifference)          \
  X(Newmark)                    \
  X(GeneralizedAlpha)

#define GRAINBRIDGE_DECLARE_STEPPER(Name) void register##Name##Stepper(StepperRegistry&);
GRAINBRIDGE_STEPPERS(GRAINBRIDGE_DECLARE_STEPPER)
#undef GRAINBRIDGE_DECLARE_STEPPER

const StepperRegistry& stepperRegistry() {
  static const StepperRegistry registry = [] {
    StepperRegistry r("time stepper");
#define GRAINBRIDGE_REGISTER_STEPPER(Name) register##Name##Stepper(r);
    GRAINBRIDGE_STEPPERS(GRAINBRIDGE_REGISTER_STEPPER)
#undef GRAINBRIDGE_REGISTER_STEPPER
    return r;
  }();
  return registry;
}

}  // namespace grainbridge::solvers
