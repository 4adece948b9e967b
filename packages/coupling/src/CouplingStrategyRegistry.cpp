#include "grainbridge/coupling/CouplingStrategyRegistry.hpp"

namespace grainbridge::coupling {

/// Every coupling strategy, in the order the docs list them (the first is the default). A new
/// strategy: its file defines register<Name>(CouplingStrategyRegistry&), one line here names it.
#define GRAINBRIDGE_COUPLING_STRATEGIES(X) \
  X(BridgingScaleCoupling)                 \
  X(ArlequinCoupling)                      \
  X(InterfaceCoupling)

GRAINBRIDGE_DEFINE_REGISTRY(CouplingStrategyRegistry, couplingStrategyRegistry, "coupling strategy",
                            GRAINBRIDGE_COUPLING_STRATEGIES)

}  // namespace grainbridge::coupling
