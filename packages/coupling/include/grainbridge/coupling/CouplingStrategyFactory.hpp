#pragma once
/// \file CouplingStrategyFactory.hpp
/// \brief Coupling -> Strategy by name.

#include <memory>
#include <string>
#include <vector>

#include "grainbridge/coupling/CouplingStrategy.hpp"

namespace grainbridge::coupling {

/// \brief Creates the strategy a scene names. A new strategy is one class and one entry in
/// names() / create(); the others are untouched.
class CouplingStrategyFactory {
 public:
  static std::vector<std::string> names();
  /// \param coupling the scene's (validated) Coupling list; reads its "Strategy".
  static std::unique_ptr<CouplingStrategy> create(Teuchos::ParameterList& coupling);
};

}  // namespace grainbridge::coupling
