#include "grainbridge/coupling/CouplingStrategyFactory.hpp"

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/coupling/ArlequinCoupling.hpp"
#include "grainbridge/coupling/BridgingScaleCoupling.hpp"
#include "grainbridge/coupling/InterfaceCoupling.hpp"

namespace grainbridge::coupling {

std::vector<std::string> CouplingStrategyFactory::names() {
  return {"Bridging Scale", "Arlequin", "Interface"};
}

std::unique_ptr<CouplingStrategy> CouplingStrategyFactory::create(Teuchos::ParameterList& coupling) {
  const std::string name = coupling.get<std::string>("Strategy");
  if (name == "Bridging Scale") return std::make_unique<BridgingScaleCoupling>(coupling);
  if (name == "Arlequin") return std::make_unique<ArlequinCoupling>(coupling);
  if (name == "Interface") return std::make_unique<InterfaceCoupling>();
  throw InputError("Coupling -> Strategy: unknown strategy \"" + name + "\"");
}

}  // namespace grainbridge::coupling
