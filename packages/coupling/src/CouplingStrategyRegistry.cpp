#include "grainbridge/coupling/CouplingStrategyRegistry.hpp"

namespace grainbridge::coupling {

/// Every coupling strategy, in the order the docs list them (the first is the default). A new
/// strategy: its file defines register<Name>(CouplingStrategyRegistry&), one line here names it.
#define GRAINBRIDGE_COUPLING_STRATEGIES(X) \
  X(BridgingScaleCoupling)                 \
  X(ArlequinCoupling)                      \
  X(InterfaceCoupling)

#define GRAINBRIDGE_DECLARE_STRATEGY(Name) void register##Name(CouplingStrategyRegistry&);
GRAINBRIDGE_COUPLING_STRATEGIES(GRAINBRIDGE_DECLARE_STRATEGY)
#undef GRAINBRIDGE_DECLARE_STRATEGY

const CouplingStrategyRegistry& couplingStrategyRegistry() {
  static const CouplingStrategyRegistry registry = [] {
    CouplingStrategyRegistry r("coupling strategy");
#define GRAINBRIDGE_REGISTER_STRATEGY(Name) register##Name(r);
    GRAINBRIDGE_COUPLING_STRATEGIES(GRAINBRIDGE_REGISTER_STRATEGY)
#undef GRAINBRIDGE_REGISTER_STRATEGY
    return r;
  }();
  return registry;
}

}  // namespace grainbridge::coupling
