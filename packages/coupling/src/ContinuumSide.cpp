#include "grainbridge/coupling/ContinuumSide.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

namespace grainbridge::coupling {

void ContinuumSide::addValidParameter(Teuchos::ParameterList& couplingValid) {
  Teuchos::setStringToIntegralParameter<int>(
      parameterName(), "Right",
      "Where the continuum lies: Right (the seed's Fig. 4: particles, overlap, continuum in increasing x) "
      "or Left (the mirror image: continuum, overlap, particles; a striker hits the particles' free end)",
      Teuchos::tuple<std::string>("Right", "Left"), &couplingValid);
}

ContinuumSide ContinuumSide::read(const Teuchos::ParameterList& coupling) {
  // A list that has not been validated yet (a strategy built on its own) means the default.
  if (!coupling.isParameter(parameterName())) return ContinuumSide();
  return ContinuumSide(coupling.get<std::string>(parameterName()) == "Left" ? Side::Left : Side::Right);
}

}  // namespace grainbridge::coupling
