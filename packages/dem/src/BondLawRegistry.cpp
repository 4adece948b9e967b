#include "grainbridge/dem/BondLawRegistry.hpp"

namespace grainbridge::dem {

/// Every bond law, in the order the docs list them (the first is the default). A new law: its
/// file defines register<Name>(BondLawRegistry&), and one line here names it.
#define GRAINBRIDGE_BOND_LAWS(X) \
  X(HertzMindlinBond)            \
  X(LinearBond)                  \
  X(ParallelBond)

#define GRAINBRIDGE_DECLARE_LAW(Name) void register##Name(BondLawRegistry&);
GRAINBRIDGE_BOND_LAWS(GRAINBRIDGE_DECLARE_LAW)
#undef GRAINBRIDGE_DECLARE_LAW

const BondLawRegistry& bondLawRegistry() {
  static const BondLawRegistry registry = [] {
    BondLawRegistry r("bond law");
#define GRAINBRIDGE_REGISTER_LAW(Name) register##Name(r);
    GRAINBRIDGE_BOND_LAWS(GRAINBRIDGE_REGISTER_LAW)
#undef GRAINBRIDGE_REGISTER_LAW
    return r;
  }();
  return registry;
}

}  // namespace grainbridge::dem
