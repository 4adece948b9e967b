#include "grainbridge/dem/BondLaw.hpp"

#include "grainbridge/dem/BondSweep.hpp"

namespace grainbridge::dem {

// The generic loop: every bond's law called through the BondLaw interface.
void BondLaw::sweep(BondSweep& sweep) const { sweep.run(*this); }

}  // namespace grainbridge::dem
