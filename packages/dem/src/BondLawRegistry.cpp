#include "grainbridge/dem/BondLawRegistry.hpp"

namespace grainbridge::dem {

/// Every bond law, in the order the docs list them (the first is the default). A new law: its
/// file defines register<Name>(BondLawRegistry&), and one line here names it.
#define GRAINBRIDGE_BOND_LAWS(X) \
  X(HertzMindlinBond)            \
  X(LinearBond)                  \
  X(ParallelBond)

GRAINBRIDGE_DEFINE_REGISTRY(BondLawRegistry, bondLawRegistry, "bond law", GRAINBRIDGE_BOND_LAWS)

}  // namespace grainbridge::dem
