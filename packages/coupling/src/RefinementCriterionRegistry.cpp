#include "grainbridge/coupling/RefinementCriterionRegistry.hpp"

namespace grainbridge::coupling {

/// Every refinement criterion, in the order the docs list them. A new criterion: its file defines
/// register<Name>(RefinementCriterionRegistry&), one line here names it.
#define GRAINBRIDGE_REFINEMENT_CRITERIA(X) \
  X(AxialStrainCriterion)                  \
  X(StrainGradientCriterion)               \
  X(StrikerDistanceCriterion)

GRAINBRIDGE_DEFINE_REGISTRY(RefinementCriterionRegistry, refinementCriterionRegistry, "refinement criterion",
                            GRAINBRIDGE_REFINEMENT_CRITERIA)

}  // namespace grainbridge::coupling
